// SPDX-License-Identifier: MIT
// Fuzz target "nrrd": core's NRRD reader (core/io/NrrdVolumeIO.h) - readNrrdHeader, then readNrrd
// on the same file - with the checks that the volume matches its header, that it is a sound volume
// (FuzzChecks.h), and that writeNrrd + readNrrd gives it back: the same voxels, dims and type, the
// same geometry up to rounding (the writer stores direction x spacing, the reader splits it again).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/io/NrrdVolumeIO.h"
#include "tests/fuzz/FuzzChecks.h"
#include "tests/fuzz/ScratchFolder.h"

using namespace tessera;

namespace {

bool near(const glm::dvec3& a, const glm::dvec3& b) {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(a[i] - b[i]) <= 1e-12 * std::max({1.0, std::abs(a[i]), std::abs(b[i])}))) return false;
  return true;
}

void checkRoundTrip(const volume::Volume& v) {
  const std::filesystem::path copy = fuzz::ScratchFolder::get().path() / "written.nrrd";
  try {
    io::writeNrrd(copy, v);
    const volume::Volume back = io::readNrrd(copy);
    fuzz::check(back.type() == v.type() && back.dims() == v.dims(),
                "writeNrrd + readNrrd changed the type or dims");
    fuzz::check(std::memcmp(back.bytes(), v.bytes(), v.byteSize()) == 0,
                "writeNrrd + readNrrd changed the voxels");
    const volume::Geometry &a = v.geometry(), &b = back.geometry();
    fuzz::check(near(a.spacing, b.spacing) && near(a.origin, b.origin) &&
                    near(a.direction[0], b.direction[0]) && near(a.direction[1], b.direction[1]) &&
                    near(a.direction[2], b.direction[2]),
                "writeNrrd + readNrrd changed the geometry beyond rounding");
  } catch (const util::Error& e) {
    fuzz::fail(std::string("readNrrd refuses what writeNrrd wrote: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path input = fuzz::ScratchFolder::get().write("input.nrrd", data, size);
  fuzz::refusalsAllowed([&] {
    const io::NrrdLayout layout = io::readNrrdHeader(input);
    const volume::Volume v = io::readNrrd(input);
    fuzz::check(layout.encoding == "raw", "readNrrd accepted encoding '" + layout.encoding + "'");
    fuzz::check(v.dims() == layout.geometry.dims && v.type() == layout.type,
                "readNrrd's volume disagrees with readNrrdHeader's layout");
    fuzz::checkVolume(v, "readNrrd");
    checkRoundTrip(v);
  });
  return 0;
}
