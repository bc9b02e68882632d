// Errors with context. A user mistake (bad file, bad key, absurd value) and a failed
// device call both become voltra::Error; main() prints what() on one line and exits 1.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace voltra {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// concat("dims ", x, "x", y) -> "dims 3x4": error messages name the values involved.
template <typename... Args>
std::string concat(Args&&... args) {
  std::ostringstream out;
  (out << ... << std::forward<Args>(args));
  return out.str();
}

template <typename... Args>
[[noreturn]] void fail(Args&&... args) {
  throw Error(concat(std::forward<Args>(args)...));
}

}  // namespace voltra
