// SPDX-License-Identifier: MIT
#pragma once
// The process side of tessera-vtk-bench: memory from /proc/self/status, and running this program again
// as a child for one job.
#include <string>
#include <vector>

namespace tessera::vtkbench {

struct MemorySample {
  double rssMiB = 0.0;   // VmRSS
  double peakMiB = 0.0;  // VmHWM: the peak RSS since the start or since the last resetPeakRss()
};
MemorySample readMemory();
// Resets VmHWM to the current RSS (writes 5 to /proc/self/clear_refs, Linux 4.0 and later); false when
// the kernel refused, and the peak then counts from the start of the process.
bool resetPeakRss();

// Runs /proc/self/exe with the arguments and waits: the exit status, or 128 + the signal that ended
// it, or -1 when it could not be started.
int runSelf(const std::vector<std::string>& args);

}  // namespace tessera::vtkbench
