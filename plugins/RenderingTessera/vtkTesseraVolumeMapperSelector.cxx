// SPDX-License-Identifier: MIT
#include "vtkTesseraVolumeMapperSelector.h"

#include <cstdlib>
#include <cstring>

#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPlaneCollection.h"
#include "vtkTesseraVolumeMapper.h"

vtkStandardNewMacro(vtkTesseraVolumeMapperSelector);

namespace {
const char* const kNames[] = {"tessera", "fixed-point", "gpu"};
}

vtkVolumeMapper* vtkTesseraVolumeMapperSelector::CreateMapper(int kind) {
  switch (kind) {
    case Tessera: return vtkTesseraVolumeMapper::New();
    case FixedPoint: return vtkFixedPointVolumeRayCastMapper::New();
    case GPU: return vtkOpenGLGPUVolumeRayCastMapper::New();
    default: return nullptr;
  }
}

vtkVolumeMapper* vtkTesseraVolumeMapperSelector::CreateDefault(int kind) {
  if (const char* env = std::getenv("TESSERA_VOLUME_MAPPER")) {
    const int k = KindFromName(env);
    if (k >= 0) kind = k;
  }
  return CreateMapper(kind);
}

int vtkTesseraVolumeMapperSelector::KindFromName(const char* name) {
  if (!name) return -1;
  for (int k = 0; k < 3; ++k)
    if (std::strcmp(name, kNames[k]) == 0) return k;
  return -1;
}

const char* vtkTesseraVolumeMapperSelector::NameOfKind(int kind) {
  return kind >= 0 && kind < 3 ? kNames[kind] : "unknown";
}

int vtkTesseraVolumeMapperSelector::KindOf(vtkVolumeMapper* m) {
  if (vtkTesseraVolumeMapper::SafeDownCast(m)) return Tessera;
  if (vtkFixedPointVolumeRayCastMapper::SafeDownCast(m)) return FixedPoint;
  if (vtkGPUVolumeRayCastMapper::SafeDownCast(m)) return GPU;
  return -1;
}

void vtkTesseraVolumeMapperSelector::SetSampleDistance(vtkVolumeMapper* m, double d) {
  if (auto* t = vtkTesseraVolumeMapper::SafeDownCast(m)) {
    t->SetSampleDistance(d);
    t->LockSampleDistanceToInputSpacingOff();
  } else if (auto* f = vtkFixedPointVolumeRayCastMapper::SafeDownCast(m)) {
    f->SetSampleDistance(float(d));
    f->LockSampleDistanceToInputSpacingOff();
  } else if (auto* g = vtkGPUVolumeRayCastMapper::SafeDownCast(m)) {
    g->SetSampleDistance(float(d));
    g->LockSampleDistanceToInputSpacingOff();
  }
}

void vtkTesseraVolumeMapperSelector::SetInteractiveAdjustment(vtkVolumeMapper* m, bool on) {
  if (auto* t = vtkTesseraVolumeMapper::SafeDownCast(m)) {
    t->SetAutoAdjustImageSubsampling(on);
    if (!on) t->SetImageSubsampling(1);
  } else if (auto* f = vtkFixedPointVolumeRayCastMapper::SafeDownCast(m)) {
    f->SetAutoAdjustSampleDistances(on);
    if (!on) f->SetImageSampleDistance(1.0f);
  } else if (auto* g = vtkGPUVolumeRayCastMapper::SafeDownCast(m)) {
    g->SetAutoAdjustSampleDistances(on);
  }
}

void vtkTesseraVolumeMapperSelector::CopySettings(vtkVolumeMapper* from, vtkVolumeMapper* to) {
  if (!from || !to) return;
  if (from->GetNumberOfInputConnections(0) > 0) to->SetInputConnection(from->GetInputConnection(0, 0));
  else to->SetInputDataObject(from->GetInputDataObject(0, 0));
  to->SetBlendMode(from->GetBlendMode());
  to->SetCropping(from->GetCropping());
  to->SetCroppingRegionPlanes(from->GetCroppingRegionPlanes());
  to->SetCroppingRegionFlags(from->GetCroppingRegionFlags());
  to->SetClippingPlanes(from->GetClippingPlanes());
  double d = -1.0;
  if (auto* t = vtkTesseraVolumeMapper::SafeDownCast(from)) d = t->GetSampleDistance();
  else if (auto* f = vtkFixedPointVolumeRayCastMapper::SafeDownCast(from)) d = f->GetSampleDistance();
  else if (auto* g = vtkGPUVolumeRayCastMapper::SafeDownCast(from)) d = g->GetSampleDistance();
  if (d > 0.0) SetSampleDistance(to, d);
}

void vtkTesseraVolumeMapperSelector::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Kinds: tessera, fixed-point, gpu\n";
}
