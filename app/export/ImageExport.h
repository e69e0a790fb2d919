// SPDX-License-Identifier: MIT
#pragma once
// tessera::exporting - the screenshot / report export of the viewer: one call renders the scene
// offscreen at full quality (ExportRender.h), optionally burns in an annotation (Annotation.h), embeds
// the scene and what it was rendered from (EmbeddedMetadata.h, under the privacy rule of Privacy.h) and
// writes the file, or the N files of an orbit (Orbit.h), all or nothing (StagedFiles.h).
//
// Formats (from the extension, app::ImageWriter):
//   .png          8-bit RGB over `background`, or straight-alpha RGBA with `transparent`
//   .tif / .tiff  16-bit RGB over `background`, or straight-alpha RGBA with `transparent`
//   .exr          float32 RGBA, premultiplied, exactly the rendered values (always with alpha)
// (.pfm cannot carry metadata and is refused.)
// Failures are util::Error naming the output file (the first orbit frame's for an orbit); a cancel is
// util::Error(file, "", "cancelled"); either way no file is left behind and existing files stay.
// Not thread-safe per raycaster; the volume overload uses its own raycaster, so it may run on a worker
// thread while the GUI keeps drawing with another (progress is then called on that worker thread).
#include <array>
#include <optional>
#include <filesystem>
#include <vector>

#include "app/export/Annotation.h"
#include "app/export/ExportRender.h"
#include "app/export/Privacy.h"
#include "core/io/Scene.h"
#include "core/render/Raycaster.h"
#include "core/volume/Volume.h"

namespace tessera::exporting {

struct ExportRequest {
  std::filesystem::path path;  // the file; an orbit numbers it: out.png -> out_0000.png ...
  int multiplier = 1;          // pixels per axis times the scene's image size, 1..kMaxMultiplier
  bool transparent = false;    // PNG / TIFF: straight alpha instead of the background
  std::array<double, 3> background{0.0, 0.0, 0.0};  // PNG / TIFF without transparency
  std::optional<std::array<double, 3>> backgroundTop;  // a gradient to this at the top (the 3D view's)
  AnnotationOptions annotation;
  // Patient identifiers (passed to exportImages) go into the annotation and the "tessera:export"
  // metadata only when this is true; otherwise they are only used to redact them where they appear.
  bool includePatientIdentifiers = false;
  int orbitFrames = 0;  // 0: a single image; N in [1, kMaxOrbitFrames]: N numbered frames 360/N apart
  int tileRows = 0;     // rows per render tile (progress and cancel granularity); 0: automatic
};

// Checks a request before any work (format, multiplier and image size, frame count); util::Error
// naming the file.
void validateRequest(const ExportRequest& request, const render::View& view);

// Renders and writes; returns the files written (one, or orbitFrames). `volume` is the loaded volume
// (its dims, spacing and type are recorded); `scene` holds the view (an explicit camera: a fitted one
// must have been resolved by io::loadSceneVolume), transfer function, appearance and engine options;
// `patient` what the caller knows about the patient, or nullptr. Progress covers all frames.
std::vector<std::filesystem::path> exportImages(const volume::Volume& volume, const io::Scene& scene,
                                                const ExportRequest& request,
                                                const PatientIdentifiers* patient = nullptr,
                                                const Progress& progress = {});

// The same with a raycaster that already holds `volume` (the GUI's, to avoid bricking it again); its
// transfer function is set to the scene's and its options are restored afterwards.
std::vector<std::filesystem::path> exportImages(render::Raycaster& raycaster, const volume::Volume& volume,
                                                const io::Scene& scene, const ExportRequest& request,
                                                const PatientIdentifiers* patient = nullptr,
                                                const Progress& progress = {});

// The same from bricks prepared for these voxels (render::PreparedVolume, possibly placed otherwise:
// the GUI bricks the volume as its VTK view sees it): nothing is bricked again; `bricks` null: the first
// overload.
std::vector<std::filesystem::path> exportImages(const std::shared_ptr<const render::PreparedVolume>& bricks,
                                                const std::shared_ptr<const volume::Volume>& volume,
                                                const io::Scene& scene, const ExportRequest& request,
                                                const PatientIdentifiers* patient = nullptr,
                                                const Progress& progress = {});

}  // namespace tessera::exporting
