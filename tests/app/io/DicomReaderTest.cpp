// SPDX-License-Identifier: MIT
// The DICOM loader on the shared real files (checked against pydicom's reading, made at build time by
// dicom-reference.py) and on synthetic series written by the tests for each geometry case and
// transfer syntax.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "app/io/Dicom.h"
#include "core/util/Json.h"
#include "tests/app/io/LoaderChecks.h"
#include "tests/app/io/support/DicomSeriesWriter.h"

namespace tessera::loaders {
namespace {
namespace fs = std::filesystem;
using testing::SeriesSpec;
using testing::storedValue;

const fs::path kData = TESSERA_SHARED_DATA_DIR;

const util::Json& reference() {
  static const util::Json json = [] {
    std::ifstream in(TESSERA_DICOM_REFERENCE);
    if (!in) throw std::runtime_error(std::string("missing ") + TESSERA_DICOM_REFERENCE + " (made by dicom-reference.py)");
    std::stringstream ss;
    ss << in.rdbuf();
    return util::Json::parse(ss.str(), TESSERA_DICOM_REFERENCE);
  }();
  return json;
}

glm::dvec3 vec(const util::Json& j) {
  const auto& a = j.asArray();
  return {a.at(0).asNumber(), a.at(1).asNumber(), a.at(2).asNumber()};
}

// Our reading of `name` agrees with pydicom's: geometry, range and 32 voxels.
void expectMatchesReference(const std::string& name) {
  SCOPED_TRACE(name);
  const fs::path p = kData / name;
  ASSERT_TRUE(fs::exists(p)) << p << " is missing: the shared test data (../shared/data) must be present";
  const util::Json* ref = reference().find(name);
  ASSERT_NE(ref, nullptr);
  const DicomVolume d = readDicom(p);
  const volume::Geometry& g = d.volume.geometry();
  EXPECT_EQ(glm::dvec3(g.dims), vec(*ref->find("dims")));
  EXPECT_NEAR(glm::length(g.spacing - vec(*ref->find("spacing"))), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(g.origin - vec(*ref->find("origin"))), 0.0, 1e-4);
  EXPECT_NEAR(glm::length(g.direction[0] - vec(*ref->find("row"))), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(g.direction[1] - vec(*ref->find("column"))), 0.0, 1e-6);
  EXPECT_NEAR(d.volume.minValue(), ref->find("min")->asNumber(), 1e-5);
  EXPECT_NEAR(d.volume.maxValue(), ref->find("max")->asNumber(), 1e-5);
  for (const util::Json& s : ref->find("samples")->asArray()) {
    const auto& a = s.asArray();
    const int i = int(a[0].asNumber()), j = int(a[1].asNumber()), k = int(a[2].asNumber());
    EXPECT_NEAR(d.volume.value(i, j, k), a[3].asNumber(), 1e-5) << "voxel " << i << "," << j << "," << k;
  }
}

TEST(DicomReader, LidcChestSeriesMatchesPydicom) {
  expectMatchesReference("ct-chest-lidc0314");
  const DicomVolume d = readDicom(kData / "ct-chest-lidc0314");
  EXPECT_EQ(d.volume.type(), volume::VoxelType::Int16);
  EXPECT_EQ(d.meta.modality, "CT");
  EXPECT_EQ(d.meta.units, "HU");
  EXPECT_EQ(d.meta.transferSyntax, "implicit VR little endian");
  EXPECT_TRUE(d.warnings.empty());
  ASSERT_FALSE(d.meta.windows.empty());
  EXPECT_EQ(d.meta.windows[0].centre, -450.0);
}

TEST(DicomReader, SingleFilesMatchPydicom) {
  for (const char* n : {"CT_small", "MR_small", "693_UNCI", "693_UNCR", "eCT_Supplemental", "rtdose"})
    expectMatchesReference(std::string("dicom-edge/") + n + ".dcm");
}

TEST(DicomReader, EnhancedCtAndDoseGridAreVolumes) {
  const DicomVolume ct = readDicom(kData / "dicom-edge/eCT_Supplemental.dcm");
  EXPECT_EQ(ct.volume.dims(), glm::ivec3(512, 512, 2));
  const DicomVolume dose = readDicom(kData / "dicom-edge/rtdose.dcm");
  EXPECT_EQ(dose.volume.dims(), glm::ivec3(10, 10, 15));
  EXPECT_EQ(dose.volume.type(), volume::VoxelType::Float32);
  EXPECT_EQ(dose.meta.units, "RELATIVE");  // the file's Dose Units (GY would read "Gy")
}

TEST(DicomReader, Jpeg2000SiemensSeriesDecodes) {
  const fs::path p = kData / "ct-j2k-siemens20";
  ASSERT_TRUE(fs::exists(p)) << p << " is missing";
  const DicomVolume d = readDicom(p);
  EXPECT_EQ(d.volume.dims(), glm::ivec3(512, 512, 20));
  EXPECT_EQ(d.meta.transferSyntax, "JPEG 2000 lossless");
  EXPECT_NEAR(d.volume.geometry().spacing.x, 0.9766, 1e-4);
  EXPECT_NEAR(d.volume.geometry().spacing.z, 2.0, 1e-6);
  // Air outside the body at -1024 HU, soft tissue in the middle of the body, bone above 1000 HU.
  EXPECT_EQ(d.volume.minValue(), -1024.0);
  EXPECT_GT(d.volume.maxValue(), 1000.0);
  EXPECT_EQ(d.volume.value(0, 0, 0), -1024.0);
  EXPECT_NEAR(d.volume.value(256, 256, 10), 0.0, 200.0);
}

TEST(DicomReader, LosslessJpeg2000EqualsTheUncompressedFile) {
  const DicomVolume a = readDicom(kData / "dicom-edge/693_J2KR.dcm");
  const DicomVolume b = readDicom(kData / "dicom-edge/693_UNCR.dcm");
  ASSERT_EQ(a.volume.dims(), b.volume.dims());
  for (int j = 0; j < 512; ++j)
    for (int i = 0; i < 512; ++i) ASSERT_EQ(a.volume.value(i, j, 0), b.volume.value(i, j, 0)) << i << "," << j;
}

TEST(DicomReader, JpegLosslessAndJpeg2000SecondaryCapturesLoadWithAWarning) {
  for (const char* n : {"JPEG-LL.dcm", "JPEG2000.dcm", "bad_sequence.dcm", "J2K_pixelrep_mismatch.dcm"}) {
    SCOPED_TRACE(n);
    const DicomVolume d = readDicom(kData / "dicom-edge" / n);
    EXPECT_GT(d.volume.maxValue(), d.volume.minValue());
  }
  const DicomVolume sc = readDicom(kData / "dicom-edge/JPEG-LL.dcm");
  EXPECT_EQ(sc.volume.dims(), glm::ivec3(256, 1024, 1));
  EXPECT_FALSE(sc.warnings.empty());
  // A signed 13-bit CT in JPEG 2000 whose codestream says unsigned: air must come out near -1000.
  const DicomVolume mismatch = readDicom(kData / "dicom-edge/J2K_pixelrep_mismatch.dcm");
  EXPECT_LT(mismatch.volume.minValue(), -900.0);
}

TEST(DicomReader, NonVolumesAndBrokenFilesAreRefusedSayingWhat) {
  const std::vector<std::pair<const char*, const char*>> cases = {
      {"rtplan.dcm", "RT Plan Storage"},
      {"liver.dcm", "Segmentation"},
      {"SC_rgb.dcm", "colour image"},
      {"ExplVR_BigEnd.dcm", "colour image"},
      {"MR_truncated.dcm", "truncated"},
      {"badVR.dcm", "NumberOfFrames"},
      {"no_meta.dcm", "not a DICOM file"},
      {"meta_missing_tsyntax.dcm", "damaged"},
      {"emri_small.dcm", "without per-frame positions"},
      {"emri_small_jpeg_2k_lossless_too_short.dcm", "no delimiter (truncated?)"},
  };
  for (const auto& [name, part] : cases)
    expectRefused(kData / "dicom-edge" / name, part, [](const fs::path& p) { return readDicom(p); });
}

TEST(DicomReader, TheEdgeFolderListsEverySeriesAndSkipsWhatIsNotAnImage) {
  const DicomScan scan = scanDicom(kData / "dicom-edge");
  EXPECT_EQ(scan.filesRead, 21u);
  const auto skipped = [&](const std::string& file) {
    return std::any_of(scan.skipped.begin(), scan.skipped.end(), [&](const std::string& s) { return s.rfind(file, 0) == 0; });
  };
  for (const char* f : {"rtplan.dcm", "liver.dcm", "no_meta.dcm", "badVR.dcm"}) EXPECT_TRUE(skipped(f)) << f;
  // UNCI and UNCR are different images at one position: listed, but not as one volume.
  const auto it = std::find_if(scan.series.begin(), scan.series.end(),
                               [](const DicomSeries& s) { return s.meta.seriesDescription == "5/5mm Plain"; });
  ASSERT_NE(it, scan.series.end());
  EXPECT_NE(it->notLoadable.find("same position"), std::string::npos) << it->notLoadable;
  EXPECT_EQ(it->duplicateCopies, 1);  // 693_J2KR is a copy of 693_UNCR's SOP instance
  const int chosen = defaultSeries(scan);
  ASSERT_GE(chosen, 0);
  EXPECT_TRUE(scan.series[std::size_t(chosen)].notLoadable.empty());
  EXPECT_TRUE(scan.series[std::size_t(chosen)].meta.modality == "CT");
}

// ---- synthetic series --------------------------------------------------------------------------

class DicomSeriesTest : public LoaderTest {
 protected:
  // Expected HU of output slice z when slice z came from base value v.
  static double hu(const SeriesSpec& s, int v, int i, int j) { return storedValue(v, i, j) * s.slope + s.intercept; }
};

TEST_F(DicomSeriesTest, ShuffledFileNamesAreOrderedByPosition) {
  SeriesSpec s;
  s.slices = testing::evenSlices(9, 1.25, {-5.0, 3.0, 100.0});
  std::vector<int> names(9);
  std::iota(names.begin(), names.end(), 0);
  std::shuffle(names.begin(), names.end(), std::mt19937(7));
  for (int k = 0; k < 9; ++k) s.slices[std::size_t(k)].fileName = "IM" + std::to_string(names[std::size_t(k)]);
  testing::writeSeries(dir_, s);
  const DicomVolume d = readDicom(dir_);
  EXPECT_EQ(d.volume.dims(), glm::ivec3(16, 12, 9));
  EXPECT_DOUBLE_EQ(d.volume.geometry().spacing.z, 1.25);
  EXPECT_NEAR(glm::length(d.volume.geometry().origin - glm::dvec3(-5, 3, 100)), 0.0, 1e-6);
  EXPECT_EQ(d.volume.geometry().spacing.x, 0.5);
  EXPECT_EQ(d.volume.geometry().spacing.y, 0.75);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(d.volume.value(3, 2, k), hu(s, 10 * k, 3, 2)) << k;
  EXPECT_EQ(d.meta.seriesDescription, "Synthetic");
  ASSERT_EQ(d.meta.windows.size(), 2u);
  EXPECT_EQ(d.meta.windows[1].name, "BONE");
  EXPECT_EQ(d.meta.windows[1].width, 2000.0);
}

TEST_F(DicomSeriesTest, MissingSliceIsInterpolatedAndReported) {
  SeriesSpec s;
  s.slices = testing::evenSlices(6, 2.0);
  s.slices.erase(s.slices.begin() + 3);  // z = 6 mm is missing
  testing::writeSeries(dir_, s);
  const DicomVolume d = readDicom(dir_);
  ASSERT_EQ(d.volume.dims().z, 6);
  EXPECT_DOUBLE_EQ(d.volume.geometry().spacing.z, 2.0);
  EXPECT_EQ(d.volume.value(1, 1, 2), hu(s, 20, 1, 1));
  EXPECT_EQ(d.volume.value(1, 1, 3), hu(s, 30, 1, 1));  // halfway between its neighbours 20 and 40
  EXPECT_EQ(d.volume.value(1, 1, 4), hu(s, 40, 1, 1));
  ASSERT_FALSE(d.warnings.empty());
  EXPECT_NE(d.warnings[0].find("1 slice missing"), std::string::npos) << d.warnings[0];
}

TEST_F(DicomSeriesTest, GantryTiltKeepsEverySliceWhereTheFileSaysItIs) {
  SeriesSpec s;
  s.slices = testing::evenSlices(5, 3.0);
  const double t = std::tan(12.0 * 3.14159265358979323846 / 180.0);
  for (auto& sl : s.slices) sl.position.y = sl.position.z * t;
  testing::writeSeries(dir_, s);
  const DicomVolume d = readDicom(dir_);
  ASSERT_EQ(d.volume.dims().z, 5);
  for (int k = 0; k < 5; ++k)
    EXPECT_NEAR(glm::length(d.volume.geometry().indexToWorld({0, 0, k}) - s.slices[std::size_t(k)].position), 0.0, 1e-4);
  EXPECT_NE(d.warnings.at(0).find("gantry tilt of 12.00"), std::string::npos) << d.warnings[0];
}

TEST_F(DicomSeriesTest, ObliqueSeriesKeepsItsOrientation) {
  SeriesSpec s;
  const double a = 0.3;
  s.row = {std::cos(a), 0.0, std::sin(a)};
  s.column = {0.0, 1.0, 0.0};
  const glm::dvec3 normal = glm::cross(s.row, s.column);
  for (int k = 0; k < 4; ++k) {
    testing::SliceSpec sl;
    sl.position = glm::dvec3(1, 2, 3) + normal * (1.5 * k);
    sl.value = 10 * k;
    s.slices.push_back(sl);
  }
  std::reverse(s.slices.begin(), s.slices.end());
  testing::writeSeries(dir_, s);
  const DicomVolume d = readDicom(dir_);
  const volume::Geometry& g = d.volume.geometry();
  EXPECT_NEAR(glm::length(g.direction[0] - s.row), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(g.direction[2] - normal), 0.0, 1e-6);
  EXPECT_NEAR(g.spacing.z, 1.5, 1e-5);
  EXPECT_NEAR(glm::length(g.origin - glm::dvec3(1, 2, 3)), 0.0, 1e-5);
  EXPECT_EQ(d.volume.value(0, 0, 3), hu(s, 30, 0, 0));
}

TEST_F(DicomSeriesTest, TwoSeriesInOneFolderAreListedAndTheLargerIsTheDefault) {
  SeriesSpec big, small;
  big.slices = testing::evenSlices(8, 1.0);
  small.seriesUid = "1.2.826.0.1.3680043.8.498.2";
  small.description = "Small";
  small.slices = testing::evenSlices(3, 1.0);
  for (auto& sl : small.slices) sl.fileName = "small-" + std::to_string(sl.value) + ".dcm";
  testing::writeSeries(dir_ / "a", big);
  testing::writeSeries(dir_ / "b" / "c", small);
  const DicomScan scan = scanDicom(dir_);
  ASSERT_EQ(scan.series.size(), 2u);
  const int chosen = defaultSeries(scan);
  EXPECT_EQ(scan.series[std::size_t(chosen)].frames.size(), 8u);
  const std::size_t other = chosen == 0 ? 1 : 0;
  EXPECT_NE(scan.series[other].label.find("Small (CT, 3 images, 16x12)"), std::string::npos) << scan.series[other].label;
  EXPECT_EQ(readDicomSeries(scan.series[other]).volume.dims().z, 3);
}

TEST_F(DicomSeriesTest, MixedSizesInOneSeriesBecomeParts) {
  SeriesSpec s;
  s.slices = testing::evenSlices(6, 1.0);
  for (int k = 4; k < 6; ++k) s.slices[std::size_t(k)].columns = 8;
  testing::writeSeries(dir_, s);
  const DicomScan scan = scanDicom(dir_);
  ASSERT_EQ(scan.series.size(), 2u);
  EXPECT_NE(scan.series[0].label.find("part 1 of 2"), std::string::npos) << scan.series[0].label;
  EXPECT_EQ(readDicom(dir_).volume.dims(), glm::ivec3(16, 12, 4));
}

TEST_F(DicomSeriesTest, LocalizerIsSkipped) {
  SeriesSpec s;
  s.slices = testing::evenSlices(4, 1.0);
  s.slices[1].imageType = "ORIGINAL\\PRIMARY\\LOCALIZER";
  s.slices[1].position = {0, 0, 50};
  testing::writeSeries(dir_, s);
  const DicomScan scan = scanDicom(dir_);
  ASSERT_EQ(scan.skipped.size(), 1u);
  EXPECT_NE(scan.skipped[0].find("localizer"), std::string::npos);
  EXPECT_EQ(readDicom(dir_).volume.dims().z, 3);
}

TEST_F(DicomSeriesTest, DistinctImagesAtOnePositionAreRefused) {
  SeriesSpec s;
  s.slices = testing::evenSlices(4, 1.0);
  s.slices[2].position = s.slices[1].position;
  testing::writeSeries(dir_, s);
  expectRefused(dir_, "same position", [](const fs::path& p) { return readDicom(p); });
}

TEST_F(DicomSeriesTest, RescaleSlopeGivesFloatVoxels) {
  SeriesSpec s;
  s.slope = 0.5;
  s.intercept = 3.25;
  s.modality = "PT";
  s.slices = testing::evenSlices(3, 2.0);
  testing::writeSeries(dir_, s);
  const DicomVolume d = readDicom(dir_);
  EXPECT_EQ(d.volume.type(), volume::VoxelType::Float32);
  EXPECT_DOUBLE_EQ(d.volume.value(5, 4, 2), hu(s, 20, 5, 4));
}

TEST_F(DicomSeriesTest, EveryTransferSyntaxDecodesToTheSameVoxels) {
  const char* syntaxes[] = {"1.2.840.10008.1.2",      "1.2.840.10008.1.2.2",    "1.2.840.10008.1.2.4.70",
                            "1.2.840.10008.1.2.4.80", "1.2.840.10008.1.2.4.90", "1.2.840.10008.1.2.5",
                            "1.2.840.10008.1.2.4.57"};
  SeriesSpec plain;
  plain.slices = testing::evenSlices(3, 1.0);
  testing::writeSeries(dir_ / "plain", plain);
  const DicomVolume expected = readDicom(dir_ / "plain");
  for (const char* ts : syntaxes) {
    SCOPED_TRACE(ts);
    SeriesSpec s = plain;
    s.transferSyntax = ts;
    testing::writeSeries(dir_ / ts, s);
    const DicomVolume d = readDicom(dir_ / ts);
    ASSERT_EQ(d.volume.dims(), expected.volume.dims());
    EXPECT_EQ(0, std::memcmp(d.volume.bytes(), expected.volume.bytes(), d.volume.byteSize()));
  }
}

TEST_F(DicomSeriesTest, ProgressRisesAndCancellingThrowsWithoutAVolume) {
  SeriesSpec s;
  s.slices = testing::evenSlices(10, 1.0);
  testing::writeSeries(dir_, s);
  std::vector<double> seen;
  readDicom(dir_, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_GE(seen.size(), 20u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  int calls = 0;
  expectRefused(dir_, "cancelled", [&](const fs::path& p) { return readDicom(p, [&](double) { return ++calls < 15; }); });
}

TEST_F(DicomSeriesTest, ForeignFilesInTheFolderAreSkippedWithTheReason) {
  SeriesSpec s;
  s.slices = testing::evenSlices(3, 1.0);
  testing::writeSeries(dir_, s);
  std::ofstream(dir_ / "notes.txt") << "not DICOM";
  const DicomScan scan = scanDicom(dir_);
  ASSERT_EQ(scan.skipped.size(), 1u);
  EXPECT_EQ(scan.skipped[0], "notes.txt: not a DICOM file, or its header is damaged");
  EXPECT_EQ(readDicom(dir_).volume.dims().z, 3);
  expectRefused(dir_ / "empty", "no such file", [](const fs::path& p) { return readDicom(p); });
  fs::create_directories(dir_ / "empty");
  expectRefused(dir_ / "empty", "no DICOM series", [](const fs::path& p) { return readDicom(p); });
}

TEST_F(DicomSeriesTest, DicomDirLoadsTheFilesItListsAndOnlyThose) {
  SeriesSpec s;
  s.slices = testing::evenSlices(5, 1.5);
  for (std::size_t k = 0; k < s.slices.size(); ++k) s.slices[k].fileName = "IM" + std::to_string(k);
  const auto files = testing::writeSeries(dir_ / "SERIES1", s);
  testing::writeDicomDir(dir_, files);
  SeriesSpec decoy;  // a bigger series beside it that the DICOMDIR does not list
  decoy.seriesUid = "1.2.826.0.1.3680043.8.498.9";
  decoy.slices = testing::evenSlices(9, 1.0);
  testing::writeSeries(dir_ / "OTHER", decoy);
  // CD copies often come out in lower case: the file IDs still resolve.
  fs::rename(dir_ / "SERIES1", dir_ / "series1");
  const DicomVolume d = readDicom(dir_ / "DICOMDIR");
  EXPECT_EQ(d.volume.dims(), glm::ivec3(16, 12, 5));
  EXPECT_DOUBLE_EQ(d.volume.geometry().spacing.z, 1.5);
  EXPECT_EQ(readDicom(dir_).volume.dims().z, 9);  // the folder itself: the larger series
}

TEST_F(DicomSeriesTest, AThousandSliceSeriesReportsProgressAndCancelsPromptly) {
  SeriesSpec s;
  s.slices = testing::evenSlices(1000, 0.5);
  for (auto& sl : s.slices) sl.columns = sl.rows = 8;
  testing::writeSeries(dir_, s);
  std::vector<double> seen;
  const DicomVolume d = readDicom(dir_, [&](double f) {
    seen.push_back(f);
    return true;
  });
  EXPECT_EQ(d.volume.dims(), glm::ivec3(8, 8, 1000));
  EXPECT_GE(seen.size(), 2000u);  // every file scanned and every slice decoded reports
  int calls = 0;
  expectRefused(dir_, "cancelled", [&](const fs::path& p) { return readDicom(p, [&](double f) { ++calls; return f < 0.5; }); });
  EXPECT_LT(calls, 1500);  // 1001 scan reports, then stopped before half the slices were decoded
}

}  // namespace
}  // namespace tessera::loaders
