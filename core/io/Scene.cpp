// SPDX-License-Identifier: MIT
#include "core/io/Scene.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <system_error>
#include <utility>
#include <vector>

#include "core/io/NrrdVolumeIO.h"
#include "core/io/RawVolumeIO.h"
#include "core/render/CameraFit.h"
#include "core/util/Error.h"
#include "core/util/Json.h"

namespace tessera::io {
namespace {

using util::Json;
namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxSceneBytes = 16u << 20;
constexpr long long kMaxExactInteger = 1LL << 53;

// The words a key may take.
using Words = std::vector<std::string_view>;

const std::initializer_list<std::string_view> kFixtureNames = {"sphere", "ramp", "marschner-lobb",
                                                               "single-voxel", "constant"};
const std::initializer_list<std::string_view> kViewNames = {"anterior", "posterior", "left",
                                                            "right",    "superior",  "inferior"};
const std::initializer_list<std::string_view> kVoxelTypes = {"uint8", "int16", "uint16", "float32"};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions), case-insensitive:
// "veiwAngle" is one edit from "viewAngle".
std::size_t editDistance(std::string_view a0, std::string_view b0) {
  const std::string a = lower(a0), b = lower(b0);
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

// " (did you mean 'x'?)" when a known word is close to the given one, else "".
std::string suggestion(std::string_view given, const Words& known) {
  if (given.size() > 64) return "";
  std::string_view best;
  std::size_t bestDistance = SIZE_MAX;
  for (const std::string_view k : known) {
    const std::size_t d = editDistance(given, k);
    if (d < bestDistance) {
      bestDistance = d;
      best = k;
    }
  }
  const std::size_t allowed = given.size() >= 5 ? 2 : 1;
  if (bestDistance <= allowed) return " (did you mean '" + std::string(best) + "'?)";
  return "";
}

std::string listOf(const Words& words) {
  std::string out;
  std::size_t i = 0;
  for (const std::string_view w : words) {
    if (i > 0) out += (i + 1 == words.size()) ? " or " : ", ";
    out += '\'';
    out += w;
    out += '\'';
    ++i;
  }
  return out;
}

bool contains(const Words& words, std::string_view w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

std::string describeValue(const Json& v) {
  std::string out(Json::describe(v.type()));
  if (v.isNumber()) out += " (" + Json::formatNumber(v.asNumber()) + ")";
  if (v.isString() && v.asString().size() <= 40) out += " ('" + v.asString() + "')";
  return out;
}

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}
std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// Typed access to the scene's JSON with the file name and JSON path in every error.
class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw util::Error(source_, path, reason);
  }

  void requireObject(const Json& v, const std::string& path) const {
    if (!v.isObject()) fail(path, "expected an object, found " + describeValue(v));
  }

  void checkKeys(const Json& obj, const std::string& path,
                 const Words& known) const {
    requireObject(obj, path);
    for (const auto& [key, value] : obj.asObject())
      if (!contains(known, key)) fail(join(path, key), "unknown key" + suggestion(key, known));
  }

  double number(const Json& v, const std::string& path) const {
    if (!v.isNumber()) fail(path, "expected a number, found " + describeValue(v));
    return v.asNumber();
  }

  long long integer(const Json& v, const std::string& path, long long lo, long long hi) const {
    const double d = number(v, path);
    if (std::floor(d) != d) fail(path, "expected an integer, found " + Json::formatNumber(d));
    if (d < double(lo) || d > double(hi))
      fail(path, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                     Json::formatNumber(d));
    return static_cast<long long>(d);
  }

  int intValue(const Json& v, const std::string& path) const {
    return int(integer(v, path, INT_MIN, INT_MAX));
  }

  bool boolean(const Json& v, const std::string& path) const {
    if (!v.isBool()) fail(path, "expected true or false, found " + describeValue(v));
    return v.asBool();
  }

  const std::string& string(const Json& v, const std::string& path) const {
    if (!v.isString()) fail(path, "expected a string, found " + describeValue(v));
    return v.asString();
  }

  // A string that must be one of `allowed`.
  const std::string& word(const Json& v, const std::string& path,
                          const Words& allowed) const {
    const std::string& s = string(v, path);
    if (!contains(allowed, s))
      fail(path, "expected " + listOf(allowed) + ", found '" + s + "'" + suggestion(s, allowed));
    return s;
  }

