// SPDX-License-Identifier: MIT
// tessera-vtk-bench: the same scenes through vtkTesseraVolumeMapper, vtkFixedPointVolumeRayCastMapper and
// vtkGPUVolumeRayCastMapper in real render windows - orbit frame times, the first frame, peak RSS and
// the error against the reference renderer (VtkBenchDriver), each scene x preset x projection x mapper
// in a child process of its own (VtkBenchJob, reached through --job). Run it under a display
// (tests/plugins/with-xvfb.sh). `tessera-vtk-bench --help` lists the options.
#include <exception>
#include <iostream>
#include <stdexcept>

#include "tests/bench/vtk/VtkBenchDriver.h"
#include "tests/bench/vtk/VtkBenchJob.h"
#include "tests/bench/vtk/VtkBenchOptions.h"

int main(int argc, char** argv) {
  using namespace tessera::vtkbench;
  Config c;
  bool help = false;
  try {
    c = parseOptions(argc, argv, help);
  } catch (const std::invalid_argument& e) {
    std::cerr << "tessera-vtk-bench: " << e.what() << "\n\n" << kUsage;
    return kExitUsage;
  }
  if (help) {
    std::cout << kUsage;
    return 0;
  }
  try {
    return c.job.empty() ? runDriver(c) : runJob(c, parseJob(c.job));
  } catch (const std::exception& e) {
    std::cerr << "tessera-vtk-bench" << (c.job.empty() ? "" : " (job " + c.job + ")") << ": " << e.what()
              << "\n";
    return kExitError;
  }
}
