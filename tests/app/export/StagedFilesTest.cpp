// SPDX-License-Identifier: MIT
// All-or-nothing writes: temporaries beside the final names, renamed on commit, removed otherwise.
#include "app/export/StagedFiles.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/app/export/ExportTestScene.h"

namespace tessera::exporting {
namespace {

namespace fs = std::filesystem;
using testing::fileBytes;
using testing::filesIn;
using testing::scratchFolder;

TEST(StagedFiles, CommitRenamesEveryFileIntoPlace) {
  const fs::path dir = scratchFolder("staged-commit");
  std::ofstream(dir / "b.png") << "old";
  StagedFiles staged;
  const fs::path ta = staged.stage(dir / "a.png"), tb = staged.stage(dir / "b.png");
  EXPECT_EQ(ta.parent_path(), dir);
  EXPECT_EQ(ta.extension(), ".png") << "OpenImageIO picks the format by it";
  EXPECT_EQ(ta.filename().string().front(), '.') << "hidden while being written";
  std::ofstream(ta) << "A";
  std::ofstream(tb) << "B";
  EXPECT_EQ(fileBytes(dir / "b.png"), "old") << "untouched until the commit";
  EXPECT_EQ(staged.commit(), (std::vector<fs::path>{dir / "a.png", dir / "b.png"}));
  EXPECT_EQ(fileBytes(dir / "a.png"), "A");
  EXPECT_EQ(fileBytes(dir / "b.png"), "B");
  EXPECT_EQ(filesIn(dir).size(), 2u);
}

TEST(StagedFiles, WithoutCommitNothingStays) {
  const fs::path dir = scratchFolder("staged-discard");
  {
    StagedFiles staged;
    std::ofstream(staged.stage(dir / "a.png")) << "A";
    staged.stage(dir / "never-written.png");
  }
  EXPECT_TRUE(filesIn(dir).empty());
}

}  // namespace
}  // namespace tessera::exporting
