// SPDX-License-Identifier: MIT
// checkStructure passes every sound shared file and refuses lengths that do not fit.
#include <gtest/gtest.h>

#include <fstream>

#include "app/io/Dicom.h"
#include "app/io/DicomPrecheck.h"
#include "tests/app/io/LoaderChecks.h"

namespace tessera::loaders {
namespace {
namespace fs = std::filesystem;
const fs::path kData = TESSERA_SHARED_DATA_DIR;

TEST(DicomPrecheck, SoundFilesPass) {
  for (const char* f : {"CT_small.dcm", "693_J2KR.dcm", "693_UNCI.dcm", "JPEG-LL.dcm", "eCT_Supplemental.dcm",
                        "rtdose.dcm", "rtplan.dcm", "liver.dcm", "ExplVR_BigEnd.dcm", "bad_sequence.dcm"}) {
    const fs::path p = kData / "dicom-edge" / f;
    ASSERT_TRUE(fs::exists(p)) << p << " is missing: the shared test data must be present";
    EXPECT_EQ(dicom::checkStructure(p), "") << f;
  }
  for (const auto& e : fs::directory_iterator(kData / "ct-j2k-siemens20"))
    EXPECT_EQ(dicom::checkStructure(e.path()), "") << e.path();
}

TEST(DicomPrecheck, LengthsBeyondTheFileAreRefused) {
  EXPECT_NE(dicom::checkStructure(kData / "dicom-edge/MR_truncated.dcm").find("claims 8192 bytes, 8130 are left"),
            std::string::npos);
  // The fuzzer's 244-byte file whose private OB element claims 1 GiB (GDCM would allocate it).
  const fs::path crash = fs::path(TESSERA_SOURCE_DIR) / "tests/fuzz/regressions/dicom/private-ob-element-claims-1gib.dcm";
  ASSERT_TRUE(fs::exists(crash));
  EXPECT_NE(dicom::checkStructure(crash).find("claims"), std::string::npos) << dicom::checkStructure(crash);
}

class DicomPrecheckFiles : public LoaderTest {};

TEST_F(DicomPrecheckFiles, UndefinedLengthsNeedTheirDelimiters) {
  // Explicit VR little endian without a preamble: an SQ of undefined length holding one item that
  // is never closed, then the end of the file.
  const unsigned char bytes[] = {0x08, 0x00, 0x05, 0x00, 'C', 'S', 0x02, 0x00, 'I', 'S',          // (0008,0005) CS
                                 0x08, 0x00, 0x15, 0x11, 'S', 'Q', 0, 0, 0xFF, 0xFF, 0xFF, 0xFF,  // (0008,1115) SQ
                                 0xFE, 0xFF, 0x00, 0xE0, 0xFF, 0xFF, 0xFF, 0xFF};                 // item, undefined
  const fs::path p = dir_ / "open-sequence.dcm";
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes), sizeof bytes);
  EXPECT_NE(dicom::checkStructure(p).find("no delimiter"), std::string::npos) << dicom::checkStructure(p);
  expectRefused(p, "damaged", [](const fs::path& q) { return readDicom(q); });
  // A short string VR with an undefined length is not allowed at all.
  const unsigned char bad[] = {0x08, 0x00, 0x05, 0x00, 'C', 'S', 0xFF, 0xFF, 'I', 'S'};
  const fs::path q = dir_ / "bad-length.dcm";
  std::ofstream(q, std::ios::binary).write(reinterpret_cast<const char*>(bad), sizeof bad);
  EXPECT_NE(dicom::checkStructure(q).find("claims"), std::string::npos) << dicom::checkStructure(q);
}

}  // namespace
}  // namespace tessera::loaders
