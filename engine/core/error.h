#pragma once
// Errors about bad input: every message names the file and the place in it, so that a user can fix
// the input without a debugger. Tools catch InputError at the top and exit with code 2.
#include <stdexcept>
#include <string>

namespace specula {

class InputError : public std::runtime_error {
 public:
  // `where` is the file, optionally followed by ":line:column" or a JSON path.
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where + ": " + what), where_(where) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

}  // namespace specula
