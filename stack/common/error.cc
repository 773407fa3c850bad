#include "stack/common/error.h"

#include <cstdio>
#include <cstdlib>

namespace sws {

void FailCheck(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "internal error: check failed: %s at %s:%d: %s\n", condition, file, line,
               message.c_str());
  std::abort();
}

}  // namespace sws
