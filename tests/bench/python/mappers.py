# The two mappers as the VTK benchmarks here set them up (components_speed.py, fallbacks_speed.py):
# vtkFixedPointVolumeRayCastMapper and vtkTesseraVolumeMapper at sample distance 1, full image
# resolution, `threads` threads.
from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
import tessera_vtk


def fixed_point(threads):
    m = vtkFixedPointVolumeRayCastMapper(); m.SetSampleDistance(1.0); m.SetAutoAdjustSampleDistances(0)
    m.SetImageSampleDistance(1.0); m.SetNumberOfThreads(threads); return m


def tessera(threads):
    S = tessera_vtk.vtkTesseraVolumeMapperSelector; m = S.CreateMapper(S.Tessera); m.SetSampleDistance(1.0)
    m.SetAutoAdjustImageSubsampling(False); m.SetNumberOfThreads(threads); return m
