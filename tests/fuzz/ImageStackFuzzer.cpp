// SPDX-License-Identifier: MIT
// Fuzz target "stack": loaders::readImageStack (app/io/VolumeLoader.h) on one file, input.tif - a
// single image or a multi-page TIFF, read through OpenImageIO (which takes other formats too when the
// bytes are not TIFF). OpenImageIO and libtiff are Debian's uninstrumented builds: what this target
// checks is our side - page listing, the size and type checks, the allocation for what the header
// claims - and that the volume is sound (FuzzChecks.h).
#include <cstddef>
#include <cstdint>

#include "app/io/VolumeLoader.h"
#include "tests/fuzz/FuzzChecks.h"
#include "tests/fuzz/ScratchFolder.h"

using namespace tessera;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path input = fuzz::ScratchFolder::get().write("input.tif", data, size);
  fuzz::refusalsAllowed([&] {
    const volume::Volume v =
        loaders::readImageStack(input, glm::dvec3(0.5, 0.5, 2.0), fuzz::checkedProgress("readImageStack"));
    fuzz::checkVolume(v, "readImageStack");
  });
  return 0;
}
