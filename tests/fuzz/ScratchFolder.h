// SPDX-License-Identifier: MIT
#pragma once
// tessera::fuzz::ScratchFolder - where a fuzz target puts its input when the parser under test reads
// a path rather than bytes (every volume loader does).
//
// One folder per process, so that parallel fuzzers (-jobs, -fork) never share files:
// $TESSERA_FUZZ_TMPDIR, else /dev/shm (no disk writes per input), else the system temp folder, then
// "tessera-fuzz-<pid>". It is created on first use and removed at normal exit; a crashed run leaves it
// behind (scripts/fuzz.sh removes the parent it chose). Detached data files named by an input
// ("data file: x.raw", "ElementDataFile = x.raw") resolve inside it, so an input can only reach the
// files it names by absolute path.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace tessera::fuzz {

class ScratchFolder {
 public:
  // The process's folder (created on the first call).
  static const ScratchFolder& get();

  const std::filesystem::path& path() const { return path_; }

  // Writes size bytes to path()/name, replacing the file's previous contents; returns its path.
  // Aborts (a harness failure, not a finding in the parser) when the file cannot be written.
  std::filesystem::path write(const std::string& name, const std::uint8_t* data, std::size_t size) const;

  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

 private:
  ScratchFolder();
  std::filesystem::path path_;
};

}  // namespace tessera::fuzz