  // An array of exactly n numbers; shape names the elements for the message, e.g. "[x, y, z]".
  std::vector<double> numbers(const Json& v, const std::string& path, std::size_t n,
                              const char* shape) const {
    const std::string expected = "expected an array of " + std::to_string(n) + " numbers " + shape;
    if (!v.isArray()) fail(path, expected + ", found " + describeValue(v));
    const Json::Array& items = v.asArray();
    if (items.size() != n)
      fail(path, expected + ", found " + std::to_string(items.size()) +
                     (items.size() == 1 ? " element" : " elements"));
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(number(items[i], indexed(path, i)));
    return out;
  }

  glm::dvec3 vec3(const Json& v, const std::string& path) const {
    const auto n = numbers(v, path, 3, "[x, y, z]");
    return {n[0], n[1], n[2]};
  }

  glm::ivec3 ivec3(const Json& v, const std::string& path) const {
    numbers(v, path, 3, "[x, y, z]");
    const Json::Array& items = v.asArray();
    glm::ivec3 out;
    for (int a = 0; a < 3; ++a) out[a] = intValue(items[std::size_t(a)], indexed(path, std::size_t(a)));
    return out;
  }

  const std::string& source() const { return source_; }

 private:
  const std::string& source_;
};

// Calls f(value, path) for an optional member.
template <typename F>
void optional(const Json& obj, const std::string& path, std::string_view key, F&& f) {
  if (const Json* v = obj.find(key)) f(*v, join(path, key));
}

const Json& required(const Reader& r, const Json& obj, const std::string& path, std::string_view key) {
  const Json* v = obj.find(key);
  if (!v) r.fail(join(path, key), "missing required key");
  return *v;
}

void requirePositive(const Reader& r, const glm::dvec3& v, const std::string& path) {
  for (int a = 0; a < 3; ++a)
    if (!(v[a] > 0.0))
      r.fail(indexed(path, std::size_t(a)), "must be positive, got " + Json::formatNumber(v[a]));
}

volume::VoxelType voxelType(const Reader& r, const Json& v, const std::string& path) {
  return *volume::voxelTypeFromName(r.word(v, path, kVoxelTypes));
}

void parseFixture(const Reader& r, const Json& v, VolumeSource& out) {
  const std::string path = "volume";
  for (const std::string_view key : {"format", "endian", "offset"})
    if (v.find(key))
      r.fail(join(path, key), "only for volumes read from a file (\"path\"), not for fixtures");
  out.format = VolumeFormat::Fixture;
  volume::FixtureSpec& f = out.fixture;
  f.name = r.word(*v.find("fixture"), "volume.fixture", kFixtureNames);
  optional(v, path, "dims", [&](const Json& x, const std::string& p) { f.dims = r.ivec3(x, p); });
  optional(v, path, "type", [&](const Json& x, const std::string& p) { f.type = voxelType(r, x, p); });
  optional(v, path, "spacing", [&](const Json& x, const std::string& p) { f.spacing = r.vec3(x, p); });
  optional(v, path, "origin", [&](const Json& x, const std::string& p) { f.origin = r.vec3(x, p); });
  optional(v, path, "params", [&](const Json& x, const std::string& p) {
    r.requireObject(x, p);
    for (const auto& [key, value] : x.asObject()) f.params[key] = r.number(value, join(p, key));
  });
  checkedVoxelCount(f.dims, r.source(), "volume.dims");
  requirePositive(r, f.spacing, "volume.spacing");
  // The fixture's own checks (parameter names and values) on a tiny copy, so that a bad parameter is
  // reported now, with the scene's name, rather than at load time.
  volume::FixtureSpec probe = f;
  probe.dims = glm::ivec3(2);
  try {
    volume::makeFixture(probe);
  } catch (const util::Error& e) {
    r.fail(e.where() == "name" ? "volume.fixture" : join(path, e.where()), e.reason());
  }
}

// The file formats of a scene's volume; core reads nrrd (raw encoding) and raw itself, the others
// need the application's loaders (loadSceneVolume's reader).
// The formats a file volume may name (VolumeFormat.h's registry, fixtures aside).
const Words& fileFormatWords() {
  static const Words words = [] {
    Words w;
    for (const VolumeFormatInfo& f : volumeFormats())
      if (f.format != VolumeFormat::Fixture) w.push_back(f.name);
    return w;
  }();
  return words;
}
// Raw voxel types: the engine's four and those the application's raw reader converts.
const std::initializer_list<std::string_view> kRawTypes = {"uint8", "int8",  "uint16",  "int16",
                                                 "uint32", "int32", "float32", "float64"};

