// SPDX-License-Identifier: MIT
// Fuzz target "metaimage": loaders::readMetaImage (app/io/VolumeLoader.h) on a .mha file - the
// header parser, attached or detached data, HeaderSize, raw voxels of every element type through
// readRawFile, zlib CompressedData through the inflater.
#include <cstddef>
#include <cstdint>

#include "app/io/VolumeLoader.h"
#include "tests/fuzz/FuzzChecks.h"
#include "tests/fuzz/ScratchFolder.h"

using namespace tessera;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path input = fuzz::ScratchFolder::get().write("input.mha", data, size);
  fuzz::refusalsAllowed([&] {
    const volume::Volume v = loaders::readMetaImage(input, fuzz::checkedProgress("readMetaImage"));
    fuzz::checkVolume(v, "readMetaImage");
  });
  return 0;
}
