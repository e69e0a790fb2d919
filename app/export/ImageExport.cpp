// SPDX-License-Identifier: MIT
#include "app/export/ImageExport.h"

#include <memory>
#include <optional>
#include <string>

#include "app/export/EmbeddedMetadata.h"
#include "app/export/Orbit.h"
#include "app/export/StagedFiles.h"
#include "app/image/ImageWriter.h"
#include "core/util/Error.h"

namespace tessera::exporting {
namespace {

namespace fs = std::filesystem;

app::ImageFormat formatOf(const fs::path& file) {
  const std::optional<app::ImageFormat> format = app::imageFormatFor(file);
  if (!format || *format == app::ImageFormat::Pfm)
    throw util::Error(file.string(), "",
                      "cannot export to '" + file.extension().string() +
                          "' (expected .png, .tif, .tiff or .exr: the formats that carry the scene)");
  return *format;
}

ExportInfo exportInfo(const volume::Volume& volume, const io::Scene& embedded, const ExportRequest& request,
                      const PatientIdentifiers* patient, int frame) {
  ExportInfo info;
  const io::VolumeSource& src = embedded.volume;
  info.volumeFormat = std::string(io::formatName(src.format));
  info.volumeName = src.format == io::VolumeFormat::Fixture ? src.fixture.name : src.path.string();
  info.voxelType = std::string(volume::voxelTypeName(volume.type()));
  info.dims = volume.dims();
  info.spacing = volume.geometry().spacing;
  info.width = embedded.view.width;
  info.height = embedded.view.height;
  info.multiplier = request.multiplier;
  if (request.orbitFrames > 0) {
    info.frame = frame;
    info.frames = request.orbitFrames;
    info.degrees = orbitAngle(frame, request.orbitFrames);
  }
  if (request.includePatientIdentifiers && patient && !patient->empty()) info.patient = *patient;
  return info;
}

// The file of a frame: the requested file, or for an orbit its numbered frame.
fs::path frameFile(const ExportRequest& request, int frame) {
  return request.orbitFrames > 0 ? orbitFrameFile(request.path, frame, request.orbitFrames) : request.path;
}

// The error for the file being exported: the reason kept, the source the final file (not a temporary).
[[noreturn]] void rethrowFor(const fs::path& file, const util::Error& e) {
  if (e.reason() == "cancelled") throw util::Error(file.string(), "", "cancelled");
  throw util::Error(file.string(), e.where(), e.reason());
}

}  // namespace

void validateRequest(const ExportRequest& request, const render::View& view) {
  formatOf(request.path);
  if (request.orbitFrames < 0 || request.orbitFrames > kMaxOrbitFrames)
    throw util::Error(request.path.string(), "orbitFrames",
                      "must lie in [0, " + std::to_string(kMaxOrbitFrames) + "], got " +
                          std::to_string(request.orbitFrames));
  if (request.tileRows < 0)
    throw util::Error(request.path.string(), "tileRows", "must not be negative (0: automatic)");
  try {
    exportView(view, request.multiplier).validate();
  } catch (const util::Error& e) {
    rethrowFor(request.path, e);
  }
}

std::vector<fs::path> exportImages(render::Raycaster& raycaster, const volume::Volume& volume,
                                   const io::Scene& scene, const ExportRequest& request,
                                   const PatientIdentifiers* patient, const Progress& progress) {
  validateRequest(request, scene.view);
  const app::ImageFormat format = formatOf(request.path);
  const int frames = std::max(request.orbitFrames, 1);
  const render::View view = exportView(scene.view, request.multiplier);
  const std::string now = request.annotation.date ? currentDateText() : "";
  const int textScale = annotationScale(scene.view.height, request.multiplier);

  // What every frame embeds: the anonymised scene as this export renders it.
  io::Scene embedded = embeddableScene(scene, patient);
  embedded.view = view;
  embedded.cameraFit.reset();
  embedded.engine = exportEngineOptions(scene.engine);

  app::ImageWriteOptions write;
  write.alpha = request.transparent;
  write.background = request.background;
  write.backgroundTop = request.backgroundTop;

  StagedFiles staged;
  fs::path target = frameFile(request, 0);
  try {
    const ScopedExportSetup setup(raycaster, scene);
    for (int frame = 0; frame < frames; ++frame) {
      target = frameFile(request, frame);
      if (request.orbitFrames > 0) embedded.view.camera = orbitCamera(view.camera, orbitAngle(frame, frames));
      const Progress frameProgress = [&](double f) { return !progress || progress((frame + f) / frames); };
      render::Image image =
          renderTiled(raycaster, scene.appearance, embedded.view, request.tileRows, frameProgress);
      burnAnnotation(
          image,
          annotationLines(request.annotation, embedded.view, patient, request.includePatientIdentifiers, now),
          textScale);
      write.attributes = metadataAttributes(format, io::writeScene(embedded),
                                            exportInfo(volume, embedded, request, patient, frame));
      app::writeImage(staged.stage(target), image, write);
    }
  } catch (const util::Error& e) {
    staged.discard();
    rethrowFor(target, e);
  }
  return staged.commit();  // its errors name the file already
}

std::vector<fs::path> exportImages(const std::shared_ptr<const render::PreparedVolume>& bricks,
                                   const std::shared_ptr<const volume::Volume>& volume, const io::Scene& scene,
                                   const ExportRequest& request, const PatientIdentifiers* patient,
                                   const Progress& progress) {
  if (!bricks) return exportImages(*volume, scene, request, patient, progress);
  validateRequest(request, scene.view);
  std::unique_ptr<render::Raycaster> raycaster;
  try {
    raycaster = exportRaycaster(bricks, volume, scene);
  } catch (const util::Error& e) {
    rethrowFor(frameFile(request, 0), e);
  }
  return exportImages(*raycaster, *volume, scene, request, patient, progress);
}

std::vector<fs::path> exportImages(const volume::Volume& volume, const io::Scene& scene,
                                   const ExportRequest& request, const PatientIdentifiers* patient,
                                   const Progress& progress) {
  validateRequest(request, scene.view);  // before bricking the volume
  std::unique_ptr<render::Raycaster> raycaster;
  try {
    raycaster = exportRaycaster(volume, scene, progress);
  } catch (const util::Error& e) {
    rethrowFor(frameFile(request, 0), e);
  }
  return exportImages(*raycaster, volume, scene, request, patient, progress);
}

}  // namespace tessera::exporting
