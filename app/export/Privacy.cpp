// SPDX-License-Identifier: MIT
#include "app/export/Privacy.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace tessera::exporting {
namespace {

namespace fs = std::filesystem;

char lowerChar(char c) {
  return char(std::tolower(static_cast<unsigned char>(c)));
}

// The strings to redact: name components, the ID, the birth date in its spellings; longest first so
// that a longer token is replaced before a shorter one inside it.
std::vector<std::string> tokens(const PatientIdentifiers& ids) {
  std::vector<std::string> out;
  const auto add = [&](std::string t) {
    if (t.size() >= 2 && std::find(out.begin(), out.end(), t) == out.end()) out.push_back(std::move(t));
  };
  std::string part;
  for (const char c : ids.name + "^") {
    if (c == '^' || c == ' ' || c == ',' || c == '=') {
      add(part);
      part.clear();
    } else {
      part += c;
    }
  }
  add(ids.id);
  add(ids.birthDate);
  std::string digits;
  for (const char c : ids.birthDate)
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  if (digits.size() == 8) {
    add(digits);
    add(digits.substr(0, 4) + "-" + digits.substr(4, 2) + "-" + digits.substr(6, 2));
  }
  std::sort(out.begin(), out.end(),
            [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  return out;
}

bool matchesAt(const std::string& text, std::size_t at, const std::string& token) {
  if (at + token.size() > text.size()) return false;
  for (std::size_t i = 0; i < token.size(); ++i)
    if (lowerChar(text[at + i]) != lowerChar(token[i])) return false;
  return true;
}

bool looksLikeUid(std::string_view name) {
  std::size_t dots = 0, digits = 0;
  for (const char c : name) {
    if (c == '.')
      ++dots;
    else if (std::isdigit(static_cast<unsigned char>(c)))
      ++digits;
    else
      return false;
  }
  return dots >= 3 && digits >= 4;
}

}  // namespace

std::string redactIdentifiers(std::string_view input, const PatientIdentifiers* ids) {
  std::string text(input);
  if (!ids || ids->empty()) return text;
  for (const std::string& token : tokens(*ids)) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
      if (matchesAt(text, i, token)) {
        out += kRedacted;
        i += token.size();
      } else {
        out += text[i++];
      }
    }
    text = std::move(out);
  }
  return text;
}

std::string embeddableVolumeName(const fs::path& volumePath, const PatientIdentifiers* ids) {
  fs::path p = volumePath.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // a folder given as "/a/b/"
  const std::string name = p.filename().string();
  // A DICOM file's name is often its SOP Instance UID, and with an extension: 1.2.840....1.dcm.
  if (looksLikeUid(name)) return std::string(kRedacted);
  if (looksLikeUid(p.stem().string())) return std::string(kRedacted) + p.extension().string();
  return redactIdentifiers(name, ids);
}

io::Scene embeddableScene(const io::Scene& scene, const PatientIdentifiers* ids) {
  io::Scene out = scene;
  if (out.volume.format == io::VolumeFormat::Fixture) return out;
  out.volume.path = embeddableVolumeName(scene.volume.path, ids);
  out.volume.series.clear();
  return out;
}

}  // namespace tessera::exporting
