#pragma once
// Errors about bad input: every message names the file and the place in it, so that a user can fix
// the input without a debugger. Tools catch InputError at the top and exit with code 2. The
// message is one printable line of bounded length whatever it quotes (printable_line.h).
#include <stdexcept>
#include <string>

#include "core/printable_line.h"

namespace specula {

class InputError : public std::runtime_error {
 public:
  // `where` is the file, optionally followed by ":line:column" or a JSON path.
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(printable_line(where + ": " + what)), where_(where) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

}  // namespace specula
