// SPDX-License-Identifier: MIT
#include "app/export/StagedFiles.h"

#include <unistd.h>

#include <atomic>
#include <string>
#include <system_error>

#include "core/util/Error.h"

namespace tessera::exporting {
namespace {

namespace fs = std::filesystem;

std::atomic<unsigned> counter{0};

}  // namespace

StagedFiles::~StagedFiles() {
  discard();
}

fs::path StagedFiles::stage(const fs::path& finalFile) {
  if (finalFile.filename().empty()) throw util::Error(finalFile.string(), "", "not a file name");
  const std::string name = finalFile.filename().string();
  fs::path temporary = finalFile;
  temporary.replace_filename("." + name + ".partial-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter++) + finalFile.extension().string());
  entries_.push_back({temporary, finalFile});
  return temporary;
}

std::vector<fs::path> StagedFiles::commit() {
  std::vector<fs::path> done;
  for (const Entry& e : entries_) {
    std::error_code ec;
    fs::rename(e.temporary, e.final, ec);
    if (ec) {
      for (const fs::path& f : done) fs::remove(f, ec);
      discard();
      throw util::Error(e.final.string(), "", "cannot move the finished file into place: " + ec.message());
    }
    done.push_back(e.final);
  }
  committed_ = true;
  entries_.clear();
  return done;
}

void StagedFiles::discard() noexcept {
  if (committed_) return;
  for (const Entry& e : entries_) {
    std::error_code ec;
    fs::remove(e.temporary, ec);
  }
  entries_.clear();
}

}  // namespace tessera::exporting
