// SPDX-License-Identifier: MIT
#pragma once
// The optional text burned into an exported image, in its bottom-left corner: white on a black outline
// (TextOverlay.h), opaque also over a transparent background.
//
// Lines, top to bottom, each only when it has something to say:
//   the patient: name, "ID <id>", "born <date>"  - only with includePatientIdentifiers
//   the caller's text (window / transfer-function name, a remark), redacted by Privacy.h unless
//     identifiers are included
//   "Tessera <version>", the export date (YYYY-MM-DD HH:MM, local time), the scale: world units (mm
//     for medical volumes) per pixel - exact for a parallel view; for a perspective view the value at
//     the focal point's distance, marked "at focus"
// Text is ASCII (the font's); other characters show as '?'.
// Size: one font pixel is multiplier x max(1, round(base height / 256)) image pixels, so the text
// covers the same fraction of the image at every multiplier; the margin is 4 font pixels.
#include <string>
#include <vector>

#include "app/export/Privacy.h"
#include "core/render/Image.h"
#include "core/render/RenderSettings.h"

namespace tessera::exporting {

struct AnnotationOptions {
  bool enabled = false;
  std::string text;   // the caller's line, e.g. "CT bone (W 2000 / L 500)"
  bool date = true;   // the export date and time
  bool scale = true;  // mm per pixel
};

// World units per pixel of a view at its focal point (parallel: everywhere).
double worldUnitsPerPixel(const render::View& view);

// The lines to draw. `now` is the date text to show ("" to leave it out).
std::vector<std::string> annotationLines(const AnnotationOptions& options, const render::View& exportedView,
                                         const PatientIdentifiers* ids, bool includePatientIdentifiers,
                                         const std::string& now);

// Font pixel size in image pixels for a base (on-screen) view height and the multiplier.
int annotationScale(int baseHeight, int multiplier);

// Draws the lines into the bottom-left corner.
void burnAnnotation(render::Image& image, const std::vector<std::string>& lines, int scale);

// The local date and time as YYYY-MM-DD HH:MM.
std::string currentDateText();

}  // namespace tessera::exporting
