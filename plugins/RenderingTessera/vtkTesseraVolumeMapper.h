// SPDX-License-Identifier: MIT
/**
 * @class   vtkTesseraVolumeMapper
 * @brief   Tessera's bricked CPU raycaster as a vtkVolumeMapper.
 *
 * A thin adapter over the engine in core/ (tessera::render::Raycaster): it converts the input
 * vtkImageData, the vtkVolumeProperty, the active vtkCamera and the renderer's state (viewport, tiles,
 * depth buffer, allotted time) into the engine's volume, transfer function and view, renders, and
 * draws the premultiplied image into the render window (one textured quad, texel for ray; see
 * TesseraImageDisplay.h for why not vtkRayCastImageDisplayHelper).
 *
 * What it honours:
 * - Input: point or cell scalars (the selected array) of unsigned char, short, unsigned short or
 *   float, used as they are; signed char / char become short, other types are converted to float. Spacing,
 *   origin, extent and direction matrix; the vtkVolume's matrix (user matrix, position, orientation,
 *   scale). A data change (input or array Modified) rebricks; a property change only reclassifies.
 * - Dependent components (vtkVolumeProperty::IndependentComponentsOff), as the fixed-point mapper
 *   renders them: two components - colour from component 0 through the colour function, opacity from
 *   component 1 through the scalar opacity - and four - RGB from components 0-2 (unsigned char / 255,
 *   other types over each component's range, as the GPU mapper scales them), opacity from component 3.
 *   The gradient (shading, gradient opacity) is the opacity component's (FP's choice; the GPU mapper
 *   takes component 0's).
 * - Independent components (IndependentComponentsOn, VTK's default; 2 to 4): each component through
 *   its own colour, scalar opacity and gradient opacity functions and its own gradient, combined per
 *   sample by GetComponentWeight as the fixed-point mapper combines them (RenderContract.h); composite
 *   blend only (others are refused with one error); shading and unit distance are component 0's.
 *   Bricks and octree nodes are skipped where every weighted component is transparent.
 * - Several components and binary masks run the engine's packet kernels (label maps its scalar
 *   kernel); each component is copied into a volume of its own (one-component arrays are used in
 *   place).
 * - vtkVolumeProperty: colour (RGB or grey) and scalar opacity functions (exactly when their nodes are
 *   linear in RGB, resampled finely otherwise), gradient opacity (over the world-space gradient
 *   magnitude, data units per world unit), shade, ambient / diffuse / specular / specular power,
 *   nearest or linear interpolation, scalar opacity unit distance.
 * - Blend modes composite, maximum, minimum, average intensity (AverageIntensityMode, with the
 *   AverageIPScalarRange), additive and isosurface (the property's iso-surface values) as
 *   vtkGPUVolumeRayCastMapper defines them; slice is refused. Cropping (every region set: sub-volume,
 *   fence, cross, their inversions, any CroppingRegionFlags) and
 *   clipping planes (world space, keeping the side the normal points to).
 * - The renderer's lights that are switched on: headlight, camera and scene lights (vtkLightKit's too),
 *   directional or positional with attenuation and spot cone, their colours times intensity, and
 *   the renderer's TwoSidedLighting (the light model of core/render/RenderContract.h; a lone headlight
 *   lights the ambient term white, as vtkGPUVolumeRayCastMapper). Light edits render anew.
 * - The active camera: parallel or perspective, window centre, the near and far clipping planes, and
 *   VTK's whole projection where it says more (view shear, off-axis screens, user / model / eye
 *   transforms, and each stereo eye's own projection when the render window renders stereo).
 * - Opaque geometry: the depth buffer is read before the volume is drawn and every ray stops at it.
 * - Interactive frames: with AutoAdjustImageSubsampling on, the image-subsampling factor is chosen so
 *   that the frame fits the time the renderer allots to the volume, learnt from the frames actually
 *   rendered; a still render (long allotted time) is full quality.
 * - Progress: ProgressEvent while bricking; AbortBuild() (or returning from the ProgressEvent with
 *   SetAbortBuild(true)) cancels a build, which keeps the previous volume; a cancelled or failed build is
 *   not retried until the data changes again (Modified). VolumeMapperRenderStartEvent and
 *   VolumeMapperRenderEndEvent bracket each raycast; it stops early when the render window's
 *   CheckAbortStatus() says so (VTK throttles its AbortCheckEvent to 5 per second; AbortRender set by
 *   anyone counts at once).
 *
 * - Bricking ahead of time: SetPreparedVolume hands the mapper its input already bricked (on an
 *   application's loading thread, with its own progress and Cancel), so the first frame does not brick.
 *
 * Counters (GetBrickBuildCount, GetAdoptedVolumeCount, GetClassificationCount) let tests and applications
 * check that only what changed was rebuilt.
 */