void parseFile(const Reader& r, const Json& v, const fs::path& baseDir, VolumeSource& out) {
  const std::string path = "volume";
  if (v.find("params"))
    r.fail("volume.params", "only for fixtures (\"fixture\"), not for volumes read from a file");
  const std::string& name = r.string(*v.find("path"), "volume.path");
  if (name.empty()) r.fail("volume.path", "must not be empty");

  std::error_code ec;
  fs::path file(name);
  if (file.is_relative()) file = baseDir / file;
  fs::path absolute = fs::absolute(file, ec);
  if (ec) r.fail("volume.path", "cannot make '" + file.string() + "' absolute: " + ec.message());
  absolute = absolute.lexically_normal();
  const auto status = fs::status(absolute, ec);
  if (!fs::exists(status)) r.fail("volume.path", "file not found: " + absolute.string());

  if (const Json* f = v.find("format")) {
    out.format = *formatNamed(r.word(*f, "volume.format", fileFormatWords()));
  } else {
    const std::optional<VolumeFormat> detected = detectFormat(absolute);
    if (!detected) {
      std::string words;
      for (std::size_t i = 0; i < fileFormatWords().size(); ++i)
        words += std::string(i == 0 ? "" : i + 1 == fileFormatWords().size() ? " or " : ", ") + "\"" +
                 std::string(fileFormatWords()[i]) + "\"";
      r.fail("volume.format", "missing, and neither the name nor the first bytes of '" + name +
                                  "' tell the format (add \"format\": " + words + ")");
    }
    out.format = *detected;
  }
  // A DICOM series and an image stack may be folders; everything else is one file.
  const bool folderAllowed = formatInfo(out.format).folder;
  if (!fs::is_regular_file(status) && !(folderAllowed && fs::is_directory(status)))
    r.fail("volume.path", std::string(folderAllowed ? "not a file or folder: " : "not a regular file: ") +
                              absolute.string());
  out.path = absolute;

  // The keys each format takes; the others are errors naming the format that does take them.
  const auto only = [&](std::string_view key, std::string_view formats) {
    if (v.find(key))
      r.fail(join(path, key), "only for " + std::string(formats) + "; not for \"" + std::string(formatName(out.format)) + "\"");
  };
  if (out.format != VolumeFormat::Raw)
    for (const std::string_view key : {"dims", "type", "endian", "offset", "origin"})
      only(key, "raw volumes (\"format\": \"raw\"); a header or the files give it");
  if (out.format != VolumeFormat::Raw && out.format != VolumeFormat::Stack)
    only("spacing", "raw volumes and image stacks; a header or the files give it");
  if (out.format != VolumeFormat::Dicom) only("series", "DICOM (\"format\": \"dicom\")");

  if (out.format == VolumeFormat::Raw) {
    out.dims = r.ivec3(required(r, v, path, "dims"), "volume.dims");
    checkedVoxelCount(out.dims, r.source(), "volume.dims");
    optional(v, path, "type", [&](const Json& x, const std::string& p) {
      out.rawType = r.word(x, p, kRawTypes);
      if (const auto t = volume::voxelTypeFromName(out.rawType)) out.type = *t;
    });
    optional(v, path, "endian", [&](const Json& x, const std::string& p) {
      out.bigEndian = r.word(x, p, {"little", "big"}) == "big";
    });
    optional(v, path, "offset", [&](const Json& x, const std::string& p) {
      out.headerOffset = std::uint64_t(r.integer(x, p, 0, kMaxExactInteger));
    });
    optional(v, path, "origin", [&](const Json& x, const std::string& p) { out.origin = r.vec3(x, p); });
  }
  if (out.format == VolumeFormat::Raw || out.format == VolumeFormat::Stack) {
    if (out.format == VolumeFormat::Stack) required(r, v, path, "spacing");
    optional(v, path, "spacing", [&](const Json& x, const std::string& p) { out.spacing = r.vec3(x, p); });
    requirePositive(r, out.spacing, "volume.spacing");
  }
  optional(v, path, "series", [&](const Json& x, const std::string& p) { out.series = r.string(x, p); });
}

