// SPDX-License-Identifier: MIT
#pragma once
// What an exported image carries besides its pixels, and how to read it back.
//
// Two Tessera texts, both JSON, both ASCII (any non-ASCII character is escaped as \uXXXX, so PNG's
// Latin-1 tEXt and TIFF's 7-bit ASCII tags hold them unchanged), plus the software name:
//   tessera:scene   io::writeScene of the scene the image was rendered from: the export's explicit
//                   camera (a fitted camera is written as the camera it gave), the exported image size,
//                   engine subsample 1, the volume reference cut by Privacy.h's embeddableScene.
//   tessera:export  ExportInfo: the volume's name, format, voxel type, dims and spacing; the image size
//                   and multiplier; for an orbit the frame, frame count and angle; the patient's
//                   identifiers only when the caller asked for them (includePatientIdentifiers).
//   Software        "Tessera <version>".
// Where OpenImageIO 2.4 puts them (verified by reading back, tests/app/export/EmbeddedMetadataTest.cpp):
//   PNG   tEXt chunks (uncompressed) keyed "tessera:scene", "tessera:export", "Software".
//   EXR   string header attributes of the same names.
//   TIFF  OpenImageIO's TIFF writer keeps only attributes it has a tag for and drops "tessera:*", so:
//         ImageDescription (tag 270) = the scene, DocumentName (tag 269) = the export info, Software
//         (tag 305). A TIFF counts as Tessera's when its Software starts with "Tessera".
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "app/export/Privacy.h"
#include "app/image/ImageWriter.h"

namespace tessera::exporting {

inline constexpr const char* kSceneKey = "tessera:scene";
inline constexpr const char* kExportKey = "tessera:export";

struct ExportInfo {
  std::string volumeName;    // embeddableVolumeName, or the fixture's name
  std::string volumeFormat;  // io::VolumeSource::format
  std::string voxelType;     // "int16", ...
  glm::ivec3 dims{0};
  glm::dvec3 spacing{0.0};
  int width = 0, height = 0;  // the exported image
  int multiplier = 1;
  int frame = 0, frames = 0;                  // orbit frame and count; frames 0 = a single image
  double degrees = 0.0;                       // orbit angle of this frame
  std::optional<PatientIdentifiers> patient;  // only when the caller asked for it
};

// "Tessera <version>"
std::string softwareName();

std::string exportInfoJson(const ExportInfo& info);
// Reads what it knows and ignores the rest (newer writers may add keys); util::Error on malformed JSON.
ExportInfo parseExportInfo(std::string_view json, const std::string& sourceName);

// JSON text with every non-ASCII character escaped (\uXXXX, surrogate pairs above U+FFFF; an invalid
// UTF-8 byte becomes U+FFFD). Only strings hold such characters, so the JSON stays equivalent.
std::string asciiJson(std::string_view json);

// The OpenImageIO attributes (name, text) for the image format.
std::vector<std::pair<std::string, std::string>> metadataAttributes(app::ImageFormat format,
                                                                    const std::string& sceneJson,
                                                                    const ExportInfo& info);

// The embedded texts of an image file written by Tessera: nullopt when the file has none (or is not
// Tessera's); util::Error naming the file when it cannot be read as an image.
std::optional<std::string> readEmbeddedScene(const std::filesystem::path& image);
std::optional<ExportInfo> readEmbeddedExportInfo(const std::filesystem::path& image);

}  // namespace tessera::exporting
