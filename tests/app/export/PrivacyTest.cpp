// SPDX-License-Identifier: MIT
// The privacy rule's redaction: what counts as an identifier in free text and in the volume's name.
#include "app/export/Privacy.h"

#include <gtest/gtest.h>

namespace tessera::exporting {
namespace {

const PatientIdentifiers kIds{"Doe^Jane^Q", "PID-4711", "19700101"};

TEST(Privacy, RedactsNameComponentsIdAndBirthDateInAnySpelling) {
  EXPECT_EQ(redactIdentifiers("Doe^Jane^Q: CT head", &kIds), "***^***^Q: CT head") << "Q: one letter stays";
  EXPECT_EQ(redactIdentifiers("JANE DOE pid-4711", &kIds), "*** *** ***");
  EXPECT_EQ(redactIdentifiers("born 19700101 / 1970-01-01", &kIds), "born *** / ***");
  EXPECT_EQ(redactIdentifiers("bone window", &kIds), "bone window");
  EXPECT_EQ(redactIdentifiers("Doe^Jane", nullptr), "Doe^Jane") << "nothing known, nothing to redact";
  const PatientIdentifiers empty;
  EXPECT_EQ(redactIdentifiers("Doe", &empty), "Doe");
}

TEST(Privacy, VolumeNameKeepsOnlyTheLastComponent) {
  EXPECT_EQ(embeddableVolumeName("/pacs/Doe^Jane/ct/head.nrrd", nullptr), "head.nrrd");
  EXPECT_EQ(embeddableVolumeName("/pacs/Doe^Jane/series/", nullptr), "series") << "a folder";
  EXPECT_EQ(embeddableVolumeName("/pacs/DOE_JANE_PID-4711/", &kIds), "***_***_***");
  EXPECT_EQ(embeddableVolumeName("/pacs/1.2.840.113619.2.55.3", nullptr), "***") << "a UID as a folder name";
  EXPECT_EQ(embeddableVolumeName("/x/1.2.840.113619.2.55.3.604.dcm", nullptr), "***.dcm");
  EXPECT_EQ(embeddableVolumeName("/x/v1.2.nii.gz", nullptr), "v1.2.nii.gz");
}

TEST(Privacy, SceneKeepsTheFormatAndDropsTheSeries) {
  io::Scene scene;
  scene.volume.path = "/pacs/Doe^Jane/study/Doe.nrrd";
  scene.volume.format = io::VolumeFormat::Dicom;
  scene.volume.series = "1.2.3.4.5";
  const io::Scene out = embeddableScene(scene, &kIds);
  EXPECT_EQ(out.volume.path, "***.nrrd");
  EXPECT_TRUE(out.volume.path.is_relative());
  EXPECT_EQ(out.volume.format, io::VolumeFormat::Dicom);
  EXPECT_TRUE(out.volume.series.empty());
  EXPECT_EQ(writeScene(out).find("Doe"), std::string::npos);

  io::Scene fixture;
  fixture.volume.format = io::VolumeFormat::Fixture;
  fixture.volume.fixture.name = "torus-ish";
  EXPECT_EQ(embeddableScene(fixture, &kIds).volume.fixture.name, "torus-ish");
}

}  // namespace
}  // namespace tessera::exporting
