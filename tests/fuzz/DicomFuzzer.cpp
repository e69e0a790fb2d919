// SPDX-License-Identifier: MIT
// Fuzz target "dicom": loaders::readDicom (app/io/Dicom.h) on one file - the scan (preamble check,
// GDCM's parse up to the pixel data, series grouping, the reasons for skipping), then the series read
// (geometry from positions and orientation, rescale, decoding through GDCM). GDCM itself is Debian's
// uninstrumented build: a crash inside it surfaces as a signal, but ASan sees only our side.
#include <cstddef>
#include <cstdint>

#include "app/io/Dicom.h"
#include "tests/fuzz/FuzzChecks.h"
#include "tests/fuzz/ScratchFolder.h"

using namespace tessera;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path input = fuzz::ScratchFolder::get().write("input.dcm", data, size);
  fuzz::refusalsAllowed([&] {
    const loaders::DicomVolume d = loaders::readDicom(input, fuzz::checkedProgress("readDicom"));
    fuzz::checkVolume(d.volume, "readDicom");
  });
  return 0;
}
