// SPDX-License-Identifier: MIT
// The bridge both ways (TesseraVtkBridge.h): what engine-to-VTK makes, VTK-to-engine reads back as it
// was - volumes of every voxel type (placed and not, without a copy), transfer functions, appearances
// and cameras - and the one voxel-type mapping agrees with itself.
#include "TesseraVtkBridge.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/util/Error.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

namespace tessera::plugin {
namespace {

std::shared_ptr<volume::Volume> oblique(volume::VoxelType type) {
  volume::Geometry g;
  g.dims = {5, 4, 3};
  g.spacing = {0.5, 0.75, 2.5};
  g.origin = {-10.0, 20.0, 3.5};
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.direction = glm::dmat3(glm::dvec3(c, s, 0.0), glm::dvec3(-s, c, 0.0), glm::dvec3(0.0, 0.0, 1.0));
  auto v = std::make_shared<volume::Volume>(type, g);
  for (std::size_t i = 0; i < v->byteSize(); ++i) v->bytes()[i] = std::byte((i * 37 + 11) % 251);
  if (type == volume::VoxelType::Float32)
    for (std::size_t i = 0; i < v->voxelCount(); ++i) v->data<float>()[i] = float(i) * 0.25f - 7.0f;
  v->updateRange();
  return v;
}

TEST(TesseraVtkBridge, VoxelTypesMapBothWays) {
  for (volume::VoxelType t : {volume::VoxelType::UInt8, volume::VoxelType::Int16, volume::VoxelType::UInt16,
                              volume::VoxelType::Float32})
    EXPECT_EQ(voxelTypeFor(vtkScalarType(t)), t);
  EXPECT_EQ(voxelTypeFor(VTK_SIGNED_CHAR), volume::VoxelType::Int16);
  EXPECT_EQ(voxelTypeFor(VTK_DOUBLE), volume::VoxelType::Float32);
}

TEST(TesseraVtkBridge, VolumesRoundTripWithoutACopy) {
  for (volume::VoxelType t : {volume::VoxelType::UInt8, volume::VoxelType::Int16, volume::VoxelType::UInt16,
                              volume::VoxelType::Float32}) {
    const std::shared_ptr<const volume::Volume> v = oblique(t);
    // Placed: the image holds the whole geometry.
    vtkSmartPointer<vtkImageData> placed = imageFromVolume(v, true);
    const std::shared_ptr<volume::Volume> back = volumeFromImage(placed, placed->GetPointData()->GetScalars());
    EXPECT_EQ(back->type(), t);
    EXPECT_EQ(back->dims(), v->dims());
    for (int a = 0; a < 3; ++a) {
      EXPECT_DOUBLE_EQ(back->geometry().spacing[a], v->geometry().spacing[a]);
      EXPECT_DOUBLE_EQ(back->geometry().origin[a], v->geometry().origin[a]);
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(back->geometry().direction[a][r], v->geometry().direction[a][r], 1e-15);
    }
    EXPECT_EQ(back->bytes(), v->bytes()) << "the engine reads the same memory";
    // Unplaced: spacing only in the image; patientMatrix places it where the placed image is.
    vtkSmartPointer<vtkImageData> unplaced = imageFromVolume(v, false);
    const std::shared_ptr<volume::Volume> local = volumeFromImage(unplaced, unplaced->GetPointData()->GetScalars());
    const std::shared_ptr<const volume::Volume> expected = unplacedVolume(v);
    EXPECT_EQ(local->geometry().origin, expected->geometry().origin);
    EXPECT_EQ(local->geometry().direction, expected->geometry().direction);
    EXPECT_EQ(std::memcmp(local->bytes(), v->bytes(), v->byteSize()), 0);
    vtkSmartPointer<vtkMatrix4x4> m = patientMatrix(v->geometry());
    const glm::dvec3 index(3.0, 1.0, 2.0);
    const glm::dvec3 world = v->geometry().indexToWorld(index);
    const double local4[4] = {index.x * v->geometry().spacing.x, index.y * v->geometry().spacing.y,
                              index.z * v->geometry().spacing.z, 1.0};
    double placedPoint[4];
    m->MultiplyPoint(local4, placedPoint);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(placedPoint[a], world[a], 1e-12);
  }
}

// Interleaved components become one volume each, placed as the image is: the last one gives opacity.
TEST(TesseraVtkBridge, DependentComponentsSplitIntoVolumes) {
  auto image = imageFromVolume(oblique(volume::VoxelType::Int16), true);
  for (int count : {2, 4}) {
    auto scalars = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(VTK_SHORT));
    scalars->SetNumberOfComponents(count);
    scalars->SetNumberOfTuples(image->GetNumberOfPoints());
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
      for (int c = 0; c < count; ++c) scalars->SetComponent(i, c, double(i * 10 + c - 300));
    const ComponentVolumes v = componentsFromImage(image, scalars, false, false);
    ASSERT_TRUE(v.opacity);
    EXPECT_EQ(v.colour.mode, count == 2 ? render::ComponentMode::MappedColour : render::ComponentMode::DirectRgb);
    ASSERT_EQ(v.colour.volumes.size(), std::size_t(count - 1));
    const volume::Volume placed = *volumeFromImage(image, image->GetPointData()->GetScalars());
    EXPECT_EQ(v.opacity->geometry().origin, placed.geometry().origin);
    EXPECT_EQ(v.opacity->geometry().direction, placed.geometry().direction);
    EXPECT_EQ(v.opacity->type(), volume::VoxelType::Int16);
    for (int i = 0; i < 5; ++i) {
      const std::size_t n = std::size_t(i) + 5 * 7;
      EXPECT_EQ(v.opacity->data<std::int16_t>()[n], std::int16_t(n * 10 + count - 1 - 300));
      for (int c = 0; c + 1 < count; ++c) EXPECT_EQ(v.colour.volumes[std::size_t(c)]->data<std::int16_t>()[n], std::int16_t(n * 10 + c - 300));
    }
    EXPECT_EQ(v.opacity->minValue(), double(count - 1 - 300));
    EXPECT_NO_THROW(v.colour.validate(*v.opacity));
    // Independent: component 0 is the volume, the others beside it.
    const ComponentVolumes independent = componentsFromImage(image, scalars, false, true);
    EXPECT_EQ(independent.colour.mode, render::ComponentMode::Independent);
    ASSERT_EQ(independent.colour.volumes.size(), std::size_t(count - 1));
    EXPECT_EQ(independent.opacity->data<std::int16_t>()[40], std::int16_t(40 * 10 - 300));
    EXPECT_EQ(independent.colour.volumes.back()->data<std::int16_t>()[40], std::int16_t(40 * 10 + count - 1 - 300));
  }
  // Three dependent components are no VTK mode; more than four independent ones neither.
  auto five = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(VTK_UNSIGNED_CHAR));
  five->SetNumberOfComponents(5);
  five->SetNumberOfTuples(image->GetNumberOfPoints());
  EXPECT_THROW(componentsFromImage(image, five, false, true), util::Error);
  auto three = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(VTK_UNSIGNED_CHAR));
  three->SetNumberOfComponents(3);
  three->SetNumberOfTuples(image->GetNumberOfPoints());
  EXPECT_THROW(componentsFromImage(image, three, false, false), util::Error);
  // One component: the volume as volumeFromImage reads it, no colour components.
  const ComponentVolumes one = componentsFromImage(image, image->GetPointData()->GetScalars(), false, true);
  EXPECT_FALSE(one.colour.active());
  EXPECT_TRUE(one.opacity->wrapsExternalMemory());
}

