// Error types. InputError is for invalid user input (files, YAML, arguments): its message is
// shown to the user as is and names what is wrong and where. Invariant violations use SWS_CHECK.
#pragma once

#include <stdexcept>
#include <string>

namespace sws {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void FailCheck(const char* condition, const char* file, int line, const std::string& message);

}  // namespace sws

// Always-on invariant check (not for user input).
#define SWS_CHECK(cond, msg)                                        \
  do {                                                              \
    if (!(cond)) ::sws::FailCheck(#cond, __FILE__, __LINE__, (msg)); \
  } while (false)
