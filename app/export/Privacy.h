// SPDX-License-Identifier: MIT
#pragma once
// The privacy rule of exported images: patient identifiers (name, ID, birth date) never appear in an
// exported image or its metadata unless the caller asks for them (ExportRequest::
// includePatientIdentifiers). This file holds what enforces the rule on text that might carry them.
//
// What an export may embed about the volume is cut to its file or folder name (never the folders above
// it, which often carry a patient's name or ID: /pacs/DOE_JANE/...) and its format. The DICOM series
// UID is dropped (UIDs can lead back to a patient). Any identifier the caller knows is also redacted
// where it appears inside the kept name or the annotation text: case-insensitive, every name component
// of two or more characters (DICOM's '^'-separated family / given / middle / prefix / suffix, or
// space-separated), the ID when it has two or more characters, the birth date as given and as
// YYYYMMDD / YYYY-MM-DD. A name that looks like a DICOM UID (digits and dots, three dots or more) is
// redacted as a whole. The redaction mark is "***".
#include <string>
#include <string_view>

#include "core/io/Scene.h"

namespace tessera::exporting {

// What the caller knows about the patient (from the loader's DICOM metadata); empty fields are unknown.
struct PatientIdentifiers {
  std::string name;       // DICOM Person Name, e.g. "Doe^Jane"
  std::string id;         // Patient ID
  std::string birthDate;  // as the file gives it, e.g. "19700101"
  bool empty() const { return name.empty() && id.empty() && birthDate.empty(); }
};

inline constexpr std::string_view kRedacted = "***";

// The text with every occurrence of the identifiers replaced by kRedacted (nothing to do without ids).
std::string redactIdentifiers(std::string_view text, const PatientIdentifiers* ids);

// The volume's file or folder name as an export may show it: the last path component, redacted, with
// a UID-like name replaced as a whole.
std::string embeddableVolumeName(const std::filesystem::path& volumePath, const PatientIdentifiers* ids);

// The scene as an export embeds it: volume.path cut to embeddableVolumeName (a relative path, so a
// restore looks for it beside the image), volume.series cleared; fixtures stay as they are. Everything
// else is numbers and fixed words, which carry no identifiers.
io::Scene embeddableScene(const io::Scene& scene, const PatientIdentifiers* ids);

}  // namespace tessera::exporting