void parseVolume(const Reader& r, const Json& v, const fs::path& baseDir, VolumeSource& out) {
  r.checkKeys(
      v, "volume",
      {"path", "format", "dims", "type", "endian", "offset", "spacing", "origin", "series", "fixture", "params"});
  const bool hasFixture = v.find("fixture") != nullptr, hasPath = v.find("path") != nullptr;
  if (hasFixture && hasPath) r.fail("volume", "give either \"path\" (a file) or \"fixture\", not both");
  if (!hasFixture && !hasPath)
    r.fail("volume", "missing required key \"path\" (a volume file) or \"fixture\" (a procedural volume)");
  if (hasFixture)
    parseFixture(r, v, out);
  else
    parseFile(r, v, baseDir, out);
}

template <typename Point, typename Make>
std::vector<Point> parsePoints(const Reader& r, const Json& v, const std::string& path, std::size_t n,
                               const char* shape, Make make) {
  if (!v.isArray())
    r.fail(path, "expected an array of points " + std::string(shape) + ", found " + describeValue(v));
  std::vector<Point> out;
  const Json::Array& items = v.asArray();
  for (std::size_t i = 0; i < items.size(); ++i)
    out.push_back(make(r.numbers(items[i], indexed(path, i), n, shape)));
  return out;
}

void parseTransfer(const Reader& r, const Json& v, transfer::TransferFunction& tf) {
  const std::string path = "transfer";
  r.checkKeys(v, path, {"color", "opacity", "gradientOpacity"});
  optional(v, path, "color", [&](const Json& x, const std::string& p) {
    tf.color =
        parsePoints<transfer::ColorPoint>(r, x, p, 4, "[x, r, g, b]", [](const std::vector<double>& n) {
          return transfer::ColorPoint{n[0], {n[1], n[2], n[3]}};
        });
  });
  optional(v, path, "opacity", [&](const Json& x, const std::string& p) {
    tf.opacity =
        parsePoints<transfer::OpacityPoint>(r, x, p, 2, "[x, alpha]", [](const std::vector<double>& n) {
          return transfer::OpacityPoint{n[0], n[1]};
        });
  });
  optional(v, path, "gradientOpacity", [&](const Json& x, const std::string& p) {
    tf.gradientOpacity = parsePoints<transfer::OpacityPoint>(r, x, p, 2, "[gradient, alpha]",
                                                             [](const std::vector<double>& n) {
                                                               return transfer::OpacityPoint{n[0], n[1]};
                                                             });
  });
}

void parseShading(const Reader& r, const Json& v, render::Shading& s) {
  const std::string path = "shading";
  r.checkKeys(v, path, {"enabled", "ambient", "diffuse", "specular", "power"});
  optional(v, path, "enabled", [&](const Json& x, const std::string& p) { s.enabled = r.boolean(x, p); });
  optional(v, path, "ambient", [&](const Json& x, const std::string& p) { s.ambient = r.number(x, p); });
  optional(v, path, "diffuse", [&](const Json& x, const std::string& p) { s.diffuse = r.number(x, p); });
  optional(v, path, "specular", [&](const Json& x, const std::string& p) { s.specular = r.number(x, p); });
  optional(v, path, "power", [&](const Json& x, const std::string& p) { s.specularPower = r.number(x, p); });
}

