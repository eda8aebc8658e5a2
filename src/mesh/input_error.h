// InputError: a problem with what the user gave us (a file, an option, a mesh
// that breaks a precondition). The message names the file, the line or element,
// and what is wrong; the command-line program turns it into exit code 2.
#pragma once
#include <stdexcept>
#include <string>

namespace ninety {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace ninety
