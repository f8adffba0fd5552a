// CARTPOLE_DEMAND(condition): an internal invariant that holds in every build, release included
// (Drake's DRAKE_DEMAND). assert() is compiled out by NDEBUG, which every preset but debug sets, so
// a broken invariant would run on silently; a failed demand is a bug in cartpole, not bad input,
// and stops the process at once, saying what failed and where. Bad input throws cartpole::Error
// (cartpole/core/error.h) instead, which the caller can report and recover from.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace cartpole::internal {

[[noreturn]] inline void demand_failed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "cartpole: internal invariant failed: %s at %s:%d\n", condition, file, line);
  std::abort();
}

}  // namespace cartpole::internal

// Evaluates `condition` exactly once; when it is false, prints
// "cartpole: internal invariant failed: <condition> at <file>:<line>" to stderr and aborts.
#define CARTPOLE_DEMAND(condition)                                                 \
  do {                                                                             \
    if (!(condition)) [[unlikely]] {                                               \
      ::cartpole::internal::demand_failed(#condition, __FILE__, __LINE__);         \
    }                                                                              \
  } while (false)
