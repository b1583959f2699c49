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

}  // namespace specula::profile
