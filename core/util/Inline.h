// SPDX-License-Identifier: MIT
#pragma once
// TESSERA_ALWAYS_INLINE: for the few tiny functions of the hot loops that GCC otherwise leaves as calls
// (measured: the ray set-up and the brick routing called samplePosition and cellBase out of line);
// TESSERA_LAMBDA_ALWAYS_INLINE the same for a lambda, written after its parameter list.
#if defined(__GNUC__) || defined(__clang__)
#define TESSERA_ALWAYS_INLINE inline __attribute__((always_inline))
#define TESSERA_LAMBDA_ALWAYS_INLINE __attribute__((always_inline))
#else
#define TESSERA_ALWAYS_INLINE inline
#define TESSERA_LAMBDA_ALWAYS_INLINE
#endif
