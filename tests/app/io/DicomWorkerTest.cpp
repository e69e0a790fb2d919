// SPDX-License-Identifier: MIT
// The DICOM worker process (app/io/DicomWorker.cpp, DicomDecoder.h): an abort inside GDCM ends the
// worker, not the caller, and becomes a message naming the file; a scan goes on without that file; a
// worker that answers garbage, dies by a signal or is missing is a clear error; and issue 16's damaged
// classes (tests/app/io/dicom-fixtures.py) are refused or loaded as docs/loaders.md says.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "app/io/Dicom.h"
#include "tests/app/io/LoaderChecks.h"
#include "tests/app/io/support/DicomSeriesWriter.h"

namespace tessera::loaders {
namespace {
namespace fs = std::filesystem;
using testing::SeriesSpec;

const fs::path kData = TESSERA_SHARED_DATA_DIR;
const fs::path kFixtures = TESSERA_DICOM_FIXTURES;

fs::path fixture(const std::string& name) {
  const fs::path p = kFixtures / name;
  if (!fs::exists(p)) ADD_FAILURE() << p << " is missing: the build writes it (tests/app/io/dicom-fixtures.py)";
  return p;
}

std::string refusal(const std::function<void()>& load) {
  try {
    load();
  } catch (const util::Error& e) {
    std::cout << "[ refused  ] " << e.what() << "\n";
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

// Runs with TESSERA_DICOM_WORKER set to `program` (restored afterwards).
class ForcedWorker {
 public:
  explicit ForcedWorker(const fs::path& program) { ::setenv("TESSERA_DICOM_WORKER", program.c_str(), 1); }
  ~ForcedWorker() { ::unsetenv("TESSERA_DICOM_WORKER"); }
};

class DicomWorkerTest : public LoaderTest {
 protected:
  // A shell script standing in for the worker.
  fs::path fakeWorker(const std::string& body) {
    const fs::path p = dir_ / "fake-worker.sh";
    std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(p, fs::perms::owner_all);
    return p;
  }
};

TEST_F(DicomWorkerTest, AnAbortInsideGdcmIsAMessageNamingTheFile) {
  const fs::path p = fixture("abort-rtdose-no-number-of-frames.dcm");
  // The process running this test would have ended here before the worker existed.
  expectRefused(p, "aborted (SIGABRT)", [](const fs::path& q) { return readDicom(q); });
  const std::string why = refusal([&] { readDicom(p); });
  EXPECT_NE(why.find("gdcmAttribute.h:443"), std::string::npos) << "GDCM's assertion is named: " << why;
  expectRefused(p, "SIGABRT");  // loadVolumeFile, the application's entry
}

TEST_F(DicomWorkerTest, AFileThatAbortsGdcmLeavesTheRestOfTheFolderLoadable) {
  SeriesSpec s;
  s.slices = testing::evenSlices(4, 1.0);
  testing::writeSeries(dir_, s);
  fs::copy_file(fixture("abort-rtdose-no-number-of-frames.dcm"), dir_ / "zz-abort.dcm");
  const DicomScan scan = scanDicom(dir_);
  ASSERT_EQ(scan.series.size(), 2u);  // GDCM reads the header; it aborts decoding the pixels
  EXPECT_EQ(readDicom(dir_).volume.dims().z, 4);
  for (const DicomSeries& one : scan.series)
    if (one.meta.modality == "RTDOSE")
      expectRefused(dir_ / "zz-abort.dcm", "SIGABRT", [&](const fs::path&) { return readDicomSeries(one); });
}

TEST_F(DicomWorkerTest, AScanGoesOnWithoutTheFileThatEndedItsWorker) {
  SeriesSpec s;
  s.slices = testing::evenSlices(4, 1.0);
  testing::writeSeries(dir_ / "series", s);  // the fake worker and its marker stay outside
  const fs::path victim = dir_ / "series" / "slice-2.dcm";
  ASSERT_TRUE(fs::exists(victim));
  // The first worker dies with a file open; the second is the real one, told to leave it out.
  const std::string open = victim.string();
  char length[64];
  std::snprintf(length, sizeof length, "\\%03o", unsigned(open.size()));
  ForcedWorker forced(fakeWorker("if [ ! -e " + (dir_ / "died").string() + " ]; then touch " + (dir_ / "died").string() +
                                 "; printf 'o" + length + "\\000\\000\\000\\000\\000\\000\\000%s' '" + open +
                                 "' >&3; kill -ABRT $$; fi; exec " + TESSERA_DICOM_WORKER));
  const DicomScan scan = scanDicom(dir_ / "series");
  ASSERT_EQ(scan.skipped.size(), 1u);
  EXPECT_EQ(scan.skipped[0].rfind("slice-2.dcm: ", 0), 0u) << scan.skipped[0];
  EXPECT_NE(scan.skipped[0].find("SIGABRT"), std::string::npos) << scan.skipped[0];
  EXPECT_EQ(scan.filesRead, 4u);
  ASSERT_EQ(scan.series.size(), 1u);
  EXPECT_EQ(scan.series[0].frames.size(), 3u);
}

TEST_F(DicomWorkerTest, AMissingWorkerIsAClearError) {
  ForcedWorker forced(dir_ / "no-such-worker");
  const std::string why = refusal([&] { scanDicom(kData / "dicom-edge/CT_small.dcm"); });
  EXPECT_NE(why.find("no-such-worker"), std::string::npos) << why;
}

TEST_F(DicomWorkerTest, AWorkerThatAnswersGarbageIsRefused) {
  ForcedWorker forced(fakeWorker("printf 'zzzzzzzzzzzz' >&3"));
  const std::string why = refusal([&] { scanDicom(kData / "dicom-edge/CT_small.dcm"); });
  EXPECT_NE(why.find("<dicom worker>"), std::string::npos) << why;
  EXPECT_NE(why.find("unknown kind"), std::string::npos) << why;
}

TEST_F(DicomWorkerTest, AWorkerThatClaimsAHugeMessageIsRefused) {
  // A Scan message claiming 2^40 bytes: refused before anything is allocated.
  ForcedWorker forced(fakeWorker(R"(printf 's\000\000\000\000\000\001\000\000' >&3)"));
  const std::string why = refusal([&] { scanDicom(kData / "dicom-edge/CT_small.dcm"); });
  EXPECT_NE(why.find("a message of 1099511627776 bytes"), std::string::npos) << why;
}

TEST_F(DicomWorkerTest, AWorkerKilledByASignalNamesTheFileItHadOpen) {
  // "Opening /x/y.dcm" (10 bytes), then SIGSEGV: a scan excludes the file and runs again; the fake
  // dies on the same file again, so the scan gives up naming it.
  ForcedWorker forced(fakeWorker(R"(printf 'o\012\000\000\000\000\000\000\000/x/y/z.dcm' >&3; kill -SEGV $$)"));
  const std::string why = refusal([&] { scanDicom(kData / "dicom-edge"); });
  EXPECT_NE(why.find("/x/y/z.dcm"), std::string::npos) << why;
  EXPECT_NE(why.find("crashed (SIGSEGV)"), std::string::npos) << why;
  ForcedWorker silent(fakeWorker("exit 0"));
  EXPECT_NE(refusal([&] { scanDicom(kData / "dicom-edge"); }).find("no answer"), std::string::npos);
}

TEST_F(DicomWorkerTest, CancellingStopsAWorkerThatIsBusy) {
  ForcedWorker forced(fakeWorker("sleep 30"));
  const auto start = std::chrono::steady_clock::now();
  const std::string why = refusal([&] { scanDicom(kData / "dicom-edge", [](double) { return false; }); });
  EXPECT_NE(why.find("cancelled"), std::string::npos) << why;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST_F(DicomWorkerTest, ASignedJpeg2000CodestreamUnderAnUnsignedHeaderFollowsTheCodestream) {
  const DicomVolume fixed = readDicom(fixture("j2k-signed-codestream-unsigned-header.dcm"));
  const DicomVolume twin = readDicom(kData / "dicom-edge/693_UNCR.dcm");  // the uncompressed original
  ASSERT_EQ(fixed.volume.dims(), twin.volume.dims());
  ASSERT_EQ(fixed.volume.type(), twin.volume.type());
  EXPECT_EQ(0, std::memcmp(fixed.volume.bytes(), twin.volume.bytes(), twin.volume.byteSize()));
  const bool warned = std::any_of(fixed.warnings.begin(), fixed.warnings.end(), [](const std::string& w) {
    return w.find("codestream is signed") != std::string::npos;
  });
  EXPECT_TRUE(warned) << "the mismatch is reported";
}

TEST_F(DicomWorkerTest, AHeaderClaimingMoreThanThePixelDataHoldIsRefusedBeforeAllocating) {
  // 65535 x 65535 16-bit pixels claimed over 256 bytes: refused with the sizes, not std::bad_alloc.
  const fs::path p = fixture("huge-header-tiny-pixels.dcm");
  const std::string why = refusal([&] { readDicom(p); });
  EXPECT_NE(why.find(p.string()), std::string::npos) << why;
  EXPECT_TRUE(why.find("8589672450 expected") != std::string::npos || why.find("8.00 GiB") != std::string::npos) << why;
}

TEST_F(DicomWorkerTest, MessagesSayWhatIsWrong) {
  expectRefused(fixture("no-pixel-data.dcm"), "no Pixel Data element", [](const fs::path& q) { return readDicom(q); });
  expectRefused(fixture("zero-pixel-spacing.dcm"), "Pixel Spacing is 0\\0 in zero-pixel-spacing.dcm",
                [](const fs::path& q) { return readDicom(q); });
}

TEST_F(DicomWorkerTest, ALocalizerChosenByItsUidSaysItIsALocalizer) {
  SeriesSpec s;
  s.slices = testing::evenSlices(3, 1.0);
  testing::writeSeries(dir_ / "ct", s);
  SeriesSpec scout;
  scout.seriesUid = "1.2.826.0.1.3680043.8.498.77";
  scout.slices = testing::evenSlices(1, 1.0);
  scout.slices[0].imageType = "ORIGINAL\\PRIMARY\\LOCALIZER";
  testing::writeSeries(dir_ / "scout", scout);
  io::VolumeSource source;
  source.path = dir_;
  source.format = io::VolumeFormat::Dicom;
  source.series = scout.seriesUid;
  expectRefused(dir_, "is not a volume: a localizer", [&](const fs::path&) { return readVolumeSource(source); });
}

TEST_F(DicomWorkerTest, NestedDirectoryFilesAreFollowedFromTheFileSetRoot) {
  // DICOMDIR -> S1/DIRFILE -> S1/S2/DIRFILE -> S1/S2/I1..I3 (and I4, listed but absent).
  const fs::path dicomdir = fixture("philips-fileset/DICOMDIR");
  const DicomScan scan = scanDicom(dicomdir);
  ASSERT_EQ(scan.series.size(), 1u);
  EXPECT_EQ(scan.series[0].frames.size(), 3u);
  ASSERT_EQ(scan.skipped.size(), 1u) << "the directory files themselves are not listed as skipped";
  EXPECT_EQ(scan.skipped[0], "S1/S2/I4: listed in the DICOMDIR but missing (was the file set copied in part?)");
  const DicomVolume d = readDicom(dicomdir);
  EXPECT_EQ(d.volume.dims().z, 3);
  EXPECT_DOUBLE_EQ(d.volume.geometry().spacing.z, 2.5);
  // The folder itself: the same series, and no noise about the directory files.
  const DicomScan folder = scanDicom(dicomdir.parent_path());
  EXPECT_EQ(folder.series.size(), 1u);
  EXPECT_TRUE(folder.skipped.empty()) << folder.skipped.front();
}

}  // namespace
}  // namespace tessera::loaders
