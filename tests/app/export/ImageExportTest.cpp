// SPDX-License-Identifier: MIT
// The export entry point: every format written and read back (size, bit depth, channels, content,
// transparency), orbits, cancel and failure leave nothing behind.
#include "app/export/ImageExport.h"

#include <gtest/gtest.h>

#include <cmath>

#include "app/export/EmbeddedMetadata.h"
#include "core/render/CameraFit.h"
#include "core/render/PreparedVolume.h"
#include "core/util/Error.h"
#include "core/volume/BrickedVolume.h"
#include "tests/app/export/ExportTestScene.h"

namespace tessera::exporting {
namespace {

namespace fs = std::filesystem;
using testing::fileBytes;
using testing::filesIn;
using testing::makeTestScene;
using testing::readImage;
using testing::scratchFolder;

struct FormatCase {
  const char* name;
  bool transparent;
  int channels;
  OIIO::TypeDesc type;
  const char* oiioFormat;
};

TEST(ImageExport, EveryFormatReadsBackWithItsSizeDepthChannelsAndContent) {
  const testing::TestScene t = makeTestScene();
  const fs::path dir = scratchFolder("formats");
  const FormatCase cases[] = {
      {"opaque.png", false, 3, OIIO::TypeDesc::UINT8, "png"},
      {"clear.png", true, 4, OIIO::TypeDesc::UINT8, "png"},
      {"opaque.tif", false, 3, OIIO::TypeDesc::UINT16, "tiff"},
      {"clear.tiff", true, 4, OIIO::TypeDesc::UINT16, "tiff"},
      {"frame.exr", false, 4, OIIO::TypeDesc::FLOAT, "openexr"},
      {"clear.exr", true, 4, OIIO::TypeDesc::FLOAT, "openexr"},
  };
  for (const FormatCase& c : cases) {
    ExportRequest request;
    request.path = dir / c.name;
    request.multiplier = 2;
    request.transparent = c.transparent;
    request.background = {0.0, 0.0, 0.5};
    const std::vector<fs::path> written = exportImages(*t.volume, t.scene, request);
    ASSERT_EQ(written, std::vector<fs::path>{request.path});
    const testing::ReadImage img = readImage(request.path);
    SCOPED_TRACE(c.name);
    EXPECT_EQ(img.formatName, c.oiioFormat);
    EXPECT_EQ(img.width, 80);
    EXPECT_EQ(img.height, 60);
    EXPECT_EQ(img.channels, c.channels);
    EXPECT_EQ(img.format, c.type);
    // The sphere fills the centre.
    EXPECT_GT(img.at(40, 30, 0), 0.1f);
    if (c.channels == 4) {
      EXPECT_GT(img.at(40, 30, 3), 0.5f);
      for (const auto& [x, y] : {std::pair{0, 0}, std::pair{79, 0}, std::pair{0, 59}, std::pair{79, 59}})
        EXPECT_EQ(img.at(x, y, 3), 0.0f) << "corner " << x << "," << y << " is transparent";
    } else {
      EXPECT_EQ(img.at(0, 0, 0), 0.0f);
      EXPECT_NEAR(img.at(0, 0, 2), 0.5f, 0.003f) << "the corner shows the background";
    }
  }
  EXPECT_EQ(filesIn(dir).size(), std::size(cases)) << "no temporaries left";
}

TEST(ImageExport, ExrHoldsTheRenderedValuesExactly) {
  const testing::TestScene t = makeTestScene();
  ExportRequest request;
  request.path = scratchFolder("exact") / "frame.exr";
  request.multiplier = 2;
  exportImages(*t.volume, t.scene, request);
  const render::Image rendered = renderForExport(*t.volume, t.scene, 2);
  const testing::ReadImage img = readImage(request.path);
  ASSERT_EQ(img.pixels.size(), rendered.rgba.size());
  EXPECT_EQ(img.pixels, rendered.rgba) << "premultiplied float32, unchanged";
}

// The GUI bricks the volume once, as its VTK view sees it (spacing only); a 4x export of the placed
// volume renders from those bricks: nothing is bricked again, and the image is the one the volume
// alone gives. Bricks of other voxels are refused.
TEST(ImageExport, FromTheViewsBricksNothingIsBrickedAgain) {
  testing::TestScene t = makeTestScene();
  volume::Geometry placed = t.volume->geometry();
  placed.origin = {-30.0, 12.0, 5.0};
  placed.direction = glm::dmat3(glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(-1.0, 0.0, 0.0), glm::dvec3(0.0, 0.0, 1.0));
  const auto volume = std::make_shared<const volume::Volume>(volume::Volume::placedAs(t.volume, placed));
  volume::Geometry local;
  local.dims = volume->dims();
  local.spacing = volume->geometry().spacing;
  const auto unplaced = std::make_shared<const volume::Volume>(volume::Volume::placedAs(volume, local));
  const auto bricks = render::prepareVolume(unplaced, 16);
  t.scene.view.camera = render::fitCamera(placed, "anterior", 1.3, 20.0, 10.0, false, 30.0);
  ExportRequest request;
  request.path = scratchFolder("shared-bricks") / "frame.exr";
  request.multiplier = 4;
  const std::uint64_t before = volume::BrickedVolume::buildCount();
  exportImages(bricks, volume, t.scene, request);
  EXPECT_EQ(volume::BrickedVolume::buildCount(), before) << "the view's bricks served the export";
  const render::Image alone = renderForExport(*volume, t.scene, 4);
  EXPECT_GT(volume::BrickedVolume::buildCount(), before);
  const testing::ReadImage img = readImage(request.path);
  ASSERT_EQ(img.pixels.size(), alone.rgba.size());
  EXPECT_EQ(img.pixels, alone.rgba) << "the same pixels as bricking the placed volume";
  const auto other = std::make_shared<const volume::Volume>(*t.volume);  // a copy: other voxels
  EXPECT_THROW(exportImages(bricks, other, t.scene, request), util::Error);
}

TEST(ImageExport, OrbitWritesNumberedFramesThatDiffer) {
  const testing::TestScene t = makeTestScene("ramp");
  const fs::path dir = scratchFolder("orbit");
  ExportRequest request;
  request.path = dir / "turn.png";
  request.orbitFrames = 4;
  std::vector<double> seen;
  const std::vector<fs::path> written = exportImages(*t.volume, t.scene, request, nullptr, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_EQ(written.size(), 4u);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(written[std::size_t(i)], dir / ("turn_000" + std::to_string(i) + ".png"));
  EXPECT_EQ(filesIn(dir), written);
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      EXPECT_NE(readImage(written[i]).pixels, readImage(written[j]).pixels) << "frames " << i << " and " << j;
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);

  // Frame 0 is the scene's own view; every frame records where it sits in the orbit.
  ExportRequest single;
  single.path = dir / "single.png";
  exportImages(*t.volume, t.scene, single);
  EXPECT_EQ(readImage(single.path).pixels, readImage(written[0]).pixels);
  const std::optional<ExportInfo> info = readEmbeddedExportInfo(written[3]);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->frame, 3);
  EXPECT_EQ(info->frames, 4);
  EXPECT_DOUBLE_EQ(info->degrees, 270.0);
}

TEST(ImageExport, CancelLeavesNoFiles) {
  const testing::TestScene t = makeTestScene("ramp");
  const fs::path dir = scratchFolder("cancel");
  for (const double stopAt : {0.0, 0.3, 0.6, 0.99}) {
    ExportRequest request;
    request.path = dir / "turn.tif";
    request.orbitFrames = 3;
    request.tileRows = 8;
    try {
      exportImages(*t.volume, t.scene, request, nullptr, [&](double f) { return f < stopAt; });
      ADD_FAILURE() << "not cancelled at " << stopAt;
    } catch (const util::Error& e) {
      EXPECT_EQ(e.reason(), "cancelled");
      EXPECT_NE(std::string(e.what()).find("turn_"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(filesIn(dir).empty()) << "cancelled at " << stopAt << ": no frame and no temporary stays";
  }
}

TEST(ImageExport, CancelWhileBrickingTheVolume) {
  const testing::TestScene t = makeTestScene();
  const fs::path dir = scratchFolder("cancel-bricking");
  ExportRequest request;
  request.path = dir / "shot.exr";
  int calls = 0;
  try {
    exportImages(*t.volume, t.scene, request, nullptr, [&](double) { return ++calls < 2; });
    ADD_FAILURE() << "not cancelled";
  } catch (const util::Error& e) {
    EXPECT_EQ(e.reason(), "cancelled");
    EXPECT_EQ(e.source(), request.path.string());
  }
  EXPECT_EQ(calls, 2) << "the second call is the bricking's";
  EXPECT_TRUE(filesIn(dir).empty());
}

TEST(ImageExport, CancelKeepsAnExistingFile) {
  const testing::TestScene t = makeTestScene();
  const fs::path dir = scratchFolder("keep");
  ExportRequest request;
  request.path = dir / "shot.png";
  exportImages(*t.volume, t.scene, request);
  const std::string before = fileBytes(request.path);
  request.multiplier = 2;
  EXPECT_THROW(exportImages(*t.volume, t.scene, request, nullptr, [](double f) { return f < 0.5; }),
               util::Error);
  EXPECT_EQ(fileBytes(request.path), before);
  EXPECT_EQ(filesIn(dir).size(), 1u);
}

TEST(ImageExport, FailuresNameTheFile) {
  const testing::TestScene t = makeTestScene();
  const fs::path dir = scratchFolder("failures");
  const auto message = [&](const ExportRequest& request) {
    try {
      exportImages(*t.volume, t.scene, request);
    } catch (const util::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ExportRequest request;
  request.path = dir / "missing-folder" / "shot.png";
  EXPECT_NE(message(request).find(request.path.string()), std::string::npos) << message(request);
  request.path = dir / "shot.pfm";
  EXPECT_NE(message(request).find("shot.pfm"), std::string::npos) << "PFM cannot carry the scene";
  request.path = dir / "shot.jpg";
  EXPECT_NE(message(request).find("shot.jpg"), std::string::npos);
  request.path = dir / "shot.png";
  request.multiplier = 9;
  EXPECT_NE(message(request).find("multiplier"), std::string::npos) << message(request);
  request.multiplier = 1;
  request.orbitFrames = -1;
  EXPECT_NE(message(request).find("orbitFrames"), std::string::npos);
  EXPECT_TRUE(filesIn(dir).empty());
}

}  // namespace
}  // namespace tessera::exporting
