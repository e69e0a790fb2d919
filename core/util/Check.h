// SPDX-License-Identifier: MIT
#pragma once
// Invariant checks, after pbrt's util/check.h.
//   TESSERA_CHECK(cond)  stays on in release builds; for invariants outside the hot loop.
//   TESSERA_DCHECK(cond) compiles out unless TESSERA_DEBUG_CHECKS is defined; the only kind allowed in
//                        kernels.
// A failed check is a bug in Tessera, not bad input: it prints where and aborts. Bad input throws
// util::Error instead.
#include <cstdio>
#include <cstdlib>

namespace tessera::util {
[[noreturn]] inline void checkFailed(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "Tessera internal check failed: %s at %s:%d\n", expr, file, line);
  std::abort();
}
}  // namespace tessera::util

#define TESSERA_CHECK(cond) \
  do {                      \
    if (!(cond)) ::tessera::util::checkFailed(#cond, __FILE__, __LINE__); \
  } while (0)

#ifdef TESSERA_DEBUG_CHECKS
#define TESSERA_DCHECK(cond) TESSERA_CHECK(cond)
#else
#define TESSERA_DCHECK(cond) \
  do {                       \
  } while (0)
#endif
