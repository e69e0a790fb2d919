// SPDX-License-Identifier: MIT
#pragma once
// tessera::render::Isa - which instruction set the ray-march kernel runs on.
//
// One build runs on any x86-64: the packet kernels (PacketKernel.cpp) are compiled for AVX2 and
// AVX-512 through Google Highway, the scalar kernel (RayKernel.h) for the baseline, and the best one
// the CPU supports is picked once per frame from EngineOptions::isa. Every path gives bit-identical
// images and depths (same operations in the same order, no FMA contraction, no approximate
// reciprocals, scalar pow where a vector form would round differently): forcing one is for tests and
// benchmarks, never for correctness. TESSERA_ISA=scalar|avx2|avx512 in the environment forces one
// when the options say auto.
#include <string>
#include <vector>

namespace tessera::render {

enum class Isa { Auto, Scalar, Avx2, Avx512 };

const char* isaName(Isa isa);  // "auto", "scalar", "avx2", "avx512"
// Parses a name; throws util::Error (naming `where`) for anything else.
Isa parseIsa(const std::string& name, const std::string& where);
bool isaSupported(Isa isa);  // Auto and Scalar always
std::vector<Isa> supportedIsas();  // the kernel paths this CPU runs: Scalar first, then the wider ones
Isa bestIsa();               // the widest supported path
// What a frame with `requested` runs on: Auto becomes TESSERA_ISA (if set) or bestIsa(). Throws
// util::Error when the requested (or environment's) path is not supported by this CPU.
Isa resolveIsa(Isa requested);

}  // namespace tessera::render