// "lighting": {"lights": [...], "ambient": [r, g, b], "twoSided": bool} (render::Lighting).
void parseLighting(const Reader& r, const Json& v, render::Lighting& lighting) {
  const std::string path = "lighting";
  r.checkKeys(v, path, {"lights", "ambient", "twoSided"});
  optional(v, path, "ambient", [&](const Json& x, const std::string& p) { lighting.ambient = r.vec3(x, p); });
  optional(v, path, "twoSided", [&](const Json& x, const std::string& p) { lighting.twoSided = r.boolean(x, p); });
  optional(v, path, "lights", [&](const Json& x, const std::string& p) {
    if (!x.isArray()) r.fail(p, "expected an array of lights (objects with a \"type\")");
    lighting.lights.clear();
    for (std::size_t i = 0; i < x.asArray().size(); ++i) {
      const Json& entry = x.asArray()[i];
      const std::string q = p + "[" + std::to_string(i) + "]";
      if (!entry.isObject()) r.fail(q, "expected an object with a \"type\", found " + describeValue(entry));
      render::Light light;
      const std::string& type = r.word(required(r, entry, q, "type"), join(q, "type"),
                                       {render::kLightKindNames[0], render::kLightKindNames[1], render::kLightKindNames[2]});
      light.kind = render::LightKind(std::find(std::begin(render::kLightKindNames), std::end(render::kLightKindNames), type) -
                                     std::begin(render::kLightKindNames));
      switch (light.kind) {
        case render::LightKind::Headlight:
          r.checkKeys(entry, q, {"type", "color", "diffuseColor", "specularColor", "intensity"});
          break;
        case render::LightKind::Directional:
          r.checkKeys(entry, q, {"type", "direction", "color", "diffuseColor", "specularColor", "intensity"});
          light.direction = r.vec3(required(r, entry, q, "direction"), join(q, "direction"));
          break;
        case render::LightKind::Positional:
          r.checkKeys(entry, q,
                      {"type", "position", "direction", "coneAngle", "exponent", "attenuation", "color", "diffuseColor",
                       "specularColor", "intensity"});
          light.position = r.vec3(required(r, entry, q, "position"), join(q, "position"));
          optional(entry, q, "coneAngle", [&](const Json& y, const std::string& t) { light.coneAngle = r.number(y, t); });
          optional(entry, q, "exponent", [&](const Json& y, const std::string& t) { light.exponent = r.number(y, t); });
          optional(entry, q, "attenuation",
                   [&](const Json& y, const std::string& t) { light.attenuation = r.vec3(y, t); });
          if (light.coneAngle < 90.0 && !entry.find("direction"))
            r.fail(join(q, "direction"), "a spot light (coneAngle below 90) needs the direction it points in");
          optional(entry, q, "direction", [&](const Json& y, const std::string& t) { light.direction = r.vec3(y, t); });
          break;
      }
      optional(entry, q, "color", [&](const Json& y, const std::string& t) { light.diffuse = light.specular = r.vec3(y, t); });
      optional(entry, q, "diffuseColor", [&](const Json& y, const std::string& t) { light.diffuse = r.vec3(y, t); });
      optional(entry, q, "specularColor", [&](const Json& y, const std::string& t) { light.specular = r.vec3(y, t); });
      optional(entry, q, "intensity", [&](const Json& y, const std::string& t) {
        const double intensity = r.number(y, t);
        if (!(intensity >= 0.0)) r.fail(t, "must not be negative");
        light.diffuse *= intensity;
        light.specular *= intensity;
      });
      lighting.lights.push_back(light);
    }
  });
}

void parseCamera(const Reader& r, const Json& v, Scene& scene) {
  const std::string path = "camera";
  r.checkKeys(v, path,
              {"position", "focalPoint", "viewUp", "viewAngle", "parallelScale", "parallel", "windowCenter", "fit",
               "zoom", "azimuth", "elevation"});
  if (v.find("fit")) {
    for (const std::string_view key : {"position", "focalPoint", "viewUp", "parallelScale", "windowCenter"})
      if (v.find(key))
        r.fail(join(path, key), "cannot be combined with \"fit\" (a camera is either explicit or fitted)");
    CameraFit fit;
    fit.view = r.word(*v.find("fit"), "camera.fit", kViewNames);
    optional(v, path, "zoom", [&](const Json& x, const std::string& p) { fit.zoom = r.number(x, p); });
    optional(v, path, "azimuth", [&](const Json& x, const std::string& p) { fit.azimuth = r.number(x, p); });
    optional(v, path, "elevation",
             [&](const Json& x, const std::string& p) { fit.elevation = r.number(x, p); });
    optional(v, path, "parallel",
             [&](const Json& x, const std::string& p) { fit.parallel = r.boolean(x, p); });
    optional(v, path, "viewAngle",
             [&](const Json& x, const std::string& p) { fit.viewAngle = r.number(x, p); });
    // fitCamera's own parameter checks, on a unit geometry: the real one is known only at load time.
    try {
      render::fitCamera(volume::Geometry{}, fit.view, fit.zoom, fit.azimuth, fit.elevation, fit.parallel,
                        fit.viewAngle);
    } catch (const util::Error& e) {
      r.fail(e.where() == "view" ? "camera.fit" : join(path, e.where()), e.reason());
    }
    scene.cameraFit = fit;
    return;
  }
  for (const std::string_view key : {"zoom", "azimuth", "elevation"})
    if (v.find(key)) r.fail(join(path, key), "only allowed together with \"fit\" (the fitted camera form)");
  render::Camera& c = scene.view.camera;
  optional(v, path, "position", [&](const Json& x, const std::string& p) { c.position = r.vec3(x, p); });
  optional(v, path, "focalPoint", [&](const Json& x, const std::string& p) { c.focalPoint = r.vec3(x, p); });
  optional(v, path, "viewUp", [&](const Json& x, const std::string& p) { c.viewUp = r.vec3(x, p); });
  optional(v, path, "viewAngle", [&](const Json& x, const std::string& p) { c.viewAngle = r.number(x, p); });
  optional(v, path, "parallelScale",
           [&](const Json& x, const std::string& p) { c.parallelScale = r.number(x, p); });
  optional(v, path, "parallel", [&](const Json& x, const std::string& p) { c.parallel = r.boolean(x, p); });
  optional(v, path, "windowCenter", [&](const Json& x, const std::string& p) {
    const auto n = r.numbers(x, p, 2, "[x, y]");
    c.windowCenter = {n[0], n[1]};
  });
  scene.cameraFit.reset();
}