#ifndef vtkTesseraVolumeMapper_h
#define vtkTesseraVolumeMapper_h

#include <memory>

#include "tesseraVTKModule.h"  // for export macro
#include "vtkVolumeMapper.h"

class vtkImageData;
class vtkRenderWindow;
class vtkVolumeProperty;

class vtkImageData;
class vtkRenderWindow;
#ifndef __VTK_WRAP__
namespace tessera::render {
struct PreparedVolume;
}
#endif

class TESSERAVTK_EXPORT vtkTesseraVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkTesseraVolumeMapper* New();
  vtkTypeMacro(vtkTesseraVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Distance between samples along a ray, in world units. Which one a frame uses
   * (GetEffectiveSampleDistance), first rule that applies:
   *  1. LockSampleDistanceToInputSpacing on: the smallest world-space voxel spacing of the input (after
   *     the vtkVolume's matrix);
   *  2. SetSampleDistance was called (as programs written for vtkFixedPointVolumeRayCastMapper do), or
   *     AutoAdjustSampleDistances is off: SampleDistance (default 1);
   *  3. otherwise (AutoAdjustSampleDistances on, the default, as vtkGPUVolumeRayCastMapper has it): the
   *     smallest world-space voxel spacing, so that data of any scale (0.016 mm or 50 m voxels) is sampled
   *     about once per voxel rather than once per world unit.
   * The GPU mapper ignores SetSampleDistance while AutoAdjustSampleDistances is on; here an explicit
   * distance is honoured. Keeping up with the allotted time is the image subsampling's job (below).
   */
  void SetSampleDistance(double distance);
  vtkGetMacro(SampleDistance, double);
  vtkSetMacro(AutoAdjustSampleDistances, bool);
  vtkGetMacro(AutoAdjustSampleDistances, bool);
  vtkBooleanMacro(AutoAdjustSampleDistances, bool);
  vtkSetMacro(LockSampleDistanceToInputSpacing, bool);
  vtkGetMacro(LockSampleDistanceToInputSpacing, bool);
  vtkBooleanMacro(LockSampleDistanceToInputSpacing, bool);
  /** The sample distance the next frame uses (after locking to the spacing). */
  double GetEffectiveSampleDistance(vtkVolume* vol);
  ///@}

  ///@{
  /**
   * Image subsampling. With AutoAdjustImageSubsampling on (default) the factor follows the time the
   * renderer allots to the volume, up to MaximumImageSubsampling (default 6); off, ImageSubsampling is
   * used as given (1 = every pixel).
   */
  vtkSetMacro(AutoAdjustImageSubsampling, bool);
  vtkGetMacro(AutoAdjustImageSubsampling, bool);
  vtkBooleanMacro(AutoAdjustImageSubsampling, bool);
  vtkSetClampMacro(ImageSubsampling, int, 1, 16);
  vtkGetMacro(ImageSubsampling, int);
  vtkSetClampMacro(MaximumImageSubsampling, int, 1, 16);
  vtkGetMacro(MaximumImageSubsampling, int);
  /** The factor the last frame used. */
  vtkGetMacro(LastImageSubsampling, int);
  ///@}

  ///@{
  /**
   * The image sample distances of vtkFixedPointVolumeRayCastMapper, in pixels between rays: the same
   * knob as the image subsampling above, rounded to a whole factor of at least 1 (ImageSampleDistance =
   * ImageSubsampling; Minimum / Maximum bound the factor chosen for interactive frames).
   */
  void SetImageSampleDistance(float pixels);
  float GetImageSampleDistance() const { return float(this->ImageSubsampling); }
  void SetMinimumImageSampleDistance(float pixels);
  float GetMinimumImageSampleDistance() const { return float(this->MinimumImageSubsampling); }
  void SetMaximumImageSampleDistance(float pixels);
  float GetMaximumImageSampleDistance() const { return float(this->MaximumImageSubsampling); }
  /**
   * vtkFixedPointVolumeRayCastMapper's final colour window and level: each colour channel c of the
   * finished (premultiplied) image becomes (c - level) / window + 0.5, clamped to [0, 1]; window 1,
   * level 0.5 (the defaults) leave it as it is.
   */
  vtkSetMacro(FinalColorWindow, float);
  vtkGetMacro(FinalColorWindow, float);
  vtkSetMacro(FinalColorLevel, float);
  vtkGetMacro(FinalColorLevel, float);
  /**
   * What AVERAGE_INTENSITY_BLEND computes. OpacityWeighted (the default) is vtkGPUVolumeRayCastMapper's:
   * the mean over the samples in the AverageIPScalarRange of opacity(s) times s normalised to the
   * scalar range, drawn as an opaque grey level. ClassifiedMean is Tessera's X-ray: the mean scalar
   * (over the same samples) classified once through the colour and opacity functions.
   */
  enum AverageIntensityModes { AVERAGE_OPACITY_WEIGHTED = 0, AVERAGE_CLASSIFIED_MEAN = 1 };
  vtkSetClampMacro(AverageIntensityMode, int, AVERAGE_OPACITY_WEIGHTED, AVERAGE_CLASSIFIED_MEAN);
  vtkGetMacro(AverageIntensityMode, int);
  void SetAverageIntensityModeToOpacityWeighted() { this->SetAverageIntensityMode(AVERAGE_OPACITY_WEIGHTED); }
  void SetAverageIntensityModeToClassifiedMean() { this->SetAverageIntensityMode(AVERAGE_CLASSIFIED_MEAN); }
  /** Seconds the last frame took: what the next one is expected to take. */
  float GetEstimatedRenderTime(vtkRenderer*, vtkVolume*) { return float(this->LastFrameMs / 1000.0); }
  float GetEstimatedRenderTime(vtkRenderer*) { return float(this->LastFrameMs / 1000.0); }
  /**
   * vtkGPUVolumeRayCastMapper's jittering: each ray's samples start at a fixed offset per pixel (a
   * dither that is the same on every machine and every frame, not random), so the rings a fixed lattice
   * draws on smooth surfaces become fine noise. Every skip stays exact; off by default, as in VTK.
   */
  vtkSetMacro(UseJittering, bool);
  vtkGetMacro(UseJittering, bool);
  vtkBooleanMacro(UseJittering, bool);
  /**
   * vtkGPUVolumeRayCastMapper's check: 1 when this mapper renders the property as set (one-dimensional
   * transfer functions), 0 otherwise (two-dimensional ones). The window is not needed: no GPU is used.
   */
  int IsRenderSupported(vtkRenderWindow* window, vtkVolumeProperty* property);
  /**
   * Render to image (as vtkGPUVolumeRayCastMapper): with it on, frames are kept as images instead of
   * being drawn. GetColorImage gives premultiplied RGBA (unsigned char, 4 components), GetDepthImage
   * the window depth (float, 0 near .. 1 far; 1 where no ray hit anything opaque enough) of the first
   * sample whose accumulated opacity reaches the engine's depth threshold; both are the size of the
   * frame the engine cast (the viewport divided by the image subsampling), rows from the bottom.
   */
  vtkSetMacro(RenderToImage, bool);
  vtkGetMacro(RenderToImage, bool);
  vtkBooleanMacro(RenderToImage, bool);
  void GetColorImage(vtkImageData* image);
  void GetDepthImage(vtkImageData* image);
  /**
   * Masks, as vtkGPUVolumeRayCastMapper takes them: SetMaskInput with an image of the input's
   * dimensions (for cell scalars: one mask point per cell) - its point scalars, first component, any
   * type; its own origin and spacing are not used, as the GPU mapper stretches the mask over the input. With SetMaskTypeToBinary a sample is taken
   * only where the mask's voxel nearest to it is > 0, in every blend mode. With SetMaskTypeToLabelMap
   * (the GPU mapper's default type) the nearest voxel's value is the sample's label: in composite blend a
   * label with functions of its own (vtkVolumeProperty::SetLabelColor / SetLabelScalarOpacity /
   * SetLabelGradientOpacity; a missing colour or opacity is component 0's) is blended with the volume's
   * by MaskBlendFactor (0: the volume's only, 1: the label's only), before opacity correction and shading
   * (the GPU mapper blends after shading and does not correct label opacities); label 0 and labels
   * without functions use the volume's. One component only. A mask edit (Modified) rebricks it;
   * SetMaskInput(nullptr) removes it.
   */
  void SetMaskInput(vtkImageData* mask);
  vtkImageData* GetMaskInput();
  enum { BinaryMaskType = 0, LabelMapMaskType = 1 };
  vtkSetClampMacro(MaskType, int, BinaryMaskType, LabelMapMaskType);
  vtkGetMacro(MaskType, int);
  void SetMaskTypeToBinary() { this->SetMaskType(BinaryMaskType); }
  void SetMaskTypeToLabelMap() { this->SetMaskType(LabelMapMaskType); }
  vtkSetClampMacro(MaskBlendFactor, float, 0.0f, 1.0f);
  vtkGetMacro(MaskBlendFactor, float);
  ///@}

  ///@{
  /** Stop rays at the depth buffer (opaque geometry in the same renderer). On by default. */
  vtkSetMacro(IntermixIntersectingGeometry, bool);
  vtkGetMacro(IntermixIntersectingGeometry, bool);
  vtkBooleanMacro(IntermixIntersectingGeometry, bool);
  ///@}

  ///@{
  /** Engine settings: threads (0: one per hardware thread) and brick size (power of two). */
  void SetNumberOfThreads(int threads);
  int GetNumberOfThreads() const;
  void SetBrickSize(int size);
  int GetBrickSize() const;
  /**
   * Turns the engine's exact accelerations on or off together (entry points, cell cache, brick and
   * node skipping, gradient cache): the image does not change (exactness tests, benchmarks).
   */
  void SetAccelerations(bool on);
  /** Early ray termination at 99% opacity (on by default): changes a pixel by less than 1%. */
  void SetEarlyRayTermination(bool on);
  bool GetEarlyRayTermination() const;
  ///@}

  ///@{
  /** Cancels a brick build in progress (call from a ProgressEvent observer). */
  vtkSetMacro(AbortBuild, bool);
  vtkGetMacro(AbortBuild, bool);
  ///@}

#ifndef __VTK_WRAP__
  /**
   * The input, bricked ahead of time (tessera::render::prepareVolume in core/render/PreparedVolume.h).
   * The next Render that finds the input changed uses these bricks instead of building them when they
   * hold exactly the input's voxels (the same memory, type, dims and geometry: a vtkImageData that wraps
   * the prepared volume's buffer) at this mapper's brick size; otherwise it bricks as usual. Held until
   * the next Render only, which releases it whether it used it or not (so set the input first or
   * right after, before rendering).
   */
  void SetPreparedVolume(std::shared_ptr<const tessera::render::PreparedVolume> prepared);
#endif

  ///@{
  /** What was rebuilt, and how long the last frame took (ms: whole Render, raycast part). */
  vtkGetMacro(BrickBuildCount, int);
  /** Input changes shown from a prepared volume (SetPreparedVolume), without bricking. */
  vtkGetMacro(AdoptedVolumeCount, int);
  vtkGetMacro(ClassificationCount, int);
  /**
   * Renders that drew the last image again instead of raycasting: nothing it depends on had changed
   * (camera, viewport, volume and its matrix and property, mapper settings, data, geometry depth).
   * Such a Render leaves LastFrameMs / LastRaycastMs as they were: the cost of the frame shown.
   */
  vtkGetMacro(ReusedFrameCount, int);
  vtkGetMacro(LastFrameMs, double);
  vtkGetMacro(LastRaycastMs, double);
  /** The last data change: ms to convert the input to the engine's volume, and to brick it. */
  vtkGetMacro(LastConversionMs, double);
  vtkGetMacro(LastBrickingMs, double);
  /** True when the last frame was stopped by the render window's abort check. */
  vtkGetMacro(LastFrameAborted, bool);
  /** The reason the last Render drew nothing (empty when it drew). */
  const char* GetLastError() const;
  ///@}

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow*) override;

protected:
  vtkTesseraVolumeMapper();
  ~vtkTesseraVolumeMapper() override;

  double SampleDistance = 1.0;
  bool SampleDistanceSet = false;  // SetSampleDistance was called
  bool AutoAdjustSampleDistances = true;
  bool LockSampleDistanceToInputSpacing = false;
  bool AutoAdjustImageSubsampling = true;
  int ImageSubsampling = 1;
  int MaximumImageSubsampling = 6;
  int LastImageSubsampling = 1;
  bool IntermixIntersectingGeometry = true;
  int MinimumImageSubsampling = 1;
  float FinalColorWindow = 1.0f;
  float FinalColorLevel = 0.5f;
  bool UseJittering = false;
  int AverageIntensityMode = AVERAGE_OPACITY_WEIGHTED;
  bool RenderToImage = false;
  int MaskType = LabelMapMaskType;  // as vtkGPUVolumeRayCastMapper
  float MaskBlendFactor = 1.0f;
  bool AbortBuild = false;
  int BrickBuildCount = 0;
  int AdoptedVolumeCount = 0;
  int ClassificationCount = 0;
  int ReusedFrameCount = 0;
  double LastFrameMs = 0.0;
  double LastRaycastMs = 0.0;
  double LastConversionMs = 0.0;
  double LastBrickingMs = 0.0;
  bool LastFrameAborted = false;

private:
  vtkTesseraVolumeMapper(const vtkTesseraVolumeMapper&) = delete;
  void operator=(const vtkTesseraVolumeMapper&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
