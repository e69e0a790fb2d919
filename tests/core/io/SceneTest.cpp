// SPDX-License-Identifier: MIT
#include "core/io/Scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/io/NrrdVolumeIO.h"
#include "core/util/Error.h"

namespace tessera::io {
namespace {

namespace fs = std::filesystem;

class SceneFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() /
           ("tessera-scene-test-" + std::to_string(rd()) + "-" + std::to_string(rd()));
    fs::create_directories(dir_);
    // A raw volume most scenes can point at: 4x3x2 int16 little-endian = 48 bytes.
    std::string bytes;
    for (int n = 0; n < 24; ++n) {
      const std::int16_t v = std::int16_t(n * 100 - 1000);
      bytes += char(v & 0xFF);
      bytes += char((v >> 8) & 0xFF);
    }
    raw_ = write("vol.raw", bytes);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    return p;
  }

  Scene parse(const std::string& text) const { return parseScene(text, "bad.json", dir_); }

  // Parsing text must fail with a message that starts with the source name and contains every part.
  void expectError(const std::string& text, const std::vector<std::string>& parts) const {
    try {
      parse(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const util::Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("bad.json: ", 0), 0u) << what;
      EXPECT_EQ(e.source(), "bad.json");
      for (const std::string& p : parts)
        EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
    }
  }

  fs::path dir_;
  fs::path raw_;
};

const char* kFixture = R"("volume": {"fixture": "sphere"})";

std::string withFixture(const std::string& rest) {
  return std::string("{") + kFixture + ", " + rest + "}";
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.volume.path, b.volume.path);
  EXPECT_EQ(a.volume.format, b.volume.format);
  EXPECT_EQ(a.volume.dims, b.volume.dims);
  EXPECT_EQ(a.volume.type, b.volume.type);
  EXPECT_EQ(a.volume.bigEndian, b.volume.bigEndian);
  EXPECT_EQ(a.volume.headerOffset, b.volume.headerOffset);
  EXPECT_EQ(a.volume.spacing, b.volume.spacing);
  EXPECT_EQ(a.volume.origin, b.volume.origin);
  EXPECT_EQ(a.volume.fixture.name, b.volume.fixture.name);
  EXPECT_EQ(a.volume.fixture.dims, b.volume.fixture.dims);
  EXPECT_EQ(a.volume.fixture.type, b.volume.fixture.type);
  EXPECT_EQ(a.volume.fixture.spacing, b.volume.fixture.spacing);
  EXPECT_EQ(a.volume.fixture.origin, b.volume.fixture.origin);
  EXPECT_EQ(a.volume.fixture.params, b.volume.fixture.params);
  EXPECT_EQ(a.transfer, b.transfer);
  const render::Appearance &pa = a.appearance, &pb = b.appearance;
  EXPECT_EQ(pa.shading.enabled, pb.shading.enabled);
  EXPECT_EQ(pa.shading.ambient, pb.shading.ambient);
  EXPECT_EQ(pa.shading.diffuse, pb.shading.diffuse);
  EXPECT_EQ(pa.shading.specular, pb.shading.specular);
  EXPECT_EQ(pa.shading.specularPower, pb.shading.specularPower);
  EXPECT_EQ(pa.interpolation, pb.interpolation);
  EXPECT_EQ(pa.blend, pb.blend);
  EXPECT_EQ(pa.isoValues, pb.isoValues);
  EXPECT_EQ(pa.averageRange, pb.averageRange);
  EXPECT_EQ(pa.sampleDistance, pb.sampleDistance);
  EXPECT_EQ(pa.jitter, pb.jitter);
  EXPECT_EQ(pa.opacityUnitDistance, pb.opacityUnitDistance);
  EXPECT_EQ(pa.terminationThreshold, pb.terminationThreshold);
  const render::View &va = a.view, &vb = b.view;
  EXPECT_EQ(va.camera.position, vb.camera.position);
  EXPECT_EQ(va.camera.focalPoint, vb.camera.focalPoint);
  EXPECT_EQ(va.camera.viewUp, vb.camera.viewUp);
  EXPECT_EQ(va.camera.viewAngle, vb.camera.viewAngle);
  EXPECT_EQ(va.camera.parallelScale, vb.camera.parallelScale);
  EXPECT_EQ(va.camera.parallel, vb.camera.parallel);
  EXPECT_EQ(va.width, vb.width);
  EXPECT_EQ(va.height, vb.height);
  EXPECT_EQ(va.crop.enabled, vb.crop.enabled);
  EXPECT_EQ(va.crop.min, vb.crop.min);
  EXPECT_EQ(va.crop.max, vb.crop.max);
  EXPECT_EQ(va.camera.windowCenter, vb.camera.windowCenter);
  EXPECT_EQ(va.volumeToWorld, vb.volumeToWorld);
  EXPECT_TRUE(va.lighting == vb.lighting);
  ASSERT_EQ(va.clipPlanes.size(), vb.clipPlanes.size());
  for (std::size_t i = 0; i < va.clipPlanes.size(); ++i) {
    EXPECT_EQ(va.clipPlanes[i].point, vb.clipPlanes[i].point);
    EXPECT_EQ(va.clipPlanes[i].normal, vb.clipPlanes[i].normal);
  }
  ASSERT_EQ(a.cameraFit.has_value(), b.cameraFit.has_value());
  if (a.cameraFit) {
    EXPECT_EQ(a.cameraFit->view, b.cameraFit->view);
    EXPECT_EQ(a.cameraFit->zoom, b.cameraFit->zoom);
    EXPECT_EQ(a.cameraFit->azimuth, b.cameraFit->azimuth);
    EXPECT_EQ(a.cameraFit->elevation, b.cameraFit->elevation);
    EXPECT_EQ(a.cameraFit->parallel, b.cameraFit->parallel);
    EXPECT_EQ(a.cameraFit->viewAngle, b.cameraFit->viewAngle);
  }
  const render::EngineOptions &ea = a.engine, &eb = b.engine;
  EXPECT_EQ(ea.brickSize, eb.brickSize);
  EXPECT_EQ(ea.entryPoints, eb.entryPoints);
  EXPECT_EQ(ea.cellCache, eb.cellCache);
  EXPECT_EQ(ea.brickSkipping, eb.brickSkipping);
  EXPECT_EQ(ea.gradientCache, eb.gradientCache);
  EXPECT_EQ(ea.earlyTermination, eb.earlyTermination);
  EXPECT_EQ(ea.threads, eb.threads);
  EXPECT_EQ(ea.subsample, eb.subsample);
  EXPECT_EQ(ea.isa, eb.isa);
}

