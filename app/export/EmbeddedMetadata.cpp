// SPDX-License-Identifier: MIT
#include "app/export/EmbeddedMetadata.h"

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdio>
#include <memory>

#include "core/util/Error.h"
#include "core/util/Json.h"

#ifndef TESSERA_VERSION
#define TESSERA_VERSION "unknown"
#endif

namespace tessera::exporting {
namespace {

namespace fs = std::filesystem;
using util::Json;

constexpr const char* kSoftwareKey = "Software";
constexpr const char* kTiffSceneKey = "ImageDescription";
constexpr const char* kTiffExportKey = "DocumentName";

Json vec3(const glm::dvec3& v) {
  return Json(Json::Array{v.x, v.y, v.z});
}

void appendEscape(std::string& out, std::uint32_t unit) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "\\u%04x", unsigned(unit));
  out += hex;
}

// The code point of the UTF-8 sequence at s[i] and its length; U+FFFD and 1 for an invalid byte.
std::pair<std::uint32_t, std::size_t> decodeUtf8(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return std::uint32_t(static_cast<unsigned char>(s[k])); };
  const std::uint32_t b0 = byte(i);
  const std::size_t n = b0 >= 0xc2 && b0 < 0xe0   ? 2
                        : b0 >= 0xe0 && b0 < 0xf0 ? 3
                        : b0 >= 0xf0 && b0 < 0xf5 ? 4
                                                  : 0;
  if (n == 0 || i + n > s.size()) return {0xfffd, 1};
  std::uint32_t cp = b0 & (0x7fu >> n);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xc0) != 0x80) return {0xfffd, 1};
    cp = (cp << 6) | (byte(i + k) & 0x3f);
  }
  const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  if (overlong || cp > 0x10ffff || (cp >= 0xd800 && cp < 0xe000)) return {0xfffd, 1};
  return {cp, n};
}

// Opens an image for its header only; util::Error naming the file when it is no image.
std::unique_ptr<OIIO::ImageInput> openImage(const fs::path& image) {
  auto in = OIIO::ImageInput::open(image.string());
  if (!in) throw util::Error(image.string(), "", "cannot read the image: " + OIIO::geterror());
  return in;
}

struct EmbeddedTexts {
  std::string scene, exportInfo;
};

EmbeddedTexts readTexts(const fs::path& image) {
  const auto in = openImage(image);
  const OIIO::ImageSpec& spec = in->spec();
  EmbeddedTexts t;
  // get_string_attribute gives an OIIO::string_view into the spec: copied into std::string at once
  // (OIIO 2.4's string_view::rfind(s, 0) also misses a match at 0, so no searching on it either).
  const auto text = [&](const char* key) { return std::string(spec.get_string_attribute(key)); };
  if (std::string(in->format_name()) == "tiff") {
    if (!text(kSoftwareKey).starts_with("Tessera")) return {};
    t.scene = text(kTiffSceneKey);
    t.exportInfo = text(kTiffExportKey);
  } else {
    t.scene = text(kSceneKey);
    t.exportInfo = text(kExportKey);
  }
  in->close();
  return t;
}

std::string stringOr(const Json& obj, std::string_view key) {
  const Json* v = obj.find(key);
  return v && v->isString() ? v->asString() : std::string();
}
double numberOr(const Json& obj, std::string_view key, double fallback) {
  const Json* v = obj.find(key);
  return v && v->isNumber() ? v->asNumber() : fallback;
}
glm::dvec3 vec3Or(const Json& obj, std::string_view key) {
  const Json* v = obj.find(key);
  glm::dvec3 out(0.0);
  if (!v || !v->isArray() || v->asArray().size() != 3) return out;
  for (int a = 0; a < 3; ++a)
    if (v->asArray()[std::size_t(a)].isNumber()) out[a] = v->asArray()[std::size_t(a)].asNumber();
  return out;
}

}  // namespace

std::string softwareName() {
  return std::string("Tessera ") + TESSERA_VERSION;
}