TEST(TesseraVtkBridge, TheImageKeepsTheVolumeAlive) {
  std::weak_ptr<const volume::Volume> weak;
  vtkSmartPointer<vtkImageData> image;
  {
    std::shared_ptr<const volume::Volume> v = oblique(volume::VoxelType::Int16);
    weak = v;
    image = imageFromVolume(v, true);
  }
  EXPECT_FALSE(weak.expired());
  image = nullptr;
  EXPECT_TRUE(weak.expired());
}

TEST(TesseraVtkBridge, TransferAndAppearanceRoundTrip) {
  transfer::TransferFunction tf;
  tf.color = {{-1000.0, {0.0, 0.0, 0.0}}, {200.0, {0.9, 0.5, 0.3}}, {3000.0, {1.0, 1.0, 1.0}}};
  tf.opacity = {{-1000.0, 0.0}, {150.0, 0.0}, {400.0, 0.8}, {3000.0, 1.0}};
  tf.gradientOpacity = {{0.0, 0.0}, {50.0, 1.0}};
  render::Appearance ap;
  ap.shading.enabled = true;
  ap.shading.ambient = 0.15;
  ap.shading.diffuse = 0.6;
  ap.shading.specular = 0.35;
  ap.shading.specularPower = 24.0;
  ap.interpolation = render::Interpolation::Nearest;
  ap.opacityUnitDistance = 2.5;
  ap.blend = render::BlendMode::Isosurface;
  ap.isoValues = {100.0, 700.0};
  auto p = vtkSmartPointer<vtkVolumeProperty>::New();
  applyTransfer(p, tf, ap);
  const transfer::TransferFunction tfBack = transferFunctionFrom(p);
  ASSERT_EQ(tfBack.color.size(), tf.color.size());
  for (std::size_t i = 0; i < tf.color.size(); ++i) {
    EXPECT_EQ(tfBack.color[i].x, tf.color[i].x);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(tfBack.color[i].rgb[c], tf.color[i].rgb[c]);
  }
  ASSERT_EQ(tfBack.opacity.size(), tf.opacity.size());
  for (std::size_t i = 0; i < tf.opacity.size(); ++i) {
    EXPECT_EQ(tfBack.opacity[i].x, tf.opacity[i].x);
    EXPECT_EQ(tfBack.opacity[i].alpha, tf.opacity[i].alpha);
  }
  ASSERT_EQ(tfBack.gradientOpacity.size(), 2u);
  EXPECT_EQ(tfBack.gradientOpacity[1].x, 50.0);
  BlendSettings blend;
  blend.mode = vtkVolumeMapper::ISOSURFACE_BLEND;
  const render::Appearance apBack = appearanceFrom(p, blend, 0.7);
  EXPECT_EQ(apBack.shading.enabled, true);
  EXPECT_EQ(apBack.shading.ambient, 0.15);
  EXPECT_EQ(apBack.shading.diffuse, 0.6);
  EXPECT_EQ(apBack.shading.specular, 0.35);
  EXPECT_EQ(apBack.shading.specularPower, 24.0);
  EXPECT_EQ(apBack.interpolation, render::Interpolation::Nearest);
  EXPECT_EQ(apBack.opacityUnitDistance, 2.5);
  EXPECT_EQ(apBack.isoValues, ap.isoValues);
  // A function without gradient opacity, applied to the same property, leaves none behind.
  tf.gradientOpacity.clear();
  ap.isoValues = {300.0};
  applyTransfer(p, tf, ap);
  EXPECT_TRUE(transferFunctionFrom(p).gradientOpacity.empty());
  EXPECT_EQ(appearanceFrom(p, blend, 0.7).isoValues, std::vector<double>{300.0});
}

