// SPDX-License-Identifier: MIT
// The DICOM worker's messages (DicomWire.h): CBOR through nlohmann-json, framed on a socket.
#include "app/io/DicomWire.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/util/Error.h"

namespace tessera::loaders::dicom::wire {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kSource = "<dicom worker>";

[[noreturn]] void bad(const std::string& why) { throw util::Error(kSource, "reply", why); }

json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }
json vec(const glm::dvec2& v) { return json::array({v.x, v.y}); }
json vec(const glm::ivec3& v) { return json::array({v.x, v.y, v.z}); }

template <typename V>
V vecFrom(const json& j) {
  V v{};
  if (!j.is_array() || j.size() != std::size_t(V::length())) bad("a vector of the wrong length");
  for (int i = 0; i < V::length(); ++i) v[i] = j.at(std::size_t(i)).get<typename V::value_type>();
  return v;
}

json toJson(const DicomMetadata& m) {
  json windows = json::array();
  for (const WindowPreset& w : m.windows) windows.push_back({{"centre", w.centre}, {"width", w.width}, {"name", w.name}});
  return {{"patientName", m.patientName}, {"patientId", m.patientId}, {"studyDescription", m.studyDescription},
          {"studyDate", m.studyDate},     {"seriesDescription", m.seriesDescription},
          {"modality", m.modality},       {"seriesNumber", m.seriesNumber},
          {"sopClass", m.sopClass},       {"transferSyntax", m.transferSyntax},
          {"bodyPart", m.bodyPart},       {"windows", windows},
          {"units", m.units}};
}

DicomMetadata metadataFrom(const json& j) {
  DicomMetadata m;
  j.at("patientName").get_to(m.patientName);
  j.at("patientId").get_to(m.patientId);
  j.at("studyDescription").get_to(m.studyDescription);
  j.at("studyDate").get_to(m.studyDate);
  j.at("seriesDescription").get_to(m.seriesDescription);
  j.at("modality").get_to(m.modality);
  j.at("seriesNumber").get_to(m.seriesNumber);
  j.at("sopClass").get_to(m.sopClass);
  j.at("transferSyntax").get_to(m.transferSyntax);
  j.at("bodyPart").get_to(m.bodyPart);
  j.at("units").get_to(m.units);
  for (const json& w : j.at("windows"))
    m.windows.push_back({w.at("centre").get<double>(), w.at("width").get<double>(), w.at("name").get<std::string>()});
  return m;
}

json toJson(const DicomFrame& f) {
  return {{"file", f.file.string()},    {"frame", f.frame},
          {"sop", f.sopInstanceUid},    {"hasPosition", f.hasPosition},
          {"position", vec(f.position)}, {"row", vec(f.row)},
          {"column", vec(f.column)},    {"pixelSpacing", vec(f.pixelSpacing)},
          {"sliceThickness", f.sliceThickness}, {"slope", f.slope},
          {"intercept", f.intercept},   {"pixelDataOffset", f.pixelDataOffset}};
}

DicomFrame frameFrom(const json& j) {
  DicomFrame f;
  f.file = j.at("file").get<std::string>();
  j.at("frame").get_to(f.frame);
  j.at("sop").get_to(f.sopInstanceUid);
  j.at("hasPosition").get_to(f.hasPosition);
  f.position = vecFrom<glm::dvec3>(j.at("position"));
  f.row = vecFrom<glm::dvec3>(j.at("row"));
  f.column = vecFrom<glm::dvec3>(j.at("column"));
  f.pixelSpacing = vecFrom<glm::dvec2>(j.at("pixelSpacing"));
  j.at("sliceThickness").get_to(f.sliceThickness);
  j.at("slope").get_to(f.slope);
  j.at("intercept").get_to(f.intercept);
  j.at("pixelDataOffset").get_to(f.pixelDataOffset);
  return f;
}

