#pragma once
// gnuplot (Debian package gnuplot-nox, installed by tools/setup.sh) as the chart backend: scripts
// are files, never shell command lines, and every string that reaches a script is quoted here.
#include <filesystem>
#include <string>
#include <string_view>

namespace specula::profile {

// Runs `gnuplot script` (no shell) and returns when it succeeded. Otherwise throws InputError
// whose place is `where` (the chart being made) with one line: gnuplot missing from PATH (run
// tools/setup.sh), or its exit status and the first line of what it printed.
void run_gnuplot(const std::filesystem::path& script, const std::string& where);

// `text` as a gnuplot single-quoted string: gnuplot does no backquote command substitution, macro
// expansion or backslash escapes inside single quotes, and '' stands for one quote. Control
// characters (line breaks would end the command) become spaces.
std::string gnuplot_quote(std::string_view text);

// The terminal line for a chart file: pngcairo for .png, svg for .svg, `width` x `height` pixels
// (or SVG user units), text as written (noenhanced). InputError naming `output` otherwise.
std::string gnuplot_terminal(const std::filesystem::path& output, int width, int height);

// Writes one of a chart's temporary files (script, data); InputError naming `output` on failure.
void write_chart_file(const std::filesystem::path& path, const std::string& text, const std::filesystem::path& output);

// Runs `script`, which writes `chart` inside a temporary directory (so the output's own name never
// enters a script), then moves the finished chart to `output` atomically. InputError naming
// `output` when gnuplot fails or writes nothing.
void finish_chart(const std::filesystem::path& script, const std::filesystem::path& chart, const std::filesystem::path& output);

}  // namespace specula::profile
