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
  size_t numbers;  // arguments that must be numbers
  size_t words;    // arguments that are words
};
constexpr Verb kVerbs[] = {
    {"key", 0, 1},     {"orbit", 2, 0},    {"move", 3, 0},      {"zoom", 1, 0},       {"mode", 0, 1},
    {"resize", 2, 0},  {"minimise", 0, 0}, {"restore", 0, 0},   {"panel", 0, 1},      {"probe", 1, 0},
    {"screenshot", 0, 1}, {"batching", 0, 1},
};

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
      throw InputError(where(tokens[1].column),
                       fmt::format("unknown verb '{}' (key, orbit, move, zoom, mode, resize, minimise, restore, panel, "
                                   "probe, screenshot)", tokens[1].text));
    e.verb = std::string(verb->name);
    const size_t args = tokens.size() - 2;
    if (args != verb->numbers + verb->words)
      throw InputError(where(tokens[1].column), fmt::format("'{}' takes {} argument(s), found {}", verb->name,
                                                            verb->numbers + verb->words, args));
    for (size_t i = 2; i < tokens.size(); ++i) {
      if (verb->numbers) {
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