// Every key, none at its default.
const char* kFullScene = R"({
  "version": 1,
  "volume": {"path": "vol.raw", "format": "raw", "dims": [4, 3, 2], "type": "int16", "endian": "big",
             "offset": 0, "spacing": [0.7, 0.8, 2.5], "origin": [-10.1, 20.2, 0.3]},
  "transfer": {"color": [[-1000, 0, 0, 0], [0, 0.9, 0.6, 0.3], [1000, 1, 1, 0.9]],
               "opacity": [[-500, 0], [200, 0.15], [1200, 0.8]],
               "gradientOpacity": [[0, 0.1], [50.5, 1]]},
  "shading": {"enabled": true, "ambient": 0.15, "diffuse": 0.65, "specular": 0.35, "power": 24},
  "interpolation": "nearest",
  "blend": "maximum",
  "sampleDistance": 0.33,
  "jitter": true,
  "opacityUnitDistance": 0.9,
  "terminationThreshold": 0.995,
  "camera": {"position": [1.5, -400, 20], "focalPoint": [1, 2, 3], "viewUp": [0, 0.1, 1], "viewAngle": 25,
             "parallelScale": 120.5, "parallel": true},
  "image": {"width": 320, "height": 200},
  "crop": {"min": [0, 0.5, 1], "max": [3, 2, 1.5]},
  "engine": {"brickSize": 16, "entryPoints": false, "cellCache": false, "brickSkipping": false,
             "gradientCache": false, "earlyTermination": false, "threads": 3, "subsample": 2, "isa": "scalar"}
})";

TEST_F(SceneFile, Defaults_fromTheStructs) {
  const Scene s = parse(std::string("{") + kFixture + "}");
  EXPECT_EQ(s.volume.format, io::VolumeFormat::Fixture);
  EXPECT_EQ(s.volume.fixture.name, "sphere");
  EXPECT_EQ(s.volume.fixture.dims, glm::ivec3(64));
  EXPECT_TRUE(s.transfer.opacity.empty());
  ASSERT_TRUE(s.cameraFit.has_value());  // no camera: fit anterior, zoom 1
  EXPECT_EQ(s.cameraFit->view, "anterior");
  EXPECT_EQ(s.cameraFit->zoom, 1.0);
  EXPECT_EQ(s.view.width, 512);
  EXPECT_FALSE(s.view.crop.enabled);
  EXPECT_EQ(s.engine.brickSize, 32);
  EXPECT_EQ(s.appearance.terminationThreshold, 0.99);
  EXPECT_FALSE(s.appearance.jitter);
}

TEST_F(SceneFile, Full_everyKeyIsRead) {
  const Scene s = parse(kFullScene);
  EXPECT_EQ(s.volume.path, raw_);
  EXPECT_TRUE(s.volume.path.is_absolute());
  EXPECT_EQ(s.volume.dims, glm::ivec3(4, 3, 2));
  EXPECT_TRUE(s.volume.bigEndian);
  EXPECT_EQ(s.volume.spacing, glm::dvec3(0.7, 0.8, 2.5));
  ASSERT_EQ(s.transfer.color.size(), 3u);
  EXPECT_EQ(s.transfer.color[1].rgb[1], 0.6);
  EXPECT_EQ(s.transfer.gradientOpacity[1].x, 50.5);
  EXPECT_TRUE(s.appearance.shading.enabled);
  EXPECT_EQ(s.appearance.shading.specularPower, 24.0);
  EXPECT_EQ(s.appearance.interpolation, render::Interpolation::Nearest);
  EXPECT_EQ(s.appearance.blend, render::BlendMode::Maximum);
  EXPECT_EQ(s.appearance.sampleDistance, 0.33);
  EXPECT_TRUE(s.appearance.jitter);
  EXPECT_FALSE(s.cameraFit.has_value());
  EXPECT_EQ(s.view.camera.position, glm::dvec3(1.5, -400, 20));
  EXPECT_TRUE(s.view.camera.parallel);
  EXPECT_EQ(s.view.height, 200);
  EXPECT_TRUE(s.view.crop.enabled);
  EXPECT_EQ(s.view.crop.min, glm::dvec3(0, 0.5, 1));
  EXPECT_EQ(s.engine.threads, 3);
  EXPECT_EQ(s.engine.isa, render::Isa::Scalar);
  EXPECT_FALSE(s.engine.earlyTermination);
}

TEST_F(SceneFile, RoundTrip_fullScene) {
  const Scene s = parse(kFullScene);
  const std::string text = writeScene(s);
  const Scene back = parseScene(text, "written.json", "/nonexistent-base");  // the path is absolute now
  expectSameScene(s, back);
  EXPECT_EQ(writeScene(back), text);  // writing is deterministic
}

TEST_F(SceneFile, RoundTrip_fittedCameraAndFixture) {
  const Scene s = parse(R"({"volume": {"fixture": "marschner-lobb", "dims": [17, 18, 19], "type": "float32",
                                       "spacing": [0.1, 0.2, 0.3], "origin": [1, 2, 3],
                                       "params": {"fm": 5, "alpha": 0.3}},
                            "camera": {"fit": "superior", "zoom": 1.7, "azimuth": 33.3, "elevation": -12,
                                       "parallel": true, "viewAngle": 40}})");
  EXPECT_EQ(s.volume.fixture.params.at("alpha"), 0.3);
  ASSERT_TRUE(s.cameraFit);
  EXPECT_EQ(s.cameraFit->view, "superior");
  const Scene back = parseScene(writeScene(s), "w.json", dir_);
  expectSameScene(s, back);
}

