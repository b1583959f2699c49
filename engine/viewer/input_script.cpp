#include "viewer/input_script.h"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace specula::viewer {
namespace {

struct Verb {
  std::string_view name;
  std::string_view args;  // one letter an argument: n a number, w a word
};
constexpr Verb kVerbs[] = {
    {"key", "w"},        {"orbit", "nn"},    {"move", "nnn"},      {"zoom", "n"},       {"mode", "w"},
    {"resize", "nn"},    {"minimise", ""},   {"restore", ""},      {"panel", "w"},      {"probe", "n"},
    {"screenshot", "w"}, {"batching", "w"},  {"probe-set", "nww"}, {"boxes", "w"},      {"faces", "w"},
    {"save-faces", "w"}, {"compression", "w"},
};

std::string verb_names() {
  std::string names;
  for (const Verb& v : kVerbs) names += (names.empty() ? "" : ", ") + std::string(v.name);
  return names;
}

struct Token {
  std::string_view text;
  size_t column;  // 1-based
};

std::vector<Token> split(std::string_view line) {
  std::vector<Token> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    tokens.push_back({line.substr(start, i - start), start + 1});
  }
  return tokens;
}

bool parse_number(std::string_view text, float& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::vector<InputEvent> parse_input_script(std::string_view text, const std::filesystem::path& path) {
  std::vector<InputEvent> events;
  size_t line_number = 0, start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    const std::vector<Token> tokens = split(line);
    if (tokens.empty()) continue;
    const auto where = [&](size_t column) { return fmt::format("{}:{}:{}", path.string(), line_number, column); };
    InputEvent e;
    e.where = where(tokens[0].column);
    uint64_t frame = 0;
    const auto [fend, fec] = std::from_chars(tokens[0].text.data(), tokens[0].text.data() + tokens[0].text.size(), frame);
    if (fec != std::errc() || fend != tokens[0].text.data() + tokens[0].text.size())
      throw InputError(where(tokens[0].column), fmt::format("expected a frame number, found '{}'", tokens[0].text));
    if (!events.empty() && frame < events.back().frame)
      throw InputError(where(tokens[0].column),
                       fmt::format("frame {} comes after frame {}: events must be in frame order", frame, events.back().frame));
    e.frame = frame;
    if (tokens.size() < 2) throw InputError(where(line.size() + 1), "expected a verb after the frame number");
    const Verb* verb = nullptr;
    for (const Verb& v : kVerbs)
      if (v.name == tokens[1].text) verb = &v;
    if (!verb)
      throw InputError(where(tokens[1].column), fmt::format("unknown verb '{}' ({})", tokens[1].text, verb_names()));
    e.verb = std::string(verb->name);
    const size_t args = tokens.size() - 2;
    if (args != verb->args.size())
      throw InputError(where(tokens[1].column), fmt::format("'{}' takes {} argument(s), found {}", verb->name,
                                                            verb->args.size(), args));
    for (size_t i = 2; i < tokens.size(); ++i) {
      e.arg_where.push_back(where(tokens[i].column));
      if (verb->args[i - 2] == 'n') {
        float value = 0;
        if (!parse_number(tokens[i].text, value))
          throw InputError(where(tokens[i].column), fmt::format("expected a number, found '{}'", tokens[i].text));
        e.numbers.push_back(value);
      } else {
        e.words.emplace_back(tokens[i].text);
      }
    }
    events.push_back(std::move(e));
  }
  return events;
}

std::vector<InputEvent> load_input_script(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the input script");
  std::stringstream text;
  text << in.rdbuf();
  return parse_input_script(text.str(), path);
}

}  // namespace specula::viewer
