#include "profile/gnuplot.h"

#include <fstream>
#include <system_error>

#include "core/error.h"
#include "profile/child_process.h"

namespace specula::profile {
namespace {

// gnuplot echoes the failing command and a caret before `"script" line N: message`: prefer that
// message line, else the first non-blank line.
std::string message_of(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string first, message;
  for (std::string l; std::getline(in, l) && message.empty();) {
    const size_t start = l.find_first_not_of(" \t^\r");
    if (start == std::string::npos) continue;
    if (first.empty()) first = l.substr(start);
    if (l.find(" line ") != std::string::npos && l.find(':') != std::string::npos) message = l.substr(start);
  }
  std::string line = message.empty() ? first : message;
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  // A runaway message must not swamp the one-line error.
  constexpr size_t kMaxMessage = 200;
  if (line.size() > kMaxMessage) line = line.substr(0, kMaxMessage) + "...";
  return line;
}

}  // namespace

void run_gnuplot(const std::filesystem::path& script, const std::string& where) {
  const std::filesystem::path log = script.parent_path() / "gnuplot.log";
  int status = 0;
  try {
    status = run_program({"gnuplot", script.string()}, log);
  } catch (const std::system_error& e) {
    if (e.code() == std::errc::no_such_file_or_directory)
      throw InputError(where, "gnuplot is not on PATH; run tools/setup.sh (it installs gnuplot-nox) to draw charts");
    throw InputError(where, std::string("cannot run gnuplot: ") + e.what());
  }
  if (status != 0) {
    const std::string said = message_of(log);
    throw InputError(where, "gnuplot failed with exit status " + std::to_string(status) + (said.empty() ? "" : ": " + said));
  }
}

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) out += ' ';
    else out += c;
  }
  return out + "'";
}

}  // namespace specula::profile
