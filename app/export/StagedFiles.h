// SPDX-License-Identifier: MIT
#pragma once
// Files written all-or-nothing: each is written to a hidden temporary beside its final name and renamed
// into place only when every file of the export is complete, so a failed or cancelled export leaves no
// partial file and no partial orbit (an existing file of the same name stays until it is replaced).
//
// The temporary keeps the final extension (OpenImageIO picks the format by it):
// folder/.name.png.partial-<pid>-<n>.png. rename() is atomic within a folder on POSIX. If a rename
// fails part-way through commit(), the files already renamed are removed again (best effort) and the
// error names the file. Destroying an uncommitted StagedFiles removes its temporaries.
#include <filesystem>
#include <vector>

namespace tessera::exporting {

class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  // Reserves the temporary for a final file and returns it; the caller writes it.
  std::filesystem::path stage(const std::filesystem::path& finalFile);
  // Renames every temporary onto its final name; returns the final names in staging order.
  std::vector<std::filesystem::path> commit();
  // Removes the temporaries now (also done by the destructor).
  void discard() noexcept;

 private:
  struct Entry {
    std::filesystem::path temporary, final;
  };
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace tessera::exporting