TEST_F(SceneFile, RoundTrip_awkwardNumbers) {
  Scene s = parse(std::string("{") + kFixture + "}");
  s.volume.fixture.spacing = {0.1, 1.0 / 3.0, 2.0 / 7.0};
  s.volume.fixture.origin = {-1e-300, 123456.789, 1e21};
  s.appearance.sampleDistance = 0.1 + 0.2;
  s.transfer.opacity = {{-1024.5, 0.0}, {3071.0 / 7.0, 1.0 / 3.0}};
  s.transfer.color = {{0.0, {0.1, 0.2, 0.30000000000000004}}};
  s.view.crop = {true, {0.1, 0.2, 0.3}, {10.7, 20.1, 30.0}};
  s.cameraFit.reset();
  s.view.camera.position = {0.1, -0.2, 1e-7};
  s.view.camera.viewAngle = 29.999999999999996;
  const Scene back = parseScene(writeScene(s), "w.json", dir_);
  expectSameScene(s, back);
}

// What a VTK render window adds to a view: clip planes, the volume's placement matrix, the window centre.
TEST_F(SceneFile, ClipPlanesVolumeTransformAndWindowCentre) {
  const Scene s = parse(withFixture(R"("camera": {"position": [0, -300, 0], "focalPoint": [0, 0, 0], "viewUp": [0, 0, 1],
                                                  "windowCenter": [0.25, -0.5]},
                                       "clipPlanes": [{"point": [1, 2, 3], "normal": [0, 0, -1]},
                                                      {"point": [0, 0, 0], "normal": [1, 1, 0]}],
                                       "volumeTransform": [0, -1, 0, 10,  1, 0, 0, 20,  0, 0, 2, 30,  0, 0, 0, 1])"));
  EXPECT_EQ(s.view.camera.windowCenter, glm::dvec2(0.25, -0.5));
  ASSERT_EQ(s.view.clipPlanes.size(), 2u);
  EXPECT_EQ(s.view.clipPlanes[0].point, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.view.clipPlanes[1].normal, glm::dvec3(1, 1, 0));
  // Row by row: the translation is the last column; x maps to +y.
  EXPECT_EQ(glm::dvec3(s.view.volumeToWorld * glm::dvec4(1, 0, 0, 1)), glm::dvec3(10, 21, 30));
  const Scene back = parseScene(writeScene(s), "w.json", dir_);
  expectSameScene(s, back);
  // The defaults are not written.
  EXPECT_EQ(writeScene(parse(withFixture("\"image\": {\"width\": 8}"))).find("clipPlanes"), std::string::npos);
}

// The blend modes of VTK's GPU mapper with their settings: iso values and the average's range.
TEST_F(SceneFile, BlendModesIsoValuesAndAverageRange) {
  const Scene s = parse(withFixture(R"("blend": "isosurface", "isoValues": [300, -500.5], "averageRange": [-100, 2000])"));
  EXPECT_EQ(s.appearance.blend, render::BlendMode::Isosurface);
  EXPECT_EQ(s.appearance.isoValues, (std::vector<double>{300, -500.5}));
  EXPECT_EQ(s.appearance.averageRange, glm::dvec2(-100, 2000));
  expectSameScene(s, parseScene(writeScene(s), "w.json", dir_));
  EXPECT_EQ(parseScene(writeScene(s), "w.json", dir_).appearance.isoValues, s.appearance.isoValues);
  for (const char* name : {"additive", "weightedAverage"}) {
    const Scene m = parse(withFixture(std::string("\"blend\": \"") + name + "\""));
    EXPECT_EQ(render::kBlendModeNames[int(m.appearance.blend)], name);
    EXPECT_EQ(parseScene(writeScene(m), "w.json", dir_).appearance.blend, m.appearance.blend);
  }
  // Defaults are not written; an open end of the range is.
  EXPECT_EQ(writeScene(parse(withFixture("\"blend\": \"average\""))).find("averageRange"), std::string::npos);
  Scene open = s;
  open.appearance.averageRange = {-std::numeric_limits<double>::infinity(), 5.0};
  EXPECT_EQ(parseScene(writeScene(open), "w.json", dir_).appearance.averageRange[1], 5.0);
  expectError(withFixture(R"("isoValues": 300)"), {"isoValues", "array"});
  expectError(withFixture(R"("isoValues": [300, "x"])"), {"isoValues[1]"});
  expectError(withFixture(R"("averageRange": [5, 1])"), {"averageRange", "min must not exceed max"});
  expectError(withFixture(R"("averageRange": [5])"), {"averageRange", "2 numbers"});
  // Cropping by any of VTK's region sets.
  const Scene cross = parse(withFixture(R"("crop": {"min": [1, 1, 1], "max": [3, 3, 3], "regions": 4289552})"));
  EXPECT_EQ(cross.view.crop.regions, render::kCropCross);
  EXPECT_EQ(parseScene(writeScene(cross), "w.json", dir_).view.crop.regions, render::kCropCross);
  EXPECT_EQ(parse(withFixture(R"("crop": {"min": [1, 1, 1], "max": [3, 3, 3]})")).view.crop.regions, render::kCropSubVolume);
  expectError(withFixture(R"("crop": {"min": [1, 1, 1], "max": [3, 3, 3], "regions": 134217728})"), {"crop.regions"});
}

