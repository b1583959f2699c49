#include "atlas/rect_list_file.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <string>

#include "core/error.h"

namespace specula::atlas {

namespace {

// The line as a message may quote it: printable, and short.
std::string quote_line(const std::string& line) {
  std::string out;
  for (char c : line.substr(0, 40)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  return "'" + out + (line.size() > 40 ? "...'" : "'");
}

const char* skip_blanks(const char* p, const char* end) {
  while (p != end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
  return p;
}

}  // namespace

std::vector<Size> read_rect_list(const std::filesystem::path& file, uint32_t max_side) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open the rectangle list");
  std::vector<Size> sizes;
  std::string line;
  for (size_t number = 1; std::getline(in, line); ++number) {
    const char* p = skip_blanks(line.data(), line.data() + line.size());
    const char* end = line.data() + line.size();
    if (p == end || *p == '#') continue;
    uint32_t side[2] = {0, 0};
    bool ok = true;
    for (uint32_t& v : side) {
      p = skip_blanks(p, end);
      const auto [next, ec] = std::from_chars(p, end, v);
      ok = ok && ec == std::errc() && next != p;
      p = next;
    }
    ok = ok && skip_blanks(p, end) == end;
    const std::string where = file.string() + ":" + std::to_string(number);
    if (!ok) throw InputError(where, "expected 'width height' (two whole numbers), got " + quote_line(line));
    if (side[0] == 0 || side[1] == 0 || side[0] > max_side || side[1] > max_side)
      throw InputError(where, "sides must be 1 to " + std::to_string(max_side) + ", got " + quote_line(line));
    sizes.push_back({side[0], side[1]});
  }
  if (in.bad()) throw InputError(file.string(), "read error");
  return sizes;
}

}  // namespace specula::atlas
