// SPDX-License-Identifier: MIT
#pragma once
// TESSERA_ALWAYS_INLINE: for the few tiny functions of the hot loops that GCC otherwise leaves as calls
// (measured: the ray set-up and the brick routing called samplePosition and cellBase out of line).
#if defined(__GNUC__) || defined(__clang__)
#define TESSERA_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define TESSERA_ALWAYS_INLINE inline
#endif