void parseEngine(const Reader& r, const Json& v, render::EngineOptions& e) {
  const std::string path = "engine";
  r.checkKeys(v, path,
              {"brickSize", "entryPoints", "cellCache", "brickSkipping", "gradientCache", "earlyTermination",
               "threads", "subsample", "isa"});
  optional(v, path, "brickSize",
           [&](const Json& x, const std::string& p) { e.brickSize = r.intValue(x, p); });
  optional(v, path, "entryPoints",
           [&](const Json& x, const std::string& p) { e.entryPoints = r.boolean(x, p); });
  optional(v, path, "cellCache", [&](const Json& x, const std::string& p) { e.cellCache = r.boolean(x, p); });
  optional(v, path, "brickSkipping",
           [&](const Json& x, const std::string& p) { e.brickSkipping = r.boolean(x, p); });
  optional(v, path, "gradientCache",
           [&](const Json& x, const std::string& p) { e.gradientCache = r.boolean(x, p); });
  optional(v, path, "earlyTermination",
           [&](const Json& x, const std::string& p) { e.earlyTermination = r.boolean(x, p); });
  optional(v, path, "threads", [&](const Json& x, const std::string& p) { e.threads = r.intValue(x, p); });
  optional(v, path, "subsample",
           [&](const Json& x, const std::string& p) { e.subsample = r.intValue(x, p); });
  optional(v, path, "isa", [&](const Json& x, const std::string& p) {
    e.isa = render::parseIsa(r.word(x, p, {"auto", "scalar", "avx2", "avx512"}), p);
  });
}

// The structs' own validate() name their fields in C++ terms; these map them to the scene's JSON paths.
std::string appearancePath(const std::string& where) {
  return where == "shading.specularPower" ? "shading.power" : where;
}
std::string viewPath(const util::Error& e) {
  if (e.source() == "<camera>") return "camera." + e.where();
  if (e.where() == "width" || e.where() == "height") return "image." + e.where();
  if (e.where() == "volumeToWorld") return "volumeTransform";
  return e.where();
}

render::BlendMode parseBlend(const Reader& r, const Json& x, const std::string& p) {
  const std::string& b = r.word(x, p, Words(std::begin(render::kBlendModeNames), std::end(render::kBlendModeNames)));
  return render::BlendMode(std::find(std::begin(render::kBlendModeNames), std::end(render::kBlendModeNames), b) -
                           std::begin(render::kBlendModeNames));
}

}  // namespace

Scene parseScene(std::string_view text, const std::string& sourceName, const fs::path& baseDir) {
  return sceneFromJson(Json::parse(text, sourceName), sourceName, baseDir);
}

transfer::TransferFunction transferFromJson(const Json& v, const std::string& sourceName) {
  const Reader r(sourceName);
  r.requireObject(v, "transfer");
  transfer::TransferFunction tf;
  parseTransfer(r, v, tf);
  try {
    tf.validate();
  } catch (const util::Error& e) {
    r.fail("transfer." + e.where(), e.reason());
  }
  return tf;
}

