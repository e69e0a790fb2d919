// SPDX-License-Identifier: MIT
// The metadata every export carries: where OpenImageIO puts it per format, that the scene parses back
// to the same view, and that no patient identifier reaches the file unless asked for.
#include "app/export/EmbeddedMetadata.h"

#include <gtest/gtest.h>

#include "app/export/ImageExport.h"
#include "app/export/SceneRestore.h"
#include "app/image/ImageWriter.h"
#include "core/util/Error.h"
#include "core/util/Json.h"
#include "tests/app/export/ExportTestScene.h"

namespace tessera::exporting {
namespace {

namespace fs = std::filesystem;
using testing::fileBytes;
using testing::makeTestScene;
using testing::scratchFolder;

fs::path exportOne(const testing::TestScene& t, const fs::path& file, const PatientIdentifiers* ids = nullptr,
                   bool include = false) {
  ExportRequest request;
  request.path = file;
  request.multiplier = 2;
  request.annotation.enabled = true;
  request.annotation.text = "Doe^Jane, bone window";
  request.includePatientIdentifiers = include;
  return exportImages(*t.volume, t.scene, request, ids).front();
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// The attribute names OpenImageIO reads back are the ones EmbeddedMetadata.h documents per format.
TEST(EmbeddedMetadata, KeysPerFormatAsOpenImageIoWritesThem) {
  const testing::TestScene t = makeTestScene();
  const fs::path dir = scratchFolder("keys");
  for (const char* name : {"shot.png", "shot.tif", "shot.exr"}) {
    const fs::path file = exportOne(t, dir / name);
    auto in = OIIO::ImageInput::open(file.string());
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    const bool tiff = std::string(name).ends_with(".tif");
    const std::string scene = spec.get_string_attribute(tiff ? "ImageDescription" : "tessera:scene");
    const std::string info = spec.get_string_attribute(tiff ? "DocumentName" : "tessera:export");
    EXPECT_EQ(scene.substr(0, 1), "{") << name;
    EXPECT_TRUE(contains(info, "\"multiplier\": 2")) << name << ": " << info;
    EXPECT_EQ(spec.get_string_attribute("Software"), softwareName()) << name;
    EXPECT_EQ(readEmbeddedScene(file), scene) << name;
    const std::string bytes = fileBytes(file);
    EXPECT_TRUE(contains(bytes, scene)) << name << ": stored uncompressed, as it is";
    if (std::string(name).ends_with(".png")) {
      EXPECT_TRUE(contains(bytes, std::string("tEXttessera:scene\0{", 19)));
    }
  }
}

TEST(EmbeddedMetadata, SceneParsesBackToTheSameView) {
  const testing::TestScene t = makeTestScene("sphere", true);
  const fs::path dir = scratchFolder("round-trip");
  for (const char* name : {"shot.png", "shot.tiff", "shot.exr"}) {
    const fs::path file = exportOne(t, dir / name);
    const std::optional<RestoredScene> restored = restoreSceneFromImage(file);
    ASSERT_TRUE(restored) << name;
    const io::Scene& s = restored->scene;
    EXPECT_TRUE(restored->volumeResolved) << "a fixture needs no file";
    EXPECT_EQ(s.transfer, t.scene.transfer) << name;
    const render::Camera &a = s.view.camera, &b = t.scene.view.camera;
    EXPECT_EQ(a.position, b.position) << name;
    EXPECT_EQ(a.focalPoint, b.focalPoint) << name;
    EXPECT_EQ(a.viewUp, b.viewUp) << name;
    EXPECT_EQ(a.viewAngle, b.viewAngle) << name;
    EXPECT_EQ(a.parallelScale, b.parallelScale) << name;
    EXPECT_EQ(a.parallel, b.parallel) << name;
    EXPECT_FALSE(s.cameraFit) << "the camera the image was rendered with, explicitly";
    EXPECT_EQ(s.view.width, 80) << "the exported size";
    EXPECT_EQ(s.view.height, 60);
    EXPECT_EQ(s.engine.subsample, 1);
    EXPECT_EQ(s.appearance.sampleDistance, t.scene.appearance.sampleDistance);
    EXPECT_EQ(s.appearance.shading.enabled, t.scene.appearance.shading.enabled);
    EXPECT_EQ(s.volume.fixture.name, "sphere");

    const std::optional<ExportInfo> info = readEmbeddedExportInfo(file);
    ASSERT_TRUE(info);
    EXPECT_EQ(info->volumeName, "sphere");
    EXPECT_EQ(info->volumeFormat, "fixture");
    EXPECT_EQ(info->dims, glm::ivec3(24));
    EXPECT_EQ(info->voxelType, "uint8");
    EXPECT_EQ(info->multiplier, 2);
    EXPECT_EQ(info->frames, 0);
    EXPECT_FALSE(info->patient);
  }
}

// A volume from a file whose path names the patient; the caller knows the identifiers.
struct PatientCase {
  testing::TestScene t = makeTestScene();
  PatientIdentifiers ids{"Doe^Jane", "PID-4711", "19700101"};
  PatientCase() {
    t.scene.volume = io::VolumeSource{};
    t.scene.volume.path = "/pacs/export/Doe^Jane/1.2.840.113619.2.55.3/Doe_Jane_CT.nrrd";
    t.scene.volume.format = io::VolumeFormat::Nrrd;
    t.scene.volume.series = "1.2.840.113619.2.55.3.604688119.868.1249334545.111";
  }
};

TEST(EmbeddedMetadata, NoPatientIdentifierInTheFileUnlessAsked) {
  const PatientCase p;
  const fs::path dir = scratchFolder("privacy");
  for (const char* name : {"shot.png", "shot.tif", "shot.exr"}) {
    const std::string bytes = fileBytes(exportOne(p.t, dir / name, &p.ids, false));
    for (const char* identifier : {"Doe", "Jane", "PID-4711", "19700101", "1970-01-01", "113619", "pacs"})
      EXPECT_FALSE(contains(bytes, identifier)) << name << " holds '" << identifier << "'";
    const std::optional<ExportInfo> info = readEmbeddedExportInfo(dir / name);
    ASSERT_TRUE(info);
    EXPECT_FALSE(info->patient);
    EXPECT_EQ(info->volumeName, "***_***_CT.nrrd") << "the name stays, the identifiers in it go";
    EXPECT_EQ(info->volumeFormat, "nrrd");
  }
}

TEST(EmbeddedMetadata, IdentifiersWhenAskedInTheirOwnAttributeOnly) {
  const PatientCase p;
  const fs::path dir = scratchFolder("privacy-asked");
  for (const char* name : {"shot.png", "shot.tif", "shot.exr"}) {
    const fs::path file = exportOne(p.t, dir / name, &p.ids, true);
    const std::string bytes = fileBytes(file);
    EXPECT_TRUE(contains(bytes, "Doe^Jane")) << name;
    EXPECT_TRUE(contains(bytes, "PID-4711")) << name;
    const std::optional<ExportInfo> info = readEmbeddedExportInfo(file);
    ASSERT_TRUE(info && info->patient);
    EXPECT_EQ(info->patient->name, "Doe^Jane");
    EXPECT_EQ(info->patient->id, "PID-4711");
    EXPECT_EQ(info->patient->birthDate, "19700101");
    const std::optional<std::string> scene = readEmbeddedScene(file);
    ASSERT_TRUE(scene);
    EXPECT_FALSE(contains(*scene, "Doe")) << "never in the scene";
    EXPECT_FALSE(contains(*scene, "113619")) << "no UID, no folders";
  }
}

TEST(EmbeddedMetadata, ExportInfoRoundTrips) {
  ExportInfo info;
  info.volumeName =
      "h\xc3\xa9"
      "ad.nrrd";
  info.volumeFormat = "nrrd";
  info.voxelType = "int16";
  info.dims = {256, 256, 108};
  info.spacing = {0.957, 0.957, 1.5};
  info.width = 1024;
  info.height = 768;
  info.multiplier = 2;
  info.frame = 5;
  info.frames = 36;
  info.degrees = 50.0;
  info.patient = PatientIdentifiers{"A^B", "1", "2000"};
  const ExportInfo back = parseExportInfo(exportInfoJson(info), "<test>");
  EXPECT_EQ(back.volumeName, info.volumeName);
  EXPECT_EQ(back.dims, info.dims);
  EXPECT_EQ(back.spacing, info.spacing);
  EXPECT_EQ(back.width, 1024);
  EXPECT_EQ(back.frame, 5);
  EXPECT_EQ(back.frames, 36);
  EXPECT_EQ(back.degrees, 50.0);
  ASSERT_TRUE(back.patient);
  EXPECT_EQ(back.patient->name, "A^B");
  EXPECT_THROW(parseExportInfo("{", "<test>"), util::Error);
}

TEST(EmbeddedMetadata, AsciiJsonEscapesWhatTextChunksCannotHold) {
  const std::string text = "{\"name\": \"h\xc3\xa9\xf0\x9f\x98\x80\xff.nrrd\"}";
  const std::string ascii = asciiJson(text);
  for (const char c : ascii) EXPECT_LT(static_cast<unsigned char>(c), 0x80);
  EXPECT_EQ(ascii, "{\"name\": \"h\\u00e9\\ud83d\\ude00\\ufffd.nrrd\"}");
  EXPECT_EQ(util::Json::parse(ascii).find("name")->asString(), "h\xc3\xa9\xf0\x9f\x98\x80\xef\xbf\xbd.nrrd");
}

TEST(EmbeddedMetadata, OtherImagesCarryNoScene) {
  const fs::path dir = scratchFolder("foreign");
  render::Image img(4, 4);
  app::writeImage(dir / "plain.png", img);
  EXPECT_FALSE(readEmbeddedScene(dir / "plain.png"));
  EXPECT_FALSE(readEmbeddedExportInfo(dir / "plain.png"));
  app::ImageWriteOptions other;
  other.attributes = {{"ImageDescription", "{\"a scan\": 1}"}, {"Software", "GIMP"}};
  app::writeImage(dir / "other.tif", img, other);
  EXPECT_FALSE(readEmbeddedScene(dir / "other.tif")) << "a TIFF counts only when Tessera wrote it";
  std::ofstream(dir / "not-an-image.png") << "text";
  EXPECT_THROW(readEmbeddedScene(dir / "not-an-image.png"), util::Error);
}

}  // namespace
}  // namespace tessera::exporting