std::string exportInfoJson(const ExportInfo& info) {
  Json root = Json::object();
  root.set("version", 1);
  Json volume = Json::object();
  volume.set("name", info.volumeName);
  volume.set("format", info.volumeFormat);
  volume.set("type", info.voxelType);
  volume.set("dims", vec3(glm::dvec3(info.dims)));
  volume.set("spacing", vec3(info.spacing));
  root.set("volume", std::move(volume));
  Json image = Json::object();
  image.set("width", info.width);
  image.set("height", info.height);
  image.set("multiplier", info.multiplier);
  root.set("image", std::move(image));
  if (info.frames > 0) {
    Json orbit = Json::object();
    orbit.set("frame", info.frame);
    orbit.set("frames", info.frames);
    orbit.set("degrees", info.degrees);
    root.set("orbit", std::move(orbit));
  }
  if (info.patient) {
    Json patient = Json::object();
    patient.set("name", info.patient->name);
    patient.set("id", info.patient->id);
    patient.set("birthDate", info.patient->birthDate);
    root.set("patient", std::move(patient));
  }
  return root.dump();
}

ExportInfo parseExportInfo(std::string_view json, const std::string& sourceName) {
  const Json root = Json::parse(json, sourceName);
  if (!root.isObject()) throw util::Error(sourceName, "", "expected a JSON object");
  ExportInfo info;
  if (const Json* v = root.find("volume"); v && v->isObject()) {
    info.volumeName = stringOr(*v, "name");
    info.volumeFormat = stringOr(*v, "format");
    info.voxelType = stringOr(*v, "type");
    info.dims = glm::ivec3(vec3Or(*v, "dims"));
    info.spacing = vec3Or(*v, "spacing");
  }
  if (const Json* v = root.find("image"); v && v->isObject()) {
    info.width = int(numberOr(*v, "width", 0));
    info.height = int(numberOr(*v, "height", 0));
    info.multiplier = int(numberOr(*v, "multiplier", 1));
  }
  if (const Json* v = root.find("orbit"); v && v->isObject()) {
    info.frame = int(numberOr(*v, "frame", 0));
    info.frames = int(numberOr(*v, "frames", 0));
    info.degrees = numberOr(*v, "degrees", 0.0);
  }
  if (const Json* v = root.find("patient"); v && v->isObject())
    info.patient = PatientIdentifiers{stringOr(*v, "name"), stringOr(*v, "id"), stringOr(*v, "birthDate")};
  return info;
}

std::string asciiJson(std::string_view json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size();) {
    if (static_cast<unsigned char>(json[i]) < 0x80) {
      out += json[i++];
      continue;
    }
    const auto [cp, n] = decodeUtf8(json, i);
    i += n;
    if (cp < 0x10000) {
      appendEscape(out, cp);
    } else {
      appendEscape(out, 0xd800 + ((cp - 0x10000) >> 10));
      appendEscape(out, 0xdc00 + ((cp - 0x10000) & 0x3ff));
    }
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> metadataAttributes(app::ImageFormat format,
                                                                    const std::string& sceneJson,
                                                                    const ExportInfo& info) {
  const bool tiff = format == app::ImageFormat::Tiff;
  return {{tiff ? kTiffSceneKey : kSceneKey, asciiJson(sceneJson)},
          {tiff ? kTiffExportKey : kExportKey, asciiJson(exportInfoJson(info))},
          {kSoftwareKey, softwareName()}};
}

std::optional<std::string> readEmbeddedScene(const fs::path& image) {
  std::string scene = readTexts(image).scene;
  if (scene.empty()) return std::nullopt;
  return scene;
}

std::optional<ExportInfo> readEmbeddedExportInfo(const fs::path& image) {
  const std::string text = readTexts(image).exportInfo;
  if (text.empty()) return std::nullopt;
  return parseExportInfo(text, image.string() + ": " + kExportKey);
}

}  // namespace tessera::exporting