json toJson(const DicomSeries& s) {
  json frames = json::array();
  for (const DicomFrame& f : s.frames) frames.push_back(toJson(f));
  return {{"uid", s.uid},
          {"label", s.label},
          {"meta", toJson(s.meta)},
          {"rows", s.rows},
          {"columns", s.columns},
          {"bitsAllocated", s.bitsAllocated},
          {"bitsStored", s.bitsStored},
          {"pixelRepresentation", s.pixelRepresentation},
          {"samplesPerPixel", s.samplesPerPixel},
          {"floatPixels", s.floatPixels},
          {"frames", frames},
          {"notLoadable", s.notLoadable},
          {"secondaryCapture", s.secondaryCapture},
          {"duplicateCopies", s.duplicateCopies}};
}

DicomSeries seriesFrom(const json& j) {
  DicomSeries s;
  j.at("uid").get_to(s.uid);
  j.at("label").get_to(s.label);
  s.meta = metadataFrom(j.at("meta"));
  j.at("rows").get_to(s.rows);
  j.at("columns").get_to(s.columns);
  j.at("bitsAllocated").get_to(s.bitsAllocated);
  j.at("bitsStored").get_to(s.bitsStored);
  j.at("pixelRepresentation").get_to(s.pixelRepresentation);
  j.at("samplesPerPixel").get_to(s.samplesPerPixel);
  j.at("floatPixels").get_to(s.floatPixels);
  for (const json& f : j.at("frames")) s.frames.push_back(frameFrom(f));
  j.at("notLoadable").get_to(s.notLoadable);
  j.at("secondaryCapture").get_to(s.secondaryCapture);
  j.at("duplicateCopies").get_to(s.duplicateCopies);
  return s;
}

std::vector<std::uint8_t> cbor(const json& j) { return json::to_cbor(j); }

// Parses and converts; every library exception becomes util::Error.
template <typename F>
auto decoded(const std::vector<std::uint8_t>& bytes, const char* what, F&& convert) {
  try {
    return convert(json::from_cbor(bytes));
  } catch (const util::Error&) {
    throw;
  } catch (const std::exception& e) {
    bad(std::string("a damaged ") + what + " message (" + e.what() + ")");
  }
}

}  // namespace

bool knownKind(std::uint8_t k) {
  for (Kind known : {Kind::Request, Kind::Opening, Kind::Progress, Kind::Scan, Kind::Volume, Kind::Voxels, Kind::Failure})
    if (k == std::uint8_t(known)) return true;
  return false;
}

std::vector<std::uint8_t> encode(const Request& r) {
  json j = {{"op", r.op}, {"path", r.path.string()}};
  json exclude = json::array();
  for (const fs::path& p : r.exclude) exclude.push_back(p.string());
  j["exclude"] = exclude;
  if (r.op == "read") j["series"] = toJson(r.series);
  return cbor(j);
}

Request decodeRequest(const std::vector<std::uint8_t>& bytes) {
  return decoded(bytes, "request", [](const json& j) {
    Request r;
    j.at("op").get_to(r.op);
    r.path = j.at("path").get<std::string>();
    for (const json& p : j.at("exclude")) r.exclude.insert(fs::path(p.get<std::string>()));
    if (r.op == "read") r.series = seriesFrom(j.at("series"));
    else if (r.op != "scan") bad("unknown request '" + r.op + "'");
    return r;
  });
}

std::vector<std::uint8_t> encode(const DicomScan& s) {
  json series = json::array();
  for (const DicomSeries& one : s.series) series.push_back(toJson(one));
  return cbor({{"root", s.root.string()},
               {"series", series},
               {"skipped", s.skipped},
               {"skippedSeries", s.skippedSeries},
               {"warnings", s.warnings},
               {"filesRead", s.filesRead}});
}

DicomScan decodeScan(const std::vector<std::uint8_t>& bytes) {
  return decoded(bytes, "scan", [](const json& j) {
    DicomScan s;
    s.root = j.at("root").get<std::string>();
    for (const json& one : j.at("series")) s.series.push_back(seriesFrom(one));
    j.at("skipped").get_to(s.skipped);
    j.at("skippedSeries").get_to(s.skippedSeries);
    j.at("warnings").get_to(s.warnings);
    j.at("filesRead").get_to(s.filesRead);
    return s;
  });
}