// VTK's lights (render::Lighting): every kind, colours with an intensity, the ambient light, one-sided
// lighting; written back only when they are not the default headlight; bad lights refused by path.
TEST_F(SceneFile, Lighting) {
  const Scene s = parse(withFixture(R"("lighting": {"ambient": [0.2, 0.3, 0.4], "twoSided": false, "lights": [
      {"type": "headlight", "color": [0.5, 0.5, 0.5]},
      {"type": "directional", "direction": [1, 2, 3], "diffuseColor": [1, 0, 0], "specularColor": [0, 0, 1], "intensity": 2},
      {"type": "positional", "position": [10, 20, 30], "direction": [0, 0, -1], "coneAngle": 15, "exponent": 3,
       "attenuation": [1, 0.01, 0.001]},
      {"type": "positional", "position": [-5, 0, 0]}]})"));
  const render::Lighting& l = s.view.lighting;
  EXPECT_EQ(l.ambient, glm::dvec3(0.2, 0.3, 0.4));
  EXPECT_FALSE(l.twoSided);
  ASSERT_EQ(l.lights.size(), 4u);
  EXPECT_EQ(l.lights[0].kind, render::LightKind::Headlight);
  EXPECT_EQ(l.lights[0].diffuse, glm::dvec3(0.5));
  EXPECT_EQ(l.lights[0].specular, glm::dvec3(0.5));
  EXPECT_EQ(l.lights[1].kind, render::LightKind::Directional);
  EXPECT_EQ(l.lights[1].direction, glm::dvec3(1, 2, 3));
  EXPECT_EQ(l.lights[1].diffuse, glm::dvec3(2, 0, 0));
  EXPECT_EQ(l.lights[1].specular, glm::dvec3(0, 0, 2));
  EXPECT_EQ(l.lights[2].kind, render::LightKind::Positional);
  EXPECT_EQ(l.lights[2].position, glm::dvec3(10, 20, 30));
  EXPECT_EQ(l.lights[2].coneAngle, 15.0);
  EXPECT_EQ(l.lights[2].exponent, 3.0);
  EXPECT_EQ(l.lights[2].attenuation, glm::dvec3(1, 0.01, 0.001));
  EXPECT_EQ(l.lights[3].coneAngle, 90.0);  // a point light
  const Scene back = parseScene(writeScene(s), "w.json", dir_);
  expectSameScene(s, back);
  // No lights at all (the ambient term only) is kept as such.
  const Scene dark = parse(withFixture(R"("lighting": {"lights": []})"));
  EXPECT_TRUE(dark.view.lighting.lights.empty());
  EXPECT_TRUE(parseScene(writeScene(dark), "w.json", dir_).view.lighting.lights.empty());
  EXPECT_EQ(writeScene(parse(withFixture("\"image\": {\"width\": 8}"))).find("lighting"), std::string::npos);
  expectError(withFixture(R"("lighting": {"lights": [{"type": "sun"}]})"), {"lighting.lights[0].type", "headlight"});
  expectError(withFixture(R"("lighting": {"lights": [{"direction": [1, 0, 0]}]})"), {"lighting.lights[0]", "type"});
  expectError(withFixture(R"("lighting": {"lights": [{"type": "directional"}]})"), {"lighting.lights[0]", "direction"});
  expectError(withFixture(R"("lighting": {"lights": [{"type": "directional", "direction": [0, 0, 0]}]})"),
              {"lighting.lights", "non-zero"});
  expectError(withFixture(R"("lighting": {"lights": [{"type": "headlight", "position": [0, 0, 0]}]})"),
              {"lighting.lights[0].position", "unknown key"});
  expectError(withFixture(R"("lighting": {"lights": [{"type": "positional", "position": [0, 0, 0], "coneAngle": 20}]})"),
              {"lighting.lights[0].direction", "spot"});
  expectError(withFixture(R"("lighting": {"lights": [{"type": "positional", "position": [0, 0, 0], "attenuation": [0, 0, 0]}]})"),
              {"lighting.lights", "attenuation"});
  expectError(withFixture(R"("lighting": {"lights": [{"type": "headlight", "intensity": -1}]})"),
              {"lighting.lights[0].intensity", "negative"});
  expectError(withFixture(R"("lighting": {"ambient": [-1, 0, 0]})"), {"lighting.ambient"});
  expectError(withFixture(R"("lighting": {"lights": {}})"), {"lighting.lights", "array"});
  expectError(withFixture(R"("lighting": {"light": []})"), {"lighting.light", "lights"});
}

TEST_F(SceneFile, ClipPlanesVolumeTransformAndWindowCentre_badValues) {
  expectError(withFixture(R"("clipPlanes": [{"point": [0, 0, 0], "normal": [0, 0, 0]}])"), {"clipPlanes", "normal"});
  expectError(withFixture(R"("clipPlanes": [{"point": [0, 0, 0]}])"), {"clipPlanes[0]", "normal"});
  expectError(withFixture(R"("clipPlanes": {"point": [0, 0, 0]})"), {"clipPlanes", "array"});
  expectError(withFixture(R"("volumeTransform": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1])"),
              {"volumeTransform", "affine"});
  expectError(withFixture(R"("volumeTransform": [1, 0, 0])"), {"volumeTransform", "16 numbers"});
  expectError(withFixture(R"("camera": {"fit": "anterior", "windowCenter": [0, 0]})"), {"windowCenter", "fit"});
}

TEST_F(SceneFile, Paths_resolveAgainstTheSceneFolder) {
  write("data/ct.raw", std::string(8, '\0'));
  const fs::path sceneFile =
      write("scenes/a.json", R"({"volume": {"path": "../data/ct.raw", "dims": [2, 2, 2], "type": "uint8"}})");
  const Scene s = loadScene(sceneFile);
  EXPECT_EQ(s.volume.path, (dir_ / "data" / "ct.raw").lexically_normal());
  EXPECT_EQ(s.volume.format, io::VolumeFormat::Raw);  // from the extension
  // parseScene resolves against baseDir; an absolute path is kept.
  EXPECT_EQ(
      parseScene(R"({"volume": {"path": "ct.raw", "dims": [2, 2, 2]}})", "x", dir_ / "data").volume.path,
      dir_ / "data" / "ct.raw");
  const std::string abs = (dir_ / "data" / "ct.raw").string();
  EXPECT_EQ(parseScene("{\"volume\": {\"path\": \"" + abs + "\", \"dims\": [2, 2, 2]}}", "x", "/elsewhere")
                .volume.path,
            fs::path(abs));
  // The relative path that does not resolve gives the absolute path it tried.
  try {
    parseScene(R"({"volume": {"path": "ct.raw", "dims": [2, 2, 2]}})", "s.json", dir_ / "scenes");
    FAIL();
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: volume.path: file not found: " +
                                         (dir_ / "scenes" / "ct.raw").string()),
              std::string::npos)
        << e.what();
  }
}

