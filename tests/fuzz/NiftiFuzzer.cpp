// SPDX-License-Identifier: MIT
// Fuzz target "nifti": loaders::readNifti (app/io/VolumeLoader.h). Most of the parsing is VTK's
// vtkNIFTIImageReader; ours is what follows it (error collection, form matrix to LPS, rescale, the
// conversion to an engine volume), and the volume must be sound (FuzzChecks.h) whatever VTK made of
// the header. The input is written as input.nii.gz: VTK reads it through zlib's gzopen, which reads
// gzip and plain files alike, so both kinds of seed reach the parser.
#include <cstddef>
#include <cstdint>

#include "app/io/VolumeLoader.h"
#include "tests/fuzz/FuzzChecks.h"
#include "tests/fuzz/ScratchFolder.h"
#include "vtkOutputWindow.h"

using namespace tessera;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // VTK's error messages still reach the loader's ErrorEvent observer; only the printing stops.
  vtkOutputWindow::GetInstance()->SetDisplayMode(vtkOutputWindow::NEVER);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path input = fuzz::ScratchFolder::get().write("input.nii.gz", data, size);
  fuzz::refusalsAllowed([&] {
    const volume::Volume v = loaders::readNifti(input, fuzz::checkedProgress("readNifti"));
    fuzz::checkVolume(v, "readNifti");
  });
  return 0;
}
