// SPDX-License-Identifier: MIT
#include "app/export/Annotation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "app/export/EmbeddedMetadata.h"
#include "app/image/TextOverlay.h"

namespace tessera::exporting {
namespace {

constexpr int kMarginPerScale = 4, kFontPixelsPerScale = 10;

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) {
    if (p.empty()) continue;
    if (!out.empty()) out += "   ";
    out += p;
  }
  return out;
}

std::string scaleText(const render::View& view) {
  char text[64];
  const double perPixel = worldUnitsPerPixel(view);
  std::snprintf(text, sizeof text, perPixel >= 0.1 ? "%.2f mm/px%s" : "%.4f mm/px%s", perPixel,
                view.camera.parallel ? "" : " at focus");
  return text;
}

}  // namespace

double worldUnitsPerPixel(const render::View& view) {
  const render::Camera& c = view.camera;
  const double halfHeight =
      c.parallel ? c.parallelScale
                 : glm::length(c.focalPoint - c.position) * std::tan(glm::radians(c.viewAngle) * 0.5);
  return 2.0 * halfHeight / double(view.height);
}

std::vector<std::string> annotationLines(const AnnotationOptions& options, const render::View& exportedView,
                                         const PatientIdentifiers* ids, bool includePatientIdentifiers,
                                         const std::string& now) {
  std::vector<std::string> lines;
  if (!options.enabled) return lines;
  if (includePatientIdentifiers && ids) {
    const std::string patient = joined({ids->name, ids->id.empty() ? "" : "ID " + ids->id,
                                        ids->birthDate.empty() ? "" : "born " + ids->birthDate});
    if (!patient.empty()) lines.push_back(patient);
  }
  if (!options.text.empty())
    lines.push_back(includePatientIdentifiers ? options.text : redactIdentifiers(options.text, ids));
  lines.push_back(
      joined({softwareName(), options.date ? now : "", options.scale ? scaleText(exportedView) : ""}));
  return lines;
}

int annotationScale(int baseHeight, int multiplier) {
  return multiplier * std::max(1, int(std::lround(double(baseHeight) / 256.0)));
}

int annotationFontSize(int scale) {
  return kFontPixelsPerScale * scale;
}

int annotationMargin(int scale) {
  return kMarginPerScale * scale;
}

void burnAnnotation(render::Image& image, const std::vector<std::string>& lines, int scale) {
  if (lines.empty()) return;
  app::TextStyle style;
  style.size = annotationFontSize(scale);
  const app::TextExtent extent = app::measureText(lines, style.size);
  const int margin = annotationMargin(scale);
  app::drawText(image, margin, image.height - margin - extent.height, lines, style);
}

std::string currentDateText() {
  const std::time_t t = std::time(nullptr);
  std::tm local{};
  localtime_r(&t, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M", &local);
  return text;
}

}  // namespace tessera::exporting