TEST_F(SceneFile, Errors_invalidJson) {
  expectError("{\"volume\": ", {"bad.json: 1:12: expected a value, found the end of the input"});
  expectError("{\"volume\": {\"fixture\": \"sphere\"},\n \"volume\": {}}", {"2:2: duplicate key 'volume'"});
  expectError("[1]", {"expected an object at the top level, found an array"});
  expectError("", {"expected a value"});
}

TEST_F(SceneFile, Errors_unknownKeysWithSuggestions) {
  expectError(withFixture(R"("sampleDistanse": 1)"),
              {"bad.json: sampleDistanse: unknown key (did you mean 'sampleDistance'?)"});
  expectError(withFixture(R"("camera": {"veiwAngle": 20})"),
              {"camera.veiwAngle: unknown key (did you mean 'viewAngle'?)"});
  expectError(withFixture(R"("engine": {"Threads": 2})"),
              {"engine.Threads: unknown key (did you mean 'threads'?)"});
  expectError(withFixture(R"("colormap": 1)"), {"colormap: unknown key"});
  expectError(withFixture(R"("shading": {"shininess": 1})"), {"shading.shininess: unknown key"});
  expectError(R"({"volume": {"fixture": "sphere", "dimz": [2, 2, 2]}})",
              {"volume.dimz: unknown key (did you mean 'dims'?)"});
  // Far from everything: no suggestion.
  try {
    parse(withFixture(R"("colormap": 1)"));
  } catch (const util::Error& e) {
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
}

TEST_F(SceneFile, Errors_wrongTypesAndLengths) {
  expectError(withFixture(R"("camera": {"viewAngle": "30"})"),
              {"camera.viewAngle: expected a number, found a string ('30')"});
  expectError(withFixture(R"("camera": {"position": [1, 2]})"),
              {"camera.position: expected an array of 3 numbers [x, y, z], found 2 elements"});
  expectError(withFixture(R"("camera": {"position": [1, "2", 3]})"),
              {"camera.position[1]: expected a number"});
  expectError(withFixture(R"("camera": {"parallel": 1})"),
              {"camera.parallel: expected true or false, found a number (1)"});
  expectError(withFixture(R"("jitter": "yes")"), {"jitter: expected true or false, found a string ('yes')"});
  expectError(withFixture(R"("transfer": {"opacity": [[0, 0], [1, 1], [2]]})"),
              {"transfer.opacity[2]: expected an array of 2 numbers [x, alpha], found 1 element"});
  expectError(withFixture(R"("transfer": {"color": [[0, 1, 1]]})"),
              {"transfer.color[0]: expected an array of 4 numbers [x, r, g, b], found 3 elements"});
  expectError(withFixture(R"("transfer": {"color": {"x": 1}})"),
              {"transfer.color: expected an array of points"});
  expectError(withFixture(R"("transfer": [1])"), {"transfer: expected an object, found an array"});
  expectError(withFixture(R"("image": {"width": 1.5})"), {"image.width: expected an integer, found 1.5"});
  expectError(withFixture(R"("image": {"width": 1e12})"),
              {"image.width: must lie in [-2147483648, 2147483647]"});
  expectError(withFixture(R"("engine": {"threads": "4"})"),
              {"engine.threads: expected a number, found a string"});
  expectError(withFixture(R"("interpolation": "cubic")"),
              {"interpolation: expected 'linear' or 'nearest', found 'cubic'"});
  expectError(withFixture(R"("blend": "maximun")"),
              {"blend: expected 'composite', 'maximum', 'minimum', 'average', 'additive', 'weightedAverage' or 'isosurface'",
               "did you mean 'maximum'?"});
  expectError(withFixture(R"("crop": {"min": [0, 0, 0], "max": null})"),
              {"crop.max: expected an array of 3 numbers"});
  expectError(R"({"volume": "x.nrrd"})", {"volume: expected an object, found a string"});
  expectError(R"({"volume": {"fixture": "sphere", "params": {"radius": "big"}}})",
              {"volume.params.radius: expected a number, found a string"});
  expectError(R"({"volume": {"fixture": 3}})", {"volume.fixture: expected a string, found a number (3)"});
}

TEST_F(SceneFile, Errors_outOfRange) {
  expectError(withFixture(R"("camera": {"viewAngle": 200})"), {"camera.viewAngle: must lie in (0, 180)"});
  expectError(withFixture(R"("camera": {"position": [0, 0, 0]})"),
              {"camera.position: must differ from the focal point"});
  expectError(withFixture(R"("camera": {"position": [0, 0, 5], "viewUp": [0, 0, 2]})"),
              {"camera.viewUp: must not be parallel"});
  expectError(withFixture(R"("camera": {"parallel": true, "parallelScale": 0})"),
              {"camera.parallelScale: must be positive"});
  expectError(withFixture(R"("shading": {"power": 0.5})"), {"shading.power: must lie in [1, 128]"});
  expectError(withFixture(R"("shading": {"ambient": 1.5})"), {"shading.ambient: must lie in [0, 1]"});
  expectError(withFixture(R"("sampleDistance": 0)"), {"sampleDistance: must be positive"});
  expectError(withFixture(R"("opacityUnitDistance": -1)"), {"opacityUnitDistance: must be positive"});
  expectError(withFixture(R"("terminationThreshold": 1.5)"), {"terminationThreshold: must lie in (0, 1]"});
  expectError(withFixture(R"("image": {"height": 0})"), {"image.height: must lie in [1, 16384]"});
  expectError(withFixture(R"("crop": {"min": [0, 5, 0], "max": [1, 1, 1]})"),
              {"crop: min must not exceed max"});
  expectError(withFixture(R"("engine": {"brickSize": 48})"),
              {"engine.brickSize: must be a power of two", "got 48"});
  expectError(withFixture(R"("engine": {"subsample": 0})"), {"engine.subsample: must lie in [1, 16]"});
  expectError(withFixture(R"("engine": {"isa": "neon"})"), {"engine.isa: expected", "'neon'"});
  expectError(withFixture(R"("transfer": {"opacity": [[0, 0], [-5, 1]]})"),
              {"transfer.opacity[1]: points must be sorted"});
  expectError(withFixture(R"("transfer": {"color": [[0, 0, 2, 0]]})"),
              {"transfer.color[0]: value must lie in [0, 1]"});
  expectError(withFixture(R"("transfer": {"gradientOpacity": [[0, -0.5]]})"),
              {"transfer.gradientOpacity[0]: value must lie in [0, 1]"});
  expectError(withFixture(R"("version": 2)"),
              {"version: unsupported version 2 (this program reads version 1)"});
  expectError(withFixture(R"("version": "1")"), {"version: expected a number"});
}

TEST_F(SceneFile, Errors_camera) {
  expectError(withFixture(R"("camera": {"fit": "anterior", "position": [1, 2, 3]})"),
              {"camera.position: cannot be combined with \"fit\""});
  expectError(withFixture(R"("camera": {"zoom": 2})"), {"camera.zoom: only allowed together with \"fit\""});
  expectError(withFixture(R"("camera": {"fit": "front"})"),
              {"camera.fit: expected 'anterior', 'posterior', 'left', 'right', 'superior' or 'inferior', "
               "found 'front'"});
  expectError(withFixture(R"("camera": {"fit": "anteriro"})"), {"did you mean 'anterior'?"});
  expectError(withFixture(R"("camera": {"fit": "left", "zoom": 0})"), {"camera.zoom: must be positive"});
  expectError(withFixture(R"("camera": {"fit": "left", "viewAngle": 180})"),
              {"camera.viewAngle: must lie in (0, 180)"});
}

TEST_F(SceneFile, ApplicationFormatsParseAndRoundTrip) {
  write("ct/IM1", "x");
  write("brain.nii.gz", "x");
  write("head.mha", "x");
  const io::Scene dicom = parse(R"({"volume": {"path": "ct", "series": "1.2.3"}})");
  EXPECT_EQ(dicom.volume.format, io::VolumeFormat::Dicom);  // a folder is a DICOM series unless "format" says "stack"
  EXPECT_EQ(dicom.volume.series, "1.2.3");
  EXPECT_EQ(parse(R"({"volume": {"path": "brain.nii.gz"}})").volume.format, io::VolumeFormat::Nifti);
  EXPECT_EQ(parse(R"({"volume": {"path": "head.mha"}})").volume.format, io::VolumeFormat::MetaImage);
  const io::Scene stack = parse(R"({"volume": {"path": "ct", "format": "stack", "spacing": [0.5, 0.5, 2]}})");
  EXPECT_EQ(stack.volume.spacing, glm::dvec3(0.5, 0.5, 2.0));
  const io::Scene raw = parse(R"({"volume": {"path": "vol.raw", "dims": [4, 3, 2], "type": "float64"}})");
  EXPECT_EQ(raw.volume.rawType, "float64");
  for (const io::Scene* s : {&dicom, &stack, &raw}) {
    const io::Scene back = io::parseScene(io::writeScene(*s), "back.json", dir_);
    EXPECT_EQ(back.volume.format, s->volume.format);
    EXPECT_EQ(back.volume.series, s->volume.series);
    EXPECT_EQ(back.volume.spacing, s->volume.spacing);
    EXPECT_EQ(back.volume.rawType, s->volume.rawType);
  }
  // Core alone reads none of these: the refusal says the application's loaders are needed.
  io::Scene copy = raw;
  try {
    io::loadSceneVolume(copy);
    ADD_FAILURE() << "core read a float64 raw file";
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("application's raw reader"), std::string::npos) << e.what();
  }
}

