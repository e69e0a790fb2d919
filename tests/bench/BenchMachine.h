// SPDX-License-Identifier: MIT
#pragma once
// What tessera-bench reads about the machine and the build it runs on (CPU model, git commit, load
// average, CPU time other processes took), the wall clock it times with, and shell quoting for the
// command line it records.
#include <chrono>
#include <string>
#include <string_view>

namespace tessera::bench {

using Clock = std::chrono::steady_clock;

// Milliseconds since t0.
double msSince(Clock::time_point t0);

// The argument as a POSIX shell word: unchanged when it needs no quoting, else in single quotes.
std::string shellQuote(std::string_view a);

std::string cpuModel();
// "built from X", plus HEAD at run time when the tree has moved on since the build.
std::string gitCommit();
std::string loadAverage();  // /proc/loadavg: the 1, 5 and 15 minute averages
std::string nowText();      // the current UTC time, "YYYY-MM-DD HH:MM:SS UTC"

// CPU time the whole machine and this process have used so far (/proc/stat, /proc/self/stat, in clock
// ticks of 1/100 s): the difference over an experiment is what other processes took from it. The machine
// the benchmarks run on is shared; this says how much a number was disturbed.
struct CpuSample {
  double machineTicks = 0.0, selfTicks = 0.0;
  Clock::time_point when = Clock::now();
};

CpuSample sampleCpu();

// Cores' worth of CPU other processes used between two samples (0 on an otherwise idle machine).
double otherCores(const CpuSample& a, const CpuSample& b);

}  // namespace tessera::bench
