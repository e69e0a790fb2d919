// SPDX-License-Identifier: MIT
// Fuzz target "dicom": loaders::readDicom (app/io/Dicom.h) on one file, as the programs call it: the
// scan and the series read run in the DICOM worker process (tessera-dicom-worker, built here with the
// same sanitizers), so an abort inside GDCM (Debian's uninstrumented build) ends the worker and comes
// back as a refusal naming the file - which is what this target checks the program survives. A
// sanitizer report inside the worker (our decoder code) is still a finding: the worker is told to exit
// with kSanitizerExit on a report, and that exit status, unlike GDCM's signals, aborts this process.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>

#include "app/io/Dicom.h"
#include "tests/fuzz/FuzzChecks.h"
#include "tests/fuzz/ScratchFolder.h"

using namespace tessera;

namespace {

constexpr int kSanitizerExit = 86;

void appendOption(const char* variable, const std::string& options) {
  const char* now = std::getenv(variable);
  const std::string value = (now && *now ? std::string(now) + ":" : std::string()) + options;
  ::setenv(variable, value.c_str(), 1);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // For the worker processes: a report exits with kSanitizerExit (not SIGABRT, which is GDCM's), and
  // an allocation the header asks for that cannot be had is std::bad_alloc, as in a release build.
  const std::string exit = "abort_on_error=0:exitcode=" + std::to_string(kSanitizerExit);
  appendOption("ASAN_OPTIONS", exit + ":allocator_may_return_null=1:detect_leaks=0");  // a worker lives for one input
  appendOption("UBSAN_OPTIONS", exit + ":halt_on_error=1");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path input = fuzz::ScratchFolder::get().write("input.dcm", data, size);
  try {
    const loaders::DicomVolume d = loaders::readDicom(input, fuzz::checkedProgress("readDicom"));
    fuzz::checkVolume(d.volume, "readDicom");
  } catch (const util::Error& e) {
    const std::string what = e.what();
    if (what.find("exit status " + std::to_string(kSanitizerExit)) != std::string::npos ||
        what.find("<dicom worker>") != std::string::npos) {
      std::fprintf(stderr, "dicom worker finding: %s\n", what.c_str());
      std::abort();
    }
  }
  return 0;
}
