# SPDX-License-Identifier: MIT
"""Renders a synthetic sphere with Tessera's mapper from Python (Debian's python3-vtk9 plus the wrapped
module tessera_vtk) and checks that it is visible and that the selector names the mapper."""
import sys

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR, vtkUnsignedCharArray
from vtkmodules.vtkImagingSources import vtkImageEllipsoidSource
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

import tessera_vtk

source = vtkImageEllipsoidSource()
source.SetWholeExtent(0, 63, 0, 63, 0, 63)
source.SetCenter(32, 32, 32)
source.SetRadius(22, 18, 26)
source.SetInValue(200)
source.SetOutValue(0)
source.SetOutputScalarTypeToUnsignedChar()

Selector = tessera_vtk.vtkTesseraVolumeMapperSelector
mapper = Selector.CreateMapper(Selector.Tessera)
mapper.SetInputConnection(source.GetOutputPort())
color = vtkColorTransferFunction()
color.AddRGBPoint(0, 0, 0, 0)
color.AddRGBPoint(255, 1.0, 0.8, 0.6)
opacity = vtkPiecewiseFunction()
opacity.AddPoint(0, 0.0)
opacity.AddPoint(100, 0.0)
opacity.AddPoint(200, 0.8)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.ShadeOn()
prop.SetInterpolationTypeToLinear()
volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
renderer = vtkRenderer()
renderer.AddVolume(volume)
window = vtkRenderWindow()
window.SetSize(96, 96)
window.AddRenderer(renderer)
renderer.ResetCamera()
window.Render()

pixels = vtkUnsignedCharArray()
window.GetRGBACharPixelData(0, 0, 95, 95, 0, pixels)
lit = sum(1 for p in range(96 * 96) if pixels.GetValue(4 * p) > 10)
name = Selector.NameOfKind(Selector.KindOf(mapper))
print(f"{name} mapper lit {lit} of {96 * 96} pixels, bricks built {mapper.GetBrickBuildCount()}")
ok = name == "tessera" and lit > 96 * 96 // 20 and mapper.GetBrickBuildCount() == 1

# The other mappers' API, called from Python: render to image gives the frame, window depth inside (0, 1).
mapper.RenderToImageOn()
mapper.UseJitteringOn()
mapper.SetMaximumImageSampleDistance(2.0)
renderer.GetActiveCamera().Azimuth(10.0)
window.Render()
from vtkmodules.vtkCommonDataModel import vtkImageData
colour, depth = vtkImageData(), vtkImageData()
mapper.GetColorImage(colour)
mapper.GetDepthImage(depth)
near = [depth.GetScalarComponentAsFloat(i, j, 0, 0) for i in range(96) for j in range(96)]
hits = sum(1 for z in near if 0.0 < z < 1.0)
print(f"render to image: {colour.GetDimensions()}, {hits} pixels with a depth, "
      f"estimated {mapper.GetEstimatedRenderTime(renderer, volume):.4f} s")
ok = ok and colour.GetDimensions()[:2] == (96, 96) and hits > 96 * 96 // 20 and mapper.IsRenderSupported(window, prop) == 1

# The blend modes of VTK's GPU mapper and the cropping region sets, from Python: each draws something
# and none gives an error.
mapper.RenderToImageOff()
prop.GetIsoSurfaceValues().SetValue(0, 150.0)  # opacity 0.4 there (100 has none: it would draw nothing)
for setup in (lambda: mapper.SetBlendModeToAdditive(), lambda: mapper.SetBlendModeToIsoSurface(),
              lambda: (mapper.SetBlendModeToAverageIntensity(), mapper.SetAverageIntensityModeToClassifiedMean()),
              lambda: (mapper.SetBlendModeToComposite(), mapper.CroppingOn(),
                       mapper.SetCroppingRegionPlanes(10, 40, 10, 40, 10, 40), mapper.SetCroppingRegionFlagsToCross())):
    setup()
    renderer.GetActiveCamera().Azimuth(5.0)
    window.Render()
    window.GetRGBACharPixelData(0, 0, 95, 95, 0, pixels)
    drawn = sum(1 for p in range(96 * 96) if pixels.GetValue(4 * p) > 2)
    print(f"blend {mapper.GetBlendMode()} cropping {mapper.GetCropping()}: {drawn} pixels drawn, "
          f"error '{mapper.GetLastError()}'")
    ok = ok and drawn > 96 * 96 // 20 and mapper.GetLastError() == ""

# The renderer's lights, from Python: a red scene light from the side instead of the headlight tints the
# picture red (the engine lights with VTK's lights, not a white headlight of its own).
from vtkmodules.vtkRenderingCore import vtkLight
mapper.CroppingOff()
mapper.SetBlendModeToComposite()


def red_and_green():
    renderer.GetActiveCamera().Azimuth(5.0)
    window.Render()
    window.GetRGBACharPixelData(0, 0, 95, 95, 0, pixels)
    return (sum(pixels.GetValue(4 * p) for p in range(96 * 96)),
            sum(pixels.GetValue(4 * p + 1) for p in range(96 * 96)))


white_red, white_green = red_and_green()  # the headlight
light = vtkLight()
light.SetLightTypeToSceneLight()
light.SetPosition(400.0, 100.0, 300.0)
light.SetFocalPoint(32.0, 32.0, 32.0)
light.SetColor(1.0, 0.1, 0.1)
renderer.AddLight(light)
red, green = red_and_green()
print(f"headlight: red / green {white_red / max(white_green, 1):.2f}; red scene light: {red / max(green, 1):.2f}, "
      f"error '{mapper.GetLastError()}'")
ok = ok and red / max(green, 1) > 1.3 * white_red / max(white_green, 1) and mapper.GetLastError() == ""

# A binary mask from Python (as vtkGPUVolumeRayCastMapper takes it): the half y < 32 inside draws,
# the other half not.
mask = vtkImageData()
mask.SetDimensions(64, 64, 64)
mask.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
inside = mask.GetPointData().GetScalars()
for i in range(64 * 64 * 64):
    inside.SetValue(i, 255 if (i // 64) % 64 < 32 else 0)  # y: the view-up axis, across the picture
before_red, _ = red_and_green()
mapper.SetMaskTypeToBinary()
mapper.SetMaskInput(mask)
masked_red, _ = red_and_green()
mapper.SetMaskInput(None)
print(f"binary mask: red sum {before_red} unmasked, {masked_red} masked, error '{mapper.GetLastError()}'")
ok = ok and 0 < masked_red < 0.7 * before_red and mapper.GetLastError() == ""

# Four dependent components from Python (RGBA, IndependentComponentsOff): the colour comes from the data -
# a pure-green RGB with the ellipsoid as opacity draws green, not the colour function's warm tone.
renderer.RemoveAllLights()
rgba = vtkImageData()
rgba.SetDimensions(64, 64, 64)
rgba.AllocateScalars(VTK_UNSIGNED_CHAR, 4)
source.Update()
shape = source.GetOutput().GetPointData().GetScalars()
values = rgba.GetPointData().GetScalars()
for i in range(64 * 64 * 64):
    values.SetTuple4(i, 0, 255, 0, shape.GetValue(i))
mapper.SetInputData(rgba)
prop.IndependentComponentsOff()
red, green = red_and_green()
print(f"RGBA components: red / green {red / max(green, 1):.3f}, green sum {green}, error '{mapper.GetLastError()}'")
ok = (ok and green > 96 * 96 // 20 * 50 and red < green / 10 and  # red: the white specular only
     mapper.GetLastError() == "")
sys.exit(0 if ok else 1)
