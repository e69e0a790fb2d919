// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchProcess.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tessera::vtkbench {
namespace {

// The kB value of a /proc/self/status line "Key:   1234 kB", in MiB.
bool statusValue(const std::string& line, const char* key, double& mib) {
  const std::string k = std::string(key) + ":";
  if (line.rfind(k, 0) != 0) return false;
  std::istringstream rest(line.substr(k.size()));
  double kb = 0.0;
  rest >> kb;
  mib = kb / 1024.0;
  return true;
}

}  // namespace

MemorySample readMemory() {
  MemorySample m;
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    statusValue(line, "VmRSS", m.rssMiB);
    statusValue(line, "VmHWM", m.peakMiB);
  }
  return m;
}

bool resetPeakRss() {
  std::ofstream f("/proc/self/clear_refs");
  if (!f) return false;
  f << "5\n";
  f.close();
  return bool(f);
}

int runSelf(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string self = "/proc/self/exe";
  argv.push_back(self.data());
  std::vector<std::string> copies = args;
  for (auto& a : copies) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace tessera::vtkbench
