// SPDX-License-Identifier: MIT
// What tessera-bench reads about the machine and the build (BenchMachine.h).
#include "tests/bench/BenchMachine.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iterator>
#include <sstream>

#include "BenchBuildInfo.h"  // generated: TESSERA_BENCH_BUILD_COMMIT

#ifndef TESSERA_SOURCE_DIR
#define TESSERA_SOURCE_DIR ""
#endif

namespace tessera::bench {
namespace {

std::string firstLine(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[256];
    if (std::fgets(buf, sizeof buf, p)) out = buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::string shellQuote(std::string_view a) {
  if (!a.empty() && a.find_first_of(" \t\"'$\\;&|<>*?()") == std::string_view::npos) return std::string(a);
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown CPU";
}

std::string gitCommit() {
  std::string text = std::string("built from ") + TESSERA_BENCH_BUILD_COMMIT;
  const std::string dir = TESSERA_SOURCE_DIR;
  if (dir.empty()) return text;
  const std::string head = firstLine("git -C " + shellQuote(dir) + " rev-parse HEAD 2>/dev/null");
  if (!head.empty() && std::string_view(TESSERA_BENCH_BUILD_COMMIT).substr(0, head.size()) != head)
    text += "; HEAD is now " + head + " (rebuild to measure it)";
  return text;
}

std::string loadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string one, five, fifteen;
  f >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

std::string nowText() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

CpuSample sampleCpu() {
  CpuSample c;
  {
    std::ifstream f("/proc/stat");
    std::string cpu;
    double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
    if (f >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal)
      c.machineTicks = user + nice + system + irq + softirq + steal;
  }
  {
    std::ifstream f("/proc/self/stat");
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    // Fields after the command name (which may hold spaces) start after the last ')': state is field 3,
    // utime and stime are fields 14 and 15.
    const auto close = text.rfind(')');
    if (close != std::string::npos) {
      std::istringstream rest(text.substr(close + 1));
      std::string field;
      double utime = 0, stime = 0;
      for (int i = 3; i <= 15 && rest >> field; ++i) {
        if (i == 14) utime = std::atof(field.c_str());
        if (i == 15) stime = std::atof(field.c_str());
      }
      c.selfTicks = utime + stime;
    }
  }
  c.when = Clock::now();
  return c;
}

double otherCores(const CpuSample& a, const CpuSample& b) {
  const double seconds = std::chrono::duration<double>(b.when - a.when).count();
  if (seconds <= 0.0) return 0.0;
  const double others = (b.machineTicks - a.machineTicks) - (b.selfTicks - a.selfTicks);
  return std::max(0.0, others / 100.0 / seconds);
}

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace tessera::bench
