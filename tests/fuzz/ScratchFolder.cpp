// SPDX-License-Identifier: MIT
#include "tests/fuzz/ScratchFolder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace tessera::fuzz {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void harnessError(const std::string& what) {
  std::fprintf(stderr, "tessera fuzz harness: %s\n", what.c_str());
  std::abort();
}

fs::path baseFolder() {
  if (const char* dir = std::getenv("TESSERA_FUZZ_TMPDIR"); dir && *dir) return dir;
  std::error_code ec;
  if (fs::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0) return "/dev/shm";
  const fs::path tmp = fs::temp_directory_path(ec);
  return ec ? fs::path("/tmp") : tmp;
}

}  // namespace

ScratchFolder::ScratchFolder() : path_(baseFolder() / ("tessera-fuzz-" + std::to_string(::getpid()))) {
  std::error_code ec;
  fs::create_directories(path_, ec);
  if (ec) harnessError("cannot create the scratch folder " + path_.string() + ": " + ec.message());
}

ScratchFolder::~ScratchFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

const ScratchFolder& ScratchFolder::get() {
  static const ScratchFolder folder;
  return folder;
}

fs::path ScratchFolder::write(const std::string& name, const std::uint8_t* data, std::size_t size) const {
  fs::path file = path_ / name;
  // Plain POSIX calls: this runs once per input, at tens of thousands of inputs per second.
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) harnessError("cannot open " + file.string() + " for writing");
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) harnessError("cannot write " + file.string());
    done += std::size_t(n);
  }
  ::close(fd);
  return file;
}

}  // namespace tessera::fuzz
