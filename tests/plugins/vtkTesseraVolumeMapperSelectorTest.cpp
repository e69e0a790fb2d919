// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cstdlib>

#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkSmartPointer.h"
#include "vtkTesseraVolumeMapper.h"
#include "vtkTesseraVolumeMapperSelector.h"

namespace {

using Selector = vtkTesseraVolumeMapperSelector;

vtkSmartPointer<vtkVolumeMapper> make(int kind) { return vtkSmartPointer<vtkVolumeMapper>::Take(Selector::CreateMapper(kind)); }

TEST(vtkTesseraVolumeMapperSelector, CreatesEachKindAndNamesIt) {
  EXPECT_TRUE(vtkTesseraVolumeMapper::SafeDownCast(make(Selector::Tessera)));
  EXPECT_TRUE(vtkFixedPointVolumeRayCastMapper::SafeDownCast(make(Selector::FixedPoint)));
  EXPECT_TRUE(vtkGPUVolumeRayCastMapper::SafeDownCast(make(Selector::GPU)));
  EXPECT_EQ(make(7), nullptr);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(Selector::KindFromName(Selector::NameOfKind(k)), k);
    EXPECT_EQ(Selector::KindOf(make(k)), k);
  }
  EXPECT_EQ(Selector::KindFromName("smart"), -1);
  EXPECT_EQ(Selector::KindFromName(nullptr), -1);
}

TEST(vtkTesseraVolumeMapperSelector, EnvironmentOverridesTheDefault) {
  ::setenv("TESSERA_VOLUME_MAPPER", "fixed-point", 1);
  EXPECT_EQ(Selector::KindOf(vtkSmartPointer<vtkVolumeMapper>::Take(Selector::CreateDefault())), Selector::FixedPoint);
  ::setenv("TESSERA_VOLUME_MAPPER", "nonsense", 1);
  EXPECT_EQ(Selector::KindOf(vtkSmartPointer<vtkVolumeMapper>::Take(Selector::CreateDefault())), Selector::Tessera);
  ::unsetenv("TESSERA_VOLUME_MAPPER");
}

TEST(vtkTesseraVolumeMapperSelector, CopiesSharedSettings) {
  auto from = make(Selector::Tessera);
  from->SetBlendModeToMaximumIntensity();
  from->SetCropping(1);
  const double planes[6] = {1, 2, 3, 4, 5, 6};
  from->SetCroppingRegionPlanes(planes);
  auto plane = vtkSmartPointer<vtkPlane>::New();
  from->AddClippingPlane(plane);
  Selector::SetSampleDistance(from, 0.5);
  for (int k : {Selector::FixedPoint, Selector::GPU}) {
    auto to = make(k);
    Selector::CopySettings(from, to);
    EXPECT_EQ(to->GetBlendMode(), vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
    EXPECT_TRUE(to->GetCropping());
    EXPECT_DOUBLE_EQ(to->GetCroppingRegionPlanes()[5], 6.0);
    ASSERT_TRUE(to->GetClippingPlanes());
    EXPECT_EQ(to->GetClippingPlanes()->GetNumberOfItems(), 1);
  }
  auto fp = make(Selector::FixedPoint);
  Selector::CopySettings(from, fp);
  EXPECT_FLOAT_EQ(vtkFixedPointVolumeRayCastMapper::SafeDownCast(fp)->GetSampleDistance(), 0.5f);
}

}  // namespace
