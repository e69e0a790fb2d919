// SPDX-License-Identifier: MIT
// The DICOM worker's messages (DicomWire.h): CBOR through nlohmann-json, framed on a socket.
#include "app/io/DicomWire.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/util/Error.h"

// glm vectors as arrays; the DICOM structs field by field (nlohmann's macros, in their namespace).
namespace nlohmann {
template <int N, typename T, glm::qualifier Q>
struct adl_serializer<glm::vec<N, T, Q>> {
  static void to_json(json& j, const glm::vec<N, T, Q>& v) {
    j = json::array();
    for (int i = 0; i < N; ++i) j.push_back(v[i]);
  }
  static void from_json(const json& j, glm::vec<N, T, Q>& v) {
    if (!j.is_array() || j.size() != std::size_t(N)) throw std::invalid_argument("a vector of the wrong length");
    for (int i = 0; i < N; ++i) v[i] = j.at(std::size_t(i)).get<T>();
  }
};
}  // namespace nlohmann

namespace tessera::loaders {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(WindowPreset, centre, width, name)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DicomMetadata, patientName, patientId, studyDescription, studyDate, seriesDescription,
                                   modality, seriesNumber, sopClass, transferSyntax, bodyPart, patientBirthDate,
                                   studyUid, studyTime, seriesDate, seriesTime, kernel, windows, units)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DicomFrame, file, frame, sopInstanceUid, hasPosition, position, row, column,
                                   pixelSpacing, sliceThickness, slope, intercept, pixelDataOffset)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DicomSeries, uid, label, meta, rows, columns, bitsAllocated, bitsStored,
                                   pixelRepresentation, samplesPerPixel, floatPixels, frames, notLoadable,
                                   secondaryCapture, duplicateCopies)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DicomScan, root, series, skipped, skippedSeries, warnings, filesRead)
}  // namespace tessera::loaders

namespace tessera::loaders::dicom::wire {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kSource = "<dicom worker>";

[[noreturn]] void bad(const std::string& why) { throw util::Error(kSource, "reply", why); }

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
  json j = {{"op", r.op}, {"path", r.path}, {"exclude", r.exclude}};
  if (r.op == "read") j["series"] = r.series;
  return cbor(j);
}

Request decodeRequest(const std::vector<std::uint8_t>& bytes) {
  return decoded(bytes, "request", [](const json& j) {
    Request r;
    j.at("op").get_to(r.op);
    j.at("path").get_to(r.path);
    j.at("exclude").get_to(r.exclude);
    if (r.op == "read") j.at("series").get_to(r.series);
    else if (r.op != "scan") bad("unknown request '" + r.op + "'");
    return r;
  });
}

std::vector<std::uint8_t> encode(const DicomScan& s) { return cbor(s); }

DicomScan decodeScan(const std::vector<std::uint8_t>& bytes) {
  return decoded(bytes, "scan", [](const json& j) { return j.get<DicomScan>(); });
}

std::vector<std::uint8_t> encodeVolumeHeader(const DicomVolume& v) {
  const volume::Geometry& g = v.volume.geometry();
  return cbor({{"type", std::string(volume::voxelTypeName(v.volume.type()))},
               {"dims", g.dims},
               {"spacing", g.spacing},
               {"origin", g.origin},
               {"direction", {g.direction[0], g.direction[1], g.direction[2]}},
               {"meta", v.meta},
               {"warnings", v.warnings}});
}

DicomVolume decodeVolumeHeader(const std::vector<std::uint8_t>& bytes) {
  return decoded(bytes, "volume", [](const json& j) {
    DicomVolume v;
    const auto type = volume::voxelTypeFromName(j.at("type").get<std::string>());
    if (!type) bad("an unknown voxel type");
    volume::Geometry g;
    j.at("dims").get_to(g.dims);
    if (g.dims.x < 1 || g.dims.y < 1 || g.dims.z < 1) bad("non-positive dimensions");
    if (double(g.voxelCount()) * double(volume::voxelSize(*type)) > double(kMaxFrame)) bad("a volume larger than 64 GiB");
    j.at("spacing").get_to(g.spacing);
    j.at("origin").get_to(g.origin);
    const json& d = j.at("direction");
    if (!d.is_array() || d.size() != 3) bad("a direction matrix that is not 3x3");
    for (int c = 0; c < 3; ++c) d.at(std::size_t(c)).get_to(g.direction[c]);
    j.at("meta").get_to(v.meta);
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