render::Shading shadingFromJson(const Json& v, const std::string& sourceName) {
  const Reader r(sourceName);
  r.requireObject(v, "shading");
  render::Appearance a;
  parseShading(r, v, a.shading);
  try {
    a.validate();
  } catch (const util::Error& e) {
    r.fail(appearancePath(e.where()), e.reason());
  }
  return a.shading;
}

render::BlendMode blendFromJson(const Json& v, const std::string& sourceName) {
  return parseBlend(Reader(sourceName), v, "blend");
}

Scene sceneFromJson(const Json& root, const std::string& sourceName, const fs::path& baseDir) {
  const Reader r(sourceName);
  if (!root.isObject()) r.fail("", "expected an object at the top level, found " + describeValue(root));
  r.checkKeys(root, "",
              {"version", "volume", "transfer", "shading", "interpolation", "blend", "isoValues", "averageRange",
               "sampleDistance", "jitter", "opacityUnitDistance", "terminationThreshold", "camera", "image", "crop",
               "clipPlanes", "lighting", "volumeTransform", "engine"});

  Scene s;
  optional(root, "", "version", [&](const Json& x, const std::string& p) {
    const long long version = r.integer(x, p, LLONG_MIN / 2, LLONG_MAX / 2);
    if (version != 1)
      r.fail(p, "unsupported version " + std::to_string(version) + " (this program reads version 1)");
  });
  parseVolume(r, required(r, root, "", "volume"), baseDir, s.volume);
  optional(root, "", "transfer", [&](const Json& x, const std::string&) { parseTransfer(r, x, s.transfer); });
  optional(root, "", "shading",
           [&](const Json& x, const std::string&) { parseShading(r, x, s.appearance.shading); });
  optional(root, "", "interpolation", [&](const Json& x, const std::string& p) {
    s.appearance.interpolation = r.word(x, p, {"linear", "nearest"}) == "linear"
                                     ? render::Interpolation::Linear
                                     : render::Interpolation::Nearest;
  });
  optional(root, "", "blend", [&](const Json& x, const std::string& p) { s.appearance.blend = parseBlend(r, x, p); });
  optional(root, "", "isoValues", [&](const Json& x, const std::string& p) {
    if (!x.isArray()) r.fail(p, "expected an array of numbers (the isosurface values), found " + describeValue(x));
    s.appearance.isoValues = r.numbers(x, p, x.asArray().size(), "(the isosurface values)");
  });
  optional(root, "", "averageRange", [&](const Json& x, const std::string& p) {
    const auto n = r.numbers(x, p, 2, "[min, max]");
    if (!(n[0] <= n[1])) r.fail(p, "min must not exceed max");
    s.appearance.averageRange = {n[0], n[1]};
  });
  optional(root, "", "sampleDistance",
           [&](const Json& x, const std::string& p) { s.appearance.sampleDistance = r.number(x, p); });
  optional(root, "", "jitter", [&](const Json& x, const std::string& p) { s.appearance.jitter = r.boolean(x, p); });
  optional(root, "", "opacityUnitDistance",
           [&](const Json& x, const std::string& p) { s.appearance.opacityUnitDistance = r.number(x, p); });
  optional(root, "", "terminationThreshold",
           [&](const Json& x, const std::string& p) { s.appearance.terminationThreshold = r.number(x, p); });
  if (const Json* camera = root.find("camera"))
    parseCamera(r, *camera, s);
  else
    s.cameraFit = CameraFit{};
  optional(root, "", "image", [&](const Json& x, const std::string& p) {
    r.checkKeys(x, p, {"width", "height"});
    optional(x, p, "width", [&](const Json& y, const std::string& q) { s.view.width = r.intValue(y, q); });
    optional(x, p, "height", [&](const Json& y, const std::string& q) { s.view.height = r.intValue(y, q); });
  });
  optional(root, "", "crop", [&](const Json& x, const std::string& p) {
    r.checkKeys(x, p, {"min", "max", "regions"});
    s.view.crop.enabled = true;
    s.view.crop.min = r.vec3(required(r, x, p, "min"), join(p, "min"));
    s.view.crop.max = r.vec3(required(r, x, p, "max"), join(p, "max"));
    optional(x, p, "regions", [&](const Json& y, const std::string& q) {
      s.view.crop.regions = std::uint32_t(r.integer(y, q, 0, render::kCropAllRegions));
    });
  });
  optional(root, "", "clipPlanes", [&](const Json& x, const std::string& p) {
    if (!x.isArray()) r.fail(p, "expected an array of {\"point\": [x, y, z], \"normal\": [x, y, z]}");
    for (std::size_t i = 0; i < x.asArray().size(); ++i) {
      const Json& plane = x.asArray()[i];
      const std::string q = p + "[" + std::to_string(i) + "]";
      if (!plane.isObject()) r.fail(q, "expected an object {\"point\": [x, y, z], \"normal\": [x, y, z]}");
      r.checkKeys(plane, q, {"point", "normal"});
      s.view.clipPlanes.push_back(
          {r.vec3(required(r, plane, q, "point"), join(q, "point")), r.vec3(required(r, plane, q, "normal"), join(q, "normal"))});
    }
  });
  optional(root, "", "lighting", [&](const Json& x, const std::string&) { parseLighting(r, x, s.view.lighting); });
  optional(root, "", "volumeTransform", [&](const Json& x, const std::string& p) {
    const auto n = r.numbers(x, p, 16, "(a 4x4 matrix, row by row)");
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) s.view.volumeToWorld[col][row] = n[std::size_t(row * 4 + col)];
  });
  optional(root, "", "engine", [&](const Json& x, const std::string&) { parseEngine(r, x, s.engine); });

  try {
    s.appearance.validate();
  } catch (const util::Error& e) {
    r.fail(appearancePath(e.where()), e.reason());
  }
  try {
    s.view.validate();
  } catch (const util::Error& e) {
    r.fail(viewPath(e), e.reason());
  }
  try {
    s.engine.validate();
  } catch (const util::Error& e) {
    r.fail("engine." + e.where(), e.reason());
  }
  try {
    s.transfer.validate();
  } catch (const util::Error& e) {
    r.fail("transfer." + e.where(), e.reason());
  }
  return s;
}

