// SPDX-License-Identifier: MIT
// The burned-in annotation: its lines under the privacy rule, its scale text, where it is drawn.
#include "app/export/Annotation.h"

#include <gtest/gtest.h>

#include "app/export/EmbeddedMetadata.h"
#include "app/export/ImageExport.h"
#include "app/image/TextOverlay.h"
#include "tests/app/export/ExportTestScene.h"

namespace tessera::exporting {
namespace {

const PatientIdentifiers kIds{"Doe^Jane", "PID-4711", "19700101"};

bool anyLineHas(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

render::View parallelView(double scale, int height) {
  render::View v;
  v.camera.parallel = true;
  v.camera.parallelScale = scale;
  v.height = height;
  return v;
}

TEST(Annotation, PatientLineOnlyWhenAsked) {
  AnnotationOptions o;
  o.enabled = true;
  o.text = "Jane's bone window";
  const render::View view = parallelView(50.0, 500);
  const std::vector<std::string> hidden = annotationLines(o, view, &kIds, false, "2024-05-01 10:00");
  EXPECT_FALSE(anyLineHas(hidden, "Jane"));
  EXPECT_FALSE(anyLineHas(hidden, "PID"));
  EXPECT_TRUE(anyLineHas(hidden, "***'s bone window"));
  EXPECT_TRUE(anyLineHas(hidden, softwareName()));
  EXPECT_TRUE(anyLineHas(hidden, "2024-05-01 10:00"));
  EXPECT_TRUE(anyLineHas(hidden, "0.20 mm/px")) << "2 x 50 mm over 500 rows";

  const std::vector<std::string> shown = annotationLines(o, view, &kIds, true, "");
  ASSERT_EQ(shown.size(), 3u);
  EXPECT_EQ(shown[0], "Doe^Jane   ID PID-4711   born 19700101");
  EXPECT_EQ(shown[1], "Jane's bone window");
  EXPECT_TRUE(annotationLines(AnnotationOptions{}, view, &kIds, true, "").empty()) << "off by default";
}

TEST(Annotation, ScaleFollowsTheMultiplier) {
  EXPECT_EQ(annotationScale(512, 1), 2);
  EXPECT_EQ(annotationScale(512, 3), 6);
  EXPECT_EQ(annotationScale(100, 2), 2);
  render::View perspective;
  perspective.camera.position = {0, 0, 10};
  perspective.camera.viewAngle = 90.0;
  perspective.height = 100;
  EXPECT_NEAR(worldUnitsPerPixel(perspective), 0.2, 1e-12) << "2 x 10 x tan(45) / 100 at the focal point";
}

TEST(Annotation, BurnedIntoTheBottomLeftCornerOnly) {
  const testing::TestScene t = testing::makeTestScene();
  const std::filesystem::path dir = testing::scratchFolder("annotation");
  ExportRequest plain;
  plain.path = dir / "plain.exr";
  plain.multiplier = 2;
  ExportRequest annotated = plain;
  annotated.path = dir / "annotated.exr";
  annotated.annotation.enabled = true;
  annotated.annotation.text = "Bone";
  exportImages(*t.volume, t.scene, plain);
  exportImages(*t.volume, t.scene, annotated);
  const testing::ReadImage a = testing::readImage(plain.path), b = testing::readImage(annotated.path);
  // Two lines ("Bone", the software line) at text scale 2 (20-pixel type), a margin of 8 pixels.
  const int scale = annotationScale(30, 2), margin = annotationMargin(scale);
  EXPECT_EQ(annotationFontSize(scale), 20);
  const int top = a.height - margin - app::measureText({"Bone", "x"}, annotationFontSize(scale)).height;
  int changed = 0, opaque = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (a.at(x, y, 3) != b.at(x, y, 3) || a.at(x, y, 0) != b.at(x, y, 0)) {
        ++changed;
        EXPECT_GE(y, top) << "text only in the bottom-left box";
        EXPECT_LT(y, a.height - margin);
        EXPECT_GE(x, margin);
        EXPECT_GT(b.at(x, y, 3), 0.0f);
        opaque += b.at(x, y, 3) == 1.0f;
      }
  EXPECT_GT(changed, 100);
  EXPECT_GT(opaque, changed / 2) << "glyphs and halo are opaque, only their anti-aliased rims are not";
  EXPECT_EQ(b.at(a.width - 1, 0, 3), 0.0f) << "the top-right corner stays transparent";
}

}  // namespace
}  // namespace tessera::exporting