std::vector<std::uint8_t> encodeVolumeHeader(const DicomVolume& v) {
  const volume::Geometry& g = v.volume.geometry();
  json direction = json::array();
  for (int c = 0; c < 3; ++c) direction.push_back(vec(g.direction[c]));
  return cbor({{"type", std::string(volume::voxelTypeName(v.volume.type()))},
               {"dims", vec(g.dims)},
               {"spacing", vec(g.spacing)},
               {"origin", vec(g.origin)},
               {"direction", direction},
               {"meta", toJson(v.meta)},
               {"warnings", v.warnings}});
}

DicomVolume decodeVolumeHeader(const std::vector<std::uint8_t>& bytes) {
  return decoded(bytes, "volume", [](const json& j) {
    DicomVolume v;
    const auto type = volume::voxelTypeFromName(j.at("type").get<std::string>());
    if (!type) bad("an unknown voxel type");
    volume::Geometry g;
    g.dims = vecFrom<glm::ivec3>(j.at("dims"));
    if (g.dims.x < 1 || g.dims.y < 1 || g.dims.z < 1) bad("non-positive dimensions");
    if (double(g.voxelCount()) * double(volume::voxelSize(*type)) > double(kMaxFrame)) bad("a volume larger than 64 GiB");
    g.spacing = vecFrom<glm::dvec3>(j.at("spacing"));
    g.origin = vecFrom<glm::dvec3>(j.at("origin"));
    const json& d = j.at("direction");
    if (!d.is_array() || d.size() != 3) bad("a direction matrix that is not 3x3");
    for (int c = 0; c < 3; ++c) g.direction[c] = vecFrom<glm::dvec3>(d.at(std::size_t(c)));
    v.meta = metadataFrom(j.at("meta"));
    j.at("warnings").get_to(v.warnings);
    v.volume = volume::Volume(*type, g, volume::Volume::Uninitialized{});
    return v;
  });
}

std::vector<std::uint8_t> encodeFailure(const std::string& source, const std::string& where, const std::string& reason) {
  return cbor({{"source", source}, {"where", where}, {"reason", reason}});
}

Failure decodeFailure(const std::vector<std::uint8_t>& bytes) {
  return decoded(bytes, "failure", [](const json& j) {
    return Failure{j.at("source").get<std::string>(), j.at("where").get<std::string>(), j.at("reason").get<std::string>()};
  });
}

bool writeFrame(int fd, Kind kind, const void* data, std::size_t size) {
  std::uint8_t head[9];
  head[0] = std::uint8_t(kind);
  for (int i = 0; i < 8; ++i) head[1 + i] = std::uint8_t(std::uint64_t(size) >> (8 * i));
  const auto put = [fd](const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    while (n > 0) {
      const ssize_t w = ::send(fd, c, std::min<std::size_t>(n, std::size_t(1) << 30), MSG_NOSIGNAL);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) return false;
      c += w;
      n -= std::size_t(w);
    }
    return true;
  };
  return put(head, sizeof head) && put(data, size);
}

void readExactly(int fd, void* data, std::size_t size) {
  char* c = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t r = ::read(fd, c, std::min<std::size_t>(size, std::size_t(1) << 30));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw util::Error(kSource, "reply", std::string("cannot be read: ") + std::strerror(errno));
    if (r == 0) throw util::Error(kSource, "reply", "ends in the middle of a message");
    c += r;
    size -= std::size_t(r);
  }
}

bool readFrameHeader(int fd, std::uint8_t& kind, std::uint64_t& size) {
  std::uint8_t head[9];
  ssize_t first;
  do first = ::read(fd, head, 1);
  while (first < 0 && errno == EINTR);
  if (first == 0 || (first < 0 && errno == ECONNRESET)) return false;  // closed (reset: it died with input unread)
  if (first < 0) throw util::Error(kSource, "reply", std::string("cannot be read: ") + std::strerror(errno));
  readExactly(fd, head + 1, 8);
  kind = head[0];
  size = 0;
  for (int i = 0; i < 8; ++i) size |= std::uint64_t(head[1 + i]) << (8 * i);
  if (!knownKind(kind)) bad("a message of unknown kind " + std::to_string(kind));
  if (size > kMaxFrame) bad("a message of " + std::to_string(size) + " bytes");
  return true;
}

}  // namespace tessera::loaders::dicom::wire
