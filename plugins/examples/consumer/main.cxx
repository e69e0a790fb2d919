// SPDX-License-Identifier: MIT
// A VTK program that renders a synthetic sphere with Tessera's mapper, chosen through the selector,
// and prints how much of the window it lit. Exit status 0 when the volume is visible.
#include <cmath>
#include <iostream>

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTesseraVolumeMapperSelector.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

int main() {
  vtkNew<vtkImageData> image;
  image->SetDimensions(64, 64, 64);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* voxels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int k = 0; k < 64; ++k)
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i)
        voxels[(k * 64 + j) * 64 + i] = std::hypot(i - 31.5, j - 31.5, k - 31.5) < 24.0 ? 200 : 0;

  auto mapper = vtkSmartPointer<vtkVolumeMapper>::Take(
      vtkTesseraVolumeMapperSelector::CreateDefault(vtkTesseraVolumeMapperSelector::Tessera));
  mapper->SetInputData(image);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0, 0, 0);
  color->AddRGBPoint(255, 1.0, 0.8, 0.6);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(100, 0.0);
  opacity->AddPoint(200, 0.8);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->GetProperty()->SetColor(color);
  volume->GetProperty()->SetScalarOpacity(opacity);
  volume->GetProperty()->ShadeOn();

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(128, 128);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();

  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetRGBACharPixelData(0, 0, 127, 127, 0, pixels);
  int lit = 0;
  for (vtkIdType p = 0; p < 128 * 128; ++p) lit += pixels->GetValue(p * 4) > 10;
  std::cout << vtkTesseraVolumeMapperSelector::NameOfKind(vtkTesseraVolumeMapperSelector::KindOf(mapper))
            << " mapper lit " << lit << " of " << 128 * 128 << " pixels\n";
  return lit > 128 * 128 / 10 ? 0 : 1;
}
