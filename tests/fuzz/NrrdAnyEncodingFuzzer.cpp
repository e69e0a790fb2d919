// SPDX-License-Identifier: MIT
// Fuzz target "nrrd-any": the application's NRRD reader, loaders::readNrrdAnyEncoding
// (app/io/VolumeLoader.h): core's header parser, then raw voxels or the streamed gzip inflater with its
// exact size check. The volume must be sound (FuzzChecks.h), the reported encoding one it reads, and
// the progress callback kept to its contract.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/io/VolumeLoader.h"
#include "tests/fuzz/FuzzChecks.h"
#include "tests/fuzz/ScratchFolder.h"

using namespace tessera;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path input = fuzz::ScratchFolder::get().write("input.nrrd", data, size);
  fuzz::refusalsAllowed([&] {
    std::string encoding;
    const volume::Volume v =
        loaders::readNrrdAnyEncoding(input, fuzz::checkedProgress("readNrrdAnyEncoding"), &encoding);
    fuzz::check(encoding == "raw" || encoding == "gzip",
                "readNrrdAnyEncoding accepted encoding '" + encoding + "'");
    fuzz::checkVolume(v, "readNrrdAnyEncoding");
  });
  return 0;
}