TEST_F(SceneFile, Errors_volume) {
  expectError("{}", {"bad.json: volume: missing required key"});
  expectError(R"({"volume": {}})", {"volume: missing required key \"path\" (a volume file) or \"fixture\""});
  expectError(R"({"volume": {"path": "vol.raw", "fixture": "sphere"}})", {"volume: give either"});
  expectError(R"({"volume": {"path": "nothing-here.nrrd"}})",
              {"volume.path: file not found: " + (dir_ / "nothing-here.nrrd").string()});
  write("notes.txt", "x");
  expectError(R"({"volume": {"path": "notes.txt"}})", {"volume.format: missing", "\"dicom\" or \"stack\""});
  expectError(R"({"volume": {"path": ".", "format": "nrrd"}})", {"volume.path: not a regular file"});
  expectError(R"({"volume": {"path": ""}})", {"volume.path: must not be empty"});
  expectError(R"({"volume": {"path": "vol.raw", "format": "tiff"}})",
              {"volume.format: expected 'nrrd', 'raw', 'nifti', 'metaimage', 'dicom' or 'stack', found 'tiff'"});
  expectError(R"({"volume": {"path": "vol.raw"}})", {"volume.dims: missing required key"});
  expectError(R"({"volume": {"path": "vol.raw", "dims": [4, 3, 0]}})",
              {"volume.dims: dimensions must be positive"});
  expectError(R"({"volume": {"path": "vol.raw", "dims": [100000, 100000, 100000]}})",
              {"volume.dims:", "2^36"});
  expectError(R"({"volume": {"path": "vol.raw", "dims": [4, 3, 2], "type": "int64"}})",
              {"volume.type: expected 'uint8', 'int8', 'uint16', 'int16', 'uint32', 'int32', 'float32' or 'float64', "
               "found 'int64'"});
  expectError(R"({"volume": {"path": ".", "format": "stack"}})", {"volume.spacing: missing required key"});
  expectError(R"({"volume": {"path": ".", "format": "stack", "spacing": [1, 1, 1], "series": "1.2"}})",
              {"volume.series: only for DICOM"});
  expectError(R"({"volume": {"path": ".", "spacing": [1, 1, 1]}})", {"volume.spacing: only for raw volumes and image stacks"});
  expectError(R"({"volume": {"path": "vol.raw", "dims": [4, 3, 2], "endian": "middle"}})",
              {"volume.endian: expected 'little' or 'big'"});
  expectError(R"({"volume": {"path": "vol.raw", "dims": [4, 3, 2], "offset": -1}})",
              {"volume.offset: must lie in [0, "});
  expectError(R"({"volume": {"path": "vol.raw", "dims": [4, 3, 2], "spacing": [1, 0, 1]}})",
              {"volume.spacing[1]: must be positive"});
  expectError(R"({"volume": {"path": "vol.raw", "format": "nrrd", "dims": [4, 3, 2]}})",
              {"volume.dims: only for raw volumes"});
  expectError(R"({"volume": {"path": "vol.raw", "dims": [4, 3, 2], "params": {}}})",
              {"volume.params: only for fixtures"});
  expectError(R"({"volume": {"fixture": "sphere", "format": "raw"}})",
              {"volume.format: only for volumes read from a file"});
  expectError(R"({"volume": {"fixture": "cube"}})",
              {"volume.fixture: expected 'sphere', 'ramp', 'marschner-lobb', 'single-voxel' or 'constant', "
               "found 'cube'"});
  expectError(R"({"volume": {"fixture": "spehre"}})", {"did you mean 'sphere'?"});
  expectError(R"({"volume": {"fixture": "sphere", "params": {"radiuss": 1}}})",
              {"volume.params.radiuss: unknown parameter"});
  expectError(R"({"volume": {"fixture": "ramp", "params": {"axis": 5}}})",
              {"volume.params.axis: must be 0, 1 or 2"});
  expectError(R"({"volume": {"fixture": "ramp", "dims": [0, 4, 4]}})",
              {"volume.dims: dimensions must be positive"});
  expectError(R"({"volume": {"fixture": "ramp", "spacing": [1, 1, -1]}})",
              {"volume.spacing[2]: must be positive"});
}

