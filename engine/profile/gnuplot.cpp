#include "profile/gnuplot.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <system_error>

#include "core/atomic_file.h"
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

std::string gnuplot_terminal(const std::filesystem::path& output, int width, int height) {
  std::string ext = output.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  // noenhanced: titles and names are shown as written (no ^ _ @ { } markup).
  if (ext == ".png") return fmt::format("pngcairo size {},{} noenhanced font 'sans,10' background '#ffffff'", width, height);
  if (ext == ".svg") return fmt::format("svg size {},{} noenhanced font 'sans,10' background '#ffffff'", width, height);
  throw InputError(output.string(), "the chart must be a .png or an .svg file");
}

void write_chart_file(const std::filesystem::path& path, const std::string& text, const std::filesystem::path& output) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(output.string(), "cannot write the chart's temporary file " + path.string());
}

void finish_chart(const std::filesystem::path& script, const std::filesystem::path& chart, const std::filesystem::path& output) {
  const std::string where = output.string();
  run_gnuplot(script, where);
  std::error_code ec;
  if (std::filesystem::file_size(chart, ec) == 0 || ec) throw InputError(where, "gnuplot wrote no chart");
  try {
    write_atomically(output, [&](const std::filesystem::path& temp) {
      std::filesystem::copy_file(chart, temp, std::filesystem::copy_options::overwrite_existing);
    });
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError(where, std::string("cannot write the chart: ") + e.code().message());
  }
}

}  // namespace specula::profile
