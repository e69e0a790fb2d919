// SPDX-License-Identifier: MIT
#pragma once
// The optional text burned into an exported image, in its bottom-left corner: white, anti-aliased, on a
// black halo (TextOverlay.h), so it reads over any picture and over a transparent background.
//
// Lines, top to bottom, each only when it has something to say:
//   the patient: name, "ID <id>", "born <date>"  - only with includePatientIdentifiers
//   the caller's text (window / transfer-function name, a remark), redacted by Privacy.h unless
//     identifiers are included
//   "Tessera <version>", the export date (YYYY-MM-DD HH:MM, local time), the scale: world units (mm
//     for medical volumes) per pixel - exact for a parallel view; for a perspective view the value at
//     the focal point's distance, marked "at focus"
// Text is UTF-8, drawn with the typeface as written (accented names included).
// Size: the text scale is multiplier x max(1, round(base height / 256)); the typeface is 10 pixels per
// unit of scale (annotationFontSize) and the margin 4, so the text covers the same fraction of the
// image at every multiplier - a 4x export has text four times as large, as sharp as the 1x one.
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

// The text scale for a base (on-screen) view height and the multiplier.
int annotationScale(int baseHeight, int multiplier);

// The typeface's pixel size and the margin at a text scale.
int annotationFontSize(int scale);
int annotationMargin(int scale);

// Draws the lines into the bottom-left corner.
void burnAnnotation(render::Image& image, const std::vector<std::string>& lines, int scale);

// The local date and time as YYYY-MM-DD HH:MM.
std::string currentDateText();

}  // namespace tessera::exporting
