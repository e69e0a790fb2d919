# Tessera vs vtkFixedPointVolumeRayCastMapper on the VTK features that once ran Tessera's scalar kernel
# (issue 17's "not slower than FP"): cropping regions (inverted cross), a vtkLightKit (several coloured
# lights), nearest interpolation, additive blend, MIP with nearest; a 160^3 uint8 shell with a
# translucent ramp inside, shaded where the mode shades, sample distance 1, 512x512, median of 8
# renders turning 3 degrees each, the same run for both mappers.
# Run: PYTHONPATH=build/lib/python3/dist-packages LD_LIBRARY_PATH=build/lib \
#        tests/plugins/with-xvfb.sh python3 tests/bench/python/fallbacks_speed.py [threads]
import sys, time, statistics
import vtkmodules.vtkRenderingOpenGL2, vtkmodules.vtkRenderingVolumeOpenGL2  # noqa
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkLightKit, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty)
from vtkmodules.util.numpy_support import numpy_to_vtk
import numpy as np
import os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mappers  # noqa: E402
threads = int(sys.argv[1]) if len(sys.argv) > 1 else 2
n = 160
z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float32) / (n - 1)
r = np.sqrt((x - .5)**2 + (y - .5)**2 + (z - .5)**2)
shell = np.clip(255 * (1 - np.abs(r - 0.35) / 0.1), 0, 255)
inner = np.where(r < 0.25, 60 + 60 * x, 0)
data = np.maximum(shell, inner).astype(np.uint8)
im = vtkImageData(); im.SetDimensions(n, n, n)
im.GetPointData().SetScalars(numpy_to_vtk(data.reshape(-1), deep=1, array_type=VTK_UNSIGNED_CHAR))

def prop(shade, nearest):
    p = vtkVolumeProperty(); p.SetShade(shade)
    p.SetInterpolationTypeToNearest() if nearest else p.SetInterpolationTypeToLinear()
    ct = vtkColorTransferFunction(); ct.AddRGBPoint(0, 1, .2, 0); ct.AddRGBPoint(255, 0, .4, 1)
    op = vtkPiecewiseFunction(); op.AddPoint(0, 0); op.AddPoint(50, 0); op.AddPoint(120, 0.05); op.AddPoint(255, 0.8)
    p.SetColor(ct); p.SetScalarOpacity(op); return p

def crop(m):
    m.CroppingOn(); m.SetCroppingRegionPlanes(40, 120, 40, 120, 40, 120); m.SetCroppingRegionFlagsToInvertedCross()

def additive(m): m.SetBlendModeToAdditive()
def mip(m): m.SetBlendModeToMaximumIntensity()

cases = [  # name, shade, nearest, mapper set-up, light kit
    ("composite (reference row)", True, False, None, False),
    ("cropping: inverted cross", True, False, crop, False),
    ("vtkLightKit", True, False, None, True),
    ("nearest interpolation", True, True, None, False),
    ("additive", False, False, additive, False),
    ("MIP, nearest", False, True, mip, False),
]

def time_mapper(make, shade, nearest, setup, kit):
    m = make(); m.SetInputData(im)
    if setup: setup(m)
    v = vtkVolume(); v.SetMapper(m); v.SetProperty(prop(shade, nearest))
    ren = vtkRenderer(); ren.AddVolume(v); win = vtkRenderWindow(); win.SetSize(512, 512); win.AddRenderer(ren)
    win.SetOffScreenRendering(1)
    if kit:
        lk = vtkLightKit(); lk.AddLightsToRenderer(ren)
    ren.ResetCamera(); ren.GetActiveCamera().Azimuth(20); ren.GetActiveCamera().Elevation(15)
    win.Render(); ts = []
    for i in range(8):
        ren.GetActiveCamera().Azimuth(3); t = time.perf_counter(); win.Render(); ts.append(1000 * (time.perf_counter() - t))
    return statistics.median(ts)

def fp(): return mappers.fixed_point(threads)
def ts(): return mappers.tessera(threads)

for name, shade, nearest, setup, kit in cases:
    a, b = time_mapper(fp, shade, nearest, setup, kit), time_mapper(ts, shade, nearest, setup, kit)
    print(f"{name:28s} threads {threads}: FP {a:7.1f} ms  Tessera {b:7.1f} ms  FP/Tessera {a/b:5.2f}x")
