// SPDX-License-Identifier: MIT
/**
 * @class   vtkTesseraVolumeMapperSelector
 * @brief   One place for an application to choose its volume mapper.
 *
 * vtkSmartVolumeMapper in stock VTK 9.1 cannot be redirected to another CPU mapper through the object
 * factory (it creates its CPU mapper with vtkStandardNewMacro). This selector creates Tessera's mapper,
 * vtkFixedPointVolumeRayCastMapper or vtkGPUVolumeRayCastMapper (the OpenGL implementation, created
 * directly so no autoinit is needed for it), by kind or by name, and sets the settings they share the
 * same way on each (sample distance, interactive adjustment), so switching mappers keeps a scene's look.
 *
 * Names: "tessera", "fixed-point", "gpu". The environment variable TESSERA_VOLUME_MAPPER, when set to
 * one of them, overrides the kind asked of CreateDefault().
 */
#ifndef vtkTesseraVolumeMapperSelector_h
#define vtkTesseraVolumeMapperSelector_h

#include "tesseraVTKModule.h"  // for export macro
#include "vtkObject.h"

class vtkVolumeMapper;

class TESSERAVTK_EXPORT vtkTesseraVolumeMapperSelector : public vtkObject
{
public:
  static vtkTesseraVolumeMapperSelector* New();
  vtkTypeMacro(vtkTesseraVolumeMapperSelector, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Kind
  {
    Tessera = 0,
    FixedPoint = 1,
    GPU = 2
  };

  /** A new mapper of the kind (the caller owns the reference, as with New()); nullptr for an unknown kind. */
  static vtkVolumeMapper* CreateMapper(int kind);
  /** CreateMapper(kind), unless TESSERA_VOLUME_MAPPER names another kind. */
  static vtkVolumeMapper* CreateDefault(int kind = Tessera);
  /** The kind a name stands for, or -1. */
  static int KindFromName(const char* name);
  static const char* NameOfKind(int kind);
  /** The kind of an existing mapper, or -1 when it is none of the three. */
  static int KindOf(vtkVolumeMapper* mapper);

  /**
   * Sample distance along rays in world units, and whether the mapper may coarsen its work during
   * interaction (Tessera: image subsampling from the allotted time; fixed point and GPU: their
   * AutoAdjustSampleDistances).
   */
  static void SetSampleDistance(vtkVolumeMapper* mapper, double distance);
  static void SetInteractiveAdjustment(vtkVolumeMapper* mapper, bool on);
  /** Input, blend mode, cropping, clipping planes and sample distance from one mapper to another. */
  static void CopySettings(vtkVolumeMapper* from, vtkVolumeMapper* to);

protected:
  vtkTesseraVolumeMapperSelector() = default;
  ~vtkTesseraVolumeMapperSelector() override = default;

private:
  vtkTesseraVolumeMapperSelector(const vtkTesseraVolumeMapperSelector&) = delete;
  void operator=(const vtkTesseraVolumeMapperSelector&) = delete;
};

#endif
