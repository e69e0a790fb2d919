# Tessera vs vtkFixedPointVolumeRayCastMapper with several components (docs/benchmarks-vtk.md, "Several
# components"): a 160^3 uint8 shell alone, with a colour component (two dependent), with RGB (four
# dependent), and with two more independent components (translucent ramps); shaded, linear, sample
# distance 1, 512x512, median of 8 renders turning 3 degrees each, the same run for both mappers.
# Run: PYTHONPATH=build/lib/python3/dist-packages LD_LIBRARY_PATH=build/lib \
#        tests/plugins/with-xvfb.sh python3 tests/bench/python/components_speed.py [threads]
import sys, time, statistics
import vtkmodules.vtkRenderingOpenGL2, vtkmodules.vtkRenderingVolumeOpenGL2  # noqa
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkRenderWindow, vtkRenderer, vtkVolume, vtkVolumeProperty
from vtkmodules.util.numpy_support import numpy_to_vtk
import numpy as np
import os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mappers  # noqa: E402
threads = int(sys.argv[1]) if len(sys.argv) > 1 else 2
n = 160
z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float32) / (n - 1)
r = np.sqrt((x - .5)**2 + (y - .5)**2 + (z - .5)**2)
shell = np.clip(255 * (1 - np.abs(r - 0.35) / 0.1), 0, 255).astype(np.uint8)
def image(comps):
    im = vtkImageData(); im.SetDimensions(n, n, n)
    arr = np.stack(comps, axis=-1).reshape(-1, len(comps))
    a = numpy_to_vtk(np.ascontiguousarray(arr), deep=1, array_type=VTK_UNSIGNED_CHAR)
    a.SetNumberOfComponents(len(comps)); im.GetPointData().SetScalars(a); return im
rx = (x * 255).astype(np.uint8); ry = (y * 255).astype(np.uint8); rz = (z * 255).astype(np.uint8)
scenes = {
  "1 component": (image([shell]), True),
  "2 dependent": (image([rx, shell]), False),
  "4 dependent (RGBA)": (image([rx, ry, rz, shell]), False),
  "3 independent": (image([shell, rx, rz]), True),
}
def prop(independent):
    p = vtkVolumeProperty(); p.ShadeOn(); p.SetInterpolationTypeToLinear()
    if not independent: p.IndependentComponentsOff()
    for c in range(3 if independent else 1):
        ct = vtkColorTransferFunction(); ct.AddRGBPoint(0, 1, .2, 0); ct.AddRGBPoint(255, 0, .4, 1)
        op = vtkPiecewiseFunction(); op.AddPoint(0, 0); op.AddPoint(80 + 40 * c, 0); op.AddPoint(255, 0.6 if c == 0 else 0.05)
        p.SetColor(c, ct); p.SetScalarOpacity(c, op)
    return p
def time_mapper(make, im, independent):
    m = make(); m.SetInputData(im)
    v = vtkVolume(); v.SetMapper(m); v.SetProperty(prop(independent))
    ren = vtkRenderer(); ren.AddVolume(v); win = vtkRenderWindow(); win.SetSize(512, 512); win.AddRenderer(ren); win.SetOffScreenRendering(1)
    ren.ResetCamera(); ren.GetActiveCamera().Azimuth(20); ren.GetActiveCamera().Elevation(15)
    win.Render(); ts = []
    for i in range(8):
        ren.GetActiveCamera().Azimuth(3); t = time.perf_counter(); win.Render(); ts.append(1000 * (time.perf_counter() - t))
    return statistics.median(ts)
def fp(): return mappers.fixed_point(threads)
def ts(): return mappers.tessera(threads)

for name, (im, ind) in scenes.items():
    a, b = time_mapper(fp, im, ind), time_mapper(ts, im, ind)
    print(f"{name:22s} threads {threads}: FP {a:7.1f} ms  Tessera {b:7.1f} ms  FP/Tessera {a/b:5.2f}x")
