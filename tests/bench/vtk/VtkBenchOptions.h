// SPDX-License-Identifier: MIT
#pragma once
// The command line of tessera-vtk-bench.
#include <string>

#include "tests/bench/vtk/VtkBenchConfig.h"

namespace tessera::vtkbench {

extern const char* const kUsage;

// Throws std::invalid_argument with a message for a bad argument. --help sets help.
Config parseOptions(int argc, char** argv, bool& help);

}  // namespace tessera::vtkbench