TEST_F(SceneFile, Errors_loadScene) {
  try {
    loadScene(dir_ / "none.json");
    FAIL();
  } catch (const util::Error& e) {
    EXPECT_NE(std::string(e.what()).find("file not found: " + (dir_ / "none.json").string()),
              std::string::npos);
  }
  const fs::path bad = write("bad-on-disk.json", "{\"volume\": {\"fixture\": \"sphere\"}, \"blend\": 1}");
  try {
    loadScene(bad);
    FAIL();
  } catch (const util::Error& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ": blend: expected a string, found a number (1)");
  }
}

TEST_F(SceneFile, Fuzz_mutatedScenesNeverCrash) {
  const std::string good = kFullScene;
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::size_t> at(0, good.size() - 1);
  const std::string pieces = "{}[],:\"0123456789.-e truefalsenull";
  std::uniform_int_distribution<std::size_t> piece(0, pieces.size() - 1);
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string m = good;
    for (int e = 0; e < 1 + i % 3; ++e) {
      const std::size_t k = std::min(at(rng), m.size() - 1);
      if (i % 2)
        m[k] = pieces[piece(rng)];
      else
        m.erase(k, 1 + k % 3);
    }
    try {
      const Scene s = parse(m);
      expectSameScene(s, parseScene(writeScene(s), "w", dir_));
      ++accepted;
    } catch (const util::Error& e) {
      ASSERT_EQ(std::string(e.what()).rfind("bad.json: ", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(accepted, 0);
}

TEST_F(SceneFile, Load_fixtureAndFittedCamera) {
  Scene s = parse(R"({"volume": {"fixture": "sphere", "dims": [16, 20, 24], "spacing": [1, 1, 2],
                                 "origin": [-5, 0, 10]}})");
  const volume::Volume v = loadSceneVolume(s);
  EXPECT_EQ(v.dims(), glm::ivec3(16, 20, 24));
  EXPECT_EQ(v.geometry().spacing, glm::dvec3(1, 1, 2));
  EXPECT_GT(v.maxValue(), 0.0);
  const glm::dvec3 centre = v.geometry().centre();
  EXPECT_EQ(s.view.camera.focalPoint, centre);
  // Anterior: the eye is in front of the patient (-y) and looks towards +y, with +z up.
  const glm::dvec3 toFocal = glm::normalize(s.view.camera.focalPoint - s.view.camera.position);
  EXPECT_NEAR(toFocal.y, 1.0, 1e-12);
  EXPECT_NEAR(s.view.camera.viewUp.z, 1.0, 1e-12);
  EXPECT_GT(glm::length(s.view.camera.position - centre), 0.5 * v.geometry().diagonal());
}

TEST_F(SceneFile, Load_rawWithOffsetAndBigEndian) {
  std::string bytes(16, '\x7F');  // a header to skip
  for (int n = 0; n < 6; ++n) {
    const std::uint16_t v = std::uint16_t(n * 1000 + 7);
    bytes += char(v >> 8);
    bytes += char(v & 0xFF);
  }
  write("be.raw", bytes);
  Scene s = parse(R"({"volume": {"path": "be.raw", "dims": [3, 2, 1], "type": "uint16", "endian": "big",
                                 "offset": 16, "spacing": [0.5, 0.25, 3], "origin": [1, 2, 3]},
                      "camera": {"fit": "left", "parallel": true}})");
  const volume::Volume v = loadSceneVolume(s);
  EXPECT_EQ(v.type(), volume::VoxelType::UInt16);
  EXPECT_EQ(v.value(0, 0, 0), 7.0);
  EXPECT_EQ(v.value(2, 1, 0), 5007.0);
  EXPECT_EQ(v.geometry().spacing, glm::dvec3(0.5, 0.25, 3));
  EXPECT_EQ(v.geometry().origin, glm::dvec3(1, 2, 3));
  EXPECT_TRUE(s.view.camera.parallel);
  EXPECT_GT(s.view.camera.position.x, s.view.camera.focalPoint.x);  // left: eye at +x

  Scene le = parse(kFullScene);
  le.volume.bigEndian = false;
  const volume::Volume w = loadSceneVolume(le);
  EXPECT_EQ(w.value(0, 0, 0), -1000.0);
  EXPECT_EQ(w.value(3, 2, 1), 1300.0);
  EXPECT_EQ(w.minValue(), -1000.0);
}

