// SPDX-License-Identifier: MIT
// Fuzz target "scene": io::parseScene on JSON scene text (core/io/Scene.h), and writeScene's
// promise that parseScene(writeScene(s)) gives back s - checked as a fixed point of the text, since
// Scene has no operator==.
//
// Relative volume paths resolve against the scratch folder, which holds an empty file for each file
// format (volume.nrrd, .raw, .nii.gz, .mha, .dcm) and a folder "series" (DICOM, image stacks), so
// that scenes naming them get past the existence check (parseScene reads no voxels).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/Scene.h"
#include "tests/fuzz/FuzzChecks.h"
#include "tests/fuzz/ScratchFolder.h"

using namespace tessera;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fuzz::ScratchFolder& scratch = fuzz::ScratchFolder::get();
  for (const char* name : {"volume.nrrd", "volume.raw", "volume.nii.gz", "volume.mha", "volume.dcm"})
    scratch.write(name, nullptr, 0);
  std::filesystem::create_directories(scratch.path() / "series");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path& base = fuzz::ScratchFolder::get().path();
  fuzz::refusalsAllowed([&] {
    const io::Scene scene = io::parseScene(text, "fuzz.json", base);
    const std::string written = io::writeScene(scene);
    std::string rewritten;
    try {
      rewritten = io::writeScene(io::parseScene(written, "written.json", base));
    } catch (const util::Error& e) {
      fuzz::fail(std::string("parseScene refuses what writeScene wrote: ") + e.what() + "\n" + written);
    }
    fuzz::check(rewritten == written,
                "parseScene(writeScene(s)) differs from s:\n" + written + "\nbecame\n" + rewritten);
  });
  return 0;
}
