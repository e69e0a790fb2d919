// SPDX-License-Identifier: MIT
#pragma once
// The driver: runs every planned job in a child process (this program with --job), then reads their
// files back, renders the references, compares, and writes frames.csv, summary.csv and summary.md
// (also printed to stdout). Progress goes to stderr.
#include "tests/bench/vtk/VtkBenchConfig.h"

namespace tessera::vtkbench {

constexpr int kExitError = 1, kExitUsage = 2, kExitBadOutput = 3, kExitJobFailed = 4;

// The exit status: 0, kExitBadOutput (--check-output found a problem) or kExitJobFailed.
int runDriver(const Config& c);

}  // namespace tessera::vtkbench
