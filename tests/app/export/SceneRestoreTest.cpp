// SPDX-License-Identifier: MIT
// Restoring a view from an image's scene: with the volume beside the image, and without it.
#include "app/export/SceneRestore.h"

#include <gtest/gtest.h>

#include <fstream>

#include "app/export/ImageExport.h"
#include "app/image/ImageWriter.h"
#include "core/util/Error.h"
#include "tests/app/export/ExportTestScene.h"

namespace tessera::exporting {
namespace {

namespace fs = std::filesystem;
using testing::makeTestScene;
using testing::scratchFolder;

// The test scene's view and transfer function with a file volume named `path`.
io::Scene sceneWithVolumeFile(const fs::path& path) {
  io::Scene scene = makeTestScene().scene;
  scene.volume = io::VolumeSource{};
  scene.volume.path = path;
  scene.volume.format = io::VolumeFormat::Nrrd;
  return scene;
}

TEST(SceneRestore, WithoutTheVolumeFileTheViewStillComesBack) {
  const testing::TestScene t = makeTestScene();
  const fs::path dir = scratchFolder("restore-missing");
  const io::Scene scene = sceneWithVolumeFile("/nowhere/else/head.nrrd");
  ExportRequest request;
  request.path = dir / "shot.png";
  exportImages(*t.volume, scene, request);

  const std::optional<RestoredScene> restored = restoreSceneFromImage(request.path);
  ASSERT_TRUE(restored);
  EXPECT_FALSE(restored->volumeResolved);
  EXPECT_EQ(restored->scene.volume.path, dir / "head.nrrd") << "the name, looked for beside the image";
  EXPECT_EQ(restored->scene.volume.format, io::VolumeFormat::Nrrd);
  EXPECT_EQ(restored->scene.transfer, scene.transfer);
  EXPECT_EQ(restored->scene.view.camera.position, scene.view.camera.position);
  EXPECT_EQ(restored->scene.view.camera.viewUp, scene.view.camera.viewUp);
}

TEST(SceneRestore, AVolumeBesideTheImageResolves) {
  const fs::path dir = scratchFolder("restore-beside");
  std::ofstream(dir / "head.nrrd") << "stand-in";  // parseScene checks existence, not content
  const io::Scene scene = sceneWithVolumeFile("/elsewhere/head.nrrd");
  const std::string json = io::writeScene(embeddableScene(scene, nullptr));
  const RestoredScene restored = parseEmbeddedScene(json, "<test>", dir);
  EXPECT_TRUE(restored.volumeResolved);
  EXPECT_EQ(restored.scene.volume.path, dir / "head.nrrd");
  EXPECT_EQ(restored.scene.transfer, scene.transfer);
}

TEST(SceneRestore, OtherErrorsAreReported) {
  EXPECT_THROW(parseEmbeddedScene("{", "<test>", "."), util::Error);
  EXPECT_THROW(
      parseEmbeddedScene(R"({"volume": {"path": "x.nrrd"}, "camera": {"viewAngle": 500}})", "<test>", "."),
      util::Error);
  // A missing volume of a format this program does not know: refused naming it, not taken for NRRD.
  try {
    parseEmbeddedScene(R"({"volume": {"path": "x.vti", "format": "vtk"}})", "<test>", ".");
    ADD_FAILURE() << "no exception";
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown format 'vtk'"), std::string::npos) << e.what();
  }
  const fs::path dir = scratchFolder("restore-none");
  render::Image img(2, 2);
  app::writeImage(dir / "plain.exr", img);
  EXPECT_FALSE(restoreSceneFromImage(dir / "plain.exr"));
}

}  // namespace
}  // namespace tessera::exporting
