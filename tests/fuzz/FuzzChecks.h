// SPDX-License-Identifier: MIT
#pragma once
// tessera::fuzz - what every fuzz target treats as a finding and what as an expected refusal.
//
// A parser may refuse any input, but only with util::Error (the project's one exception type, which
// names the file and the reason). Everything else is a finding that libFuzzer must keep: a crash or a
// sanitizer report surfaces by itself; another exception (std::bad_alloc, std::length_error, ...) and a
// broken property (checkVolume, a round trip, the progress contract) are printed and then abort(),
// which libFuzzer records as a crash with its input.
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <typeinfo>

#include "core/util/Error.h"
#include "core/volume/Volume.h"

namespace tessera::fuzz {

// Prints "tessera fuzz finding: <what>" and aborts.
[[noreturn]] void fail(const std::string& what);

inline void check(bool ok, const std::string& what) {
  if (!ok) fail(what);
}

// Whether refusals are printed (environment TESSERA_FUZZ_PRINT_REFUSALS=1): to see why an input or
// a seed is refused when running a target on files.
bool printRefusals();

// Runs one parse of an input: returns normally when it succeeds or throws util::Error; aborts on any
// other exception.
template <typename Parse>
void refusalsAllowed(Parse&& parse) {
  try {
    parse();
  } catch (const util::Error& e) {
    // An expected refusal.
    if (printRefusals()) std::fprintf(stderr, "refused: %s\n", e.what());
  } catch (const std::exception& e) {
    fail(std::string("an exception other than util::Error escaped (") + typeid(e).name() + "): " + e.what());
  } catch (...) {
    fail("an exception that is not a std::exception escaped");
  }
}

// What every loaded volume must satisfy: positive dims within io::kMaxVoxels, byteSize() equal to the
// voxel count times the type's size, every byte addressable (all are read, so ASan sees a short
// buffer), positive finite spacing, finite origin and direction with an invertible direction.
// `who` names the loader in the message.
void checkVolume(const volume::Volume& v, const std::string& who);

// A progress callback (util::Progress) that never cancels and checks the
// documented contract: every value in [0, 1], never decreasing.
std::function<bool(double)> checkedProgress(const std::string& who);

}  // namespace tessera::fuzz
