// SPDX-License-Identifier: MIT
#include "core/render/Isa.h"

#include <hwy/targets.h>

#include <cstdlib>

#include "core/util/Error.h"

namespace tessera::render {

const char* isaName(Isa isa) {
  switch (isa) {
    case Isa::Auto: return "auto";
    case Isa::Scalar: return "scalar";
    case Isa::Avx2: return "avx2";
    case Isa::Avx512: return "avx512";
  }
  return "?";
}

Isa parseIsa(const std::string& name, const std::string& where) {
  for (Isa i : {Isa::Auto, Isa::Scalar, Isa::Avx2, Isa::Avx512})
    if (name == isaName(i)) return i;
  throw util::Error(where, "isa", "'" + name + "' is not one of auto, scalar, avx2, avx512");
}

bool isaSupported(Isa isa) {
  const std::int64_t targets = hwy::SupportedTargets();
  switch (isa) {
    case Isa::Auto:
    case Isa::Scalar: return true;
    case Isa::Avx2: return (targets & HWY_AVX2) != 0;
    case Isa::Avx512: return (targets & HWY_AVX3) != 0;
  }
  return false;
}

std::vector<Isa> supportedIsas() {
  std::vector<Isa> out = {Isa::Scalar};
  for (Isa i : {Isa::Avx2, Isa::Avx512})
    if (isaSupported(i)) out.push_back(i);
  return out;
}

Isa bestIsa() {
  if (isaSupported(Isa::Avx512)) return Isa::Avx512;
  if (isaSupported(Isa::Avx2)) return Isa::Avx2;
  return Isa::Scalar;
}

Isa resolveIsa(Isa requested) {
  std::string where = "<engine options>";
  if (requested == Isa::Auto) {
    const char* env = std::getenv("TESSERA_ISA");
    if (env && *env) {
      where = "TESSERA_ISA";
      requested = parseIsa(env, where);
    }
  }
  if (requested == Isa::Auto) return bestIsa();
  if (!isaSupported(requested))
    throw util::Error(where, "isa", std::string(isaName(requested)) + " is not supported by this CPU");
  return requested;
}

}  // namespace tessera::render