TEST(TesseraVtkBridge, CamerasRoundTrip) {
  for (bool parallel : {false, true}) {
    render::Camera c;
    c.position = {100.0, -250.0, 40.0};
    c.focalPoint = {10.0, 5.0, -20.0};
    c.viewUp = glm::normalize(glm::cross(glm::cross(c.focalPoint - c.position, glm::dvec3(0, 0, 1)), c.focalPoint - c.position));
    c.viewAngle = 35.0;
    c.parallelScale = 80.0;
    c.parallel = parallel;
    c.windowCenter = {0.1, -0.2};
    auto cam = vtkSmartPointer<vtkCamera>::New();
    applyCamera(cam, c);
    const render::Camera back = cameraFrom(cam, 1.0);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(back.position[a], c.position[a], 1e-9);
      EXPECT_NEAR(back.focalPoint[a], c.focalPoint[a], 1e-9);
      EXPECT_NEAR(back.viewUp[a], c.viewUp[a], 1e-9);
    }
    EXPECT_NEAR(back.viewAngle, c.viewAngle, 1e-9);
    EXPECT_EQ(back.parallel, parallel);
    EXPECT_NEAR(back.parallelScale, c.parallelScale, 1e-9);
    EXPECT_NEAR(back.windowCenter.x, c.windowCenter.x, 1e-12);
    EXPECT_NEAR(back.windowCenter.y, c.windowCenter.y, 1e-12);
  }
}

}  // namespace
}  // namespace tessera::plugin