TEST_F(SceneFile, Load_rawSizeMismatchIsRefused) {
  const fs::path shortFile = write("short.raw", std::string(47, '\0'));
  Scene s = parse(R"({"volume": {"path": "short.raw", "dims": [4, 3, 2], "type": "int16"}})");
  const render::Camera before = s.view.camera;
  try {
    loadSceneVolume(s);
    FAIL();
  } catch (const util::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(shortFile.string()), std::string::npos) << what;
    EXPECT_NE(what.find("expected 48 bytes"), std::string::npos) << what;
    EXPECT_NE(what.find("the file has 47 bytes"), std::string::npos) << what;
  }
  EXPECT_EQ(s.view.camera.position, before.position);  // a failed load changes nothing
  Scene off = parse(R"({"volume": {"path": "vol.raw", "dims": [4, 3, 2], "type": "int16", "offset": 2}})");
  EXPECT_THROW(loadSceneVolume(off), util::Error);
  Scene big = parse(R"({"volume": {"path": "vol.raw", "dims": [4, 3, 2], "type": "uint8"}})");
  EXPECT_THROW(loadSceneVolume(big), util::Error);
}

TEST_F(SceneFile, Load_nrrd) {
  volume::FixtureSpec spec;
  spec.name = "ramp";
  spec.dims = {5, 6, 7};
  spec.type = volume::VoxelType::Int16;
  spec.spacing = {0.5, 0.5, 1.25};
  const volume::Volume ramp = volume::makeFixture(spec);
  writeNrrd(dir_ / "ramp.nrrd", ramp);
  Scene s = parse(R"({"volume": {"path": "ramp.nrrd"}, "camera": {"fit": "inferior", "zoom": 2}})");
  EXPECT_EQ(s.volume.format, io::VolumeFormat::Nrrd);
  const volume::Volume v = loadSceneVolume(s);
  EXPECT_EQ(v.dims(), spec.dims);
  EXPECT_EQ(v.value(4, 5, 6), ramp.value(4, 5, 6));
  EXPECT_LT(s.view.camera.position.z, s.view.camera.focalPoint.z);  // inferior: eye below
  EXPECT_NEAR(s.view.camera.viewUp.y, -1.0, 1e-12);                 // anterior up

  write("broken.nrrd", "NRRD0004\ntype: uint8\n");
  Scene b = parse(R"({"volume": {"path": "broken.nrrd"}})");
  EXPECT_THROW(loadSceneVolume(b), util::Error);
}

// The sections presets and sessions share with scene files: one reader and one writer each, the same
// keys and messages; a scene as a JSON value is the scene as text.
TEST_F(SceneFile, Sections_readAndWriteTheSceneFilesKeys) {
  transfer::TransferFunction tf;
  tf.color = {{0.0, {0.1, 0.2, 0.3}}, {100.0, {1.0, 0.5, 0.25}}};
  tf.opacity = {{0.0, 0.0}, {100.0, 0.75}};
  const util::Json plain = transferToJson(tf);
  EXPECT_EQ(plain.find("gradientOpacity"), nullptr) << "none written when there is none";
  const transfer::TransferFunction back = transferFromJson(plain, "p.json");
  EXPECT_EQ(back.color.size(), 2u);
  EXPECT_EQ(back.opacity[1].alpha, 0.75);
  tf.gradientOpacity = {{0.0, 0.0}, {40.0, 1.0}};
  EXPECT_EQ(transferFromJson(transferToJson(tf), "p.json").gradientOpacity.size(), 2u);

  render::Shading sh;
  sh.enabled = true;
  sh.specularPower = 33.0;
  const util::Json shading = shadingToJson(sh);
  ASSERT_NE(shading.find("power"), nullptr) << "the scene file's key, not the struct's";
  EXPECT_EQ(shadingFromJson(shading, "p.json").specularPower, 33.0);
  EXPECT_EQ(blendFromJson(blendToJson(render::BlendMode::Minimum), "p.json"), render::BlendMode::Minimum);

  auto error = [](auto read) {
    try {
      read();
    } catch (const util::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error([] { shadingFromJson(util::Json::parse(R"({"power": 0.5})"), "p.json"); }).find("shading.power: must lie in [1, 128]"),
            std::string::npos);
  EXPECT_NE(error([] { shadingFromJson(util::Json::parse(R"({"powr": 5})"), "p.json"); }).find("'power'"), std::string::npos);
  EXPECT_NE(error([] { transferFromJson(util::Json::parse(R"({"opacity": [[0, 2]]})"), "p.json"); }).find("transfer.opacity"),
            std::string::npos);
  EXPECT_NE(error([] { blendFromJson(util::Json("maximun"), "p.json"); }).find("'maximum'"), std::string::npos);

  const Scene sc = parseScene(withFixture(R"("transfer": {"opacity": [[0, 0], [1, 1]]})"), "s.json", dir_);
  EXPECT_EQ(sceneToJson(sc).dump(), writeScene(sc));
  expectSameScene(sceneFromJson(sceneToJson(sc), "s.json", dir_), sc);
}

}  // namespace
}  // namespace tessera::io