Scene loadScene(const fs::path& file) {
  const std::string source = file.string();
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (!fs::exists(status)) {
    const fs::path abs = fs::absolute(file, ec);
    throw util::Error(source, "", "file not found: " + (ec ? file : abs).lexically_normal().string());
  }
  if (!fs::is_regular_file(status)) throw util::Error(source, "", "not a regular file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) throw util::Error(source, "", "cannot read the file size: " + ec.message());
  if (size > kMaxSceneBytes)
    throw util::Error(source, "",
                      "a scene file may be at most 16 MiB, this one has " + std::to_string(size) + " bytes");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw util::Error(source, "", "cannot open the file");
  std::string text(std::size_t(size), '\0');
  in.read(text.data(), std::streamsize(size));
  if (std::uintmax_t(in.gcount()) != size) throw util::Error(source, "", "read error");
  fs::path base = fs::absolute(file, ec);
  if (ec) base = file;
  return parseScene(text, source, base.parent_path());
}

volume::Volume loadSceneVolume(Scene& scene, const VolumeFileReader& fileReader) {
  const VolumeSource& src = scene.volume;
  volume::Volume vol;
  if (src.format != VolumeFormat::Fixture && fileReader) {
    vol = fileReader(src);
  } else if (src.format == VolumeFormat::Nrrd) {
    vol = readNrrd(src.path);
  } else if (src.format == VolumeFormat::Raw) {
    if (!volume::voxelTypeFromName(src.rawType))
      throw util::Error(src.path.string(), "type",
                        "raw type " + src.rawType + " needs the application's raw reader (core reads uint8, int16, "
                        "uint16 and float32)");
    volume::Geometry g;
    g.dims = src.dims;
    g.spacing = src.spacing;
    g.origin = src.origin;
    vol = readRaw(src.path, src.type, g, src.bigEndian, src.headerOffset);
  } else if (src.format == VolumeFormat::Fixture) {
    vol = volume::makeFixture(src.fixture);
  } else {
    throw util::Error(src.path.string(), "volume.format",
                      "format '" + std::string(formatName(src.format)) + "' needs the application's loaders (core reads nrrd, raw and fixtures)");
  }
  // Only now, so that a failed load leaves the scene as it was.
  if (scene.cameraFit) {
    const CameraFit& f = *scene.cameraFit;
    scene.view.camera =
        render::fitCamera(vol.geometry(), f.view, f.zoom, f.azimuth, f.elevation, f.parallel, f.viewAngle);
  }
  return vol;
}

}  // namespace tessera::io
