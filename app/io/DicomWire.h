// SPDX-License-Identifier: MIT
#pragma once
// What the DICOM worker process and the program that started it say to each other (DicomDecoder.h):
// framed messages over a socket. A frame is one kind byte, the payload length (8 bytes, little
// endian) and the payload. Structured payloads are CBOR (nlohmann-json), which keeps every double as
// it is (NaN and the last bit included); voxels travel as raw bytes.
//
//   parent -> worker   Request   {op: "scan", path, exclude[]} or {op: "read", series}
//   worker -> parent   Opening   the file GDCM is about to read (UTF-8 path; empty: none)
//                      Progress  a double in [0, 1], as 8 raw bytes
//                      Scan      the DicomScan
//                      Volume    the DicomVolume without voxels (geometry, type, metadata, warnings),
//                                followed by one Voxels frame of exactly the volume's byte size
//                      Failure   a util::Error {source, where, reason}
// The parent trusts nothing it receives: every decode checks types and sizes and throws util::Error.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "app/io/Dicom.h"

namespace tessera::loaders::dicom::wire {

enum class Kind : std::uint8_t {
  Request = 'q',
  Opening = 'o',
  Progress = 'p',
  Scan = 's',
  Volume = 'v',
  Voxels = 'x',
  Failure = 'e',
};
bool knownKind(std::uint8_t k);

// The largest frame either side accepts (a volume's voxels included): 64 GiB.
constexpr std::uint64_t kMaxFrame = std::uint64_t(64) << 30;

struct Request {
  std::string op;  // "scan" or "read"
  std::filesystem::path path;
  std::set<std::filesystem::path> exclude;
  DicomSeries series;
};

std::vector<std::uint8_t> encode(const Request& r);
std::vector<std::uint8_t> encode(const DicomScan& s);
std::vector<std::uint8_t> encodeVolumeHeader(const DicomVolume& v);
std::vector<std::uint8_t> encodeFailure(const std::string& source, const std::string& where, const std::string& reason);

// Each throws util::Error("<dicom worker>", ...) when the bytes are not what they should be.
Request decodeRequest(const std::vector<std::uint8_t>& bytes);
DicomScan decodeScan(const std::vector<std::uint8_t>& bytes);
// The volume is allocated (uninitialised) from the checked geometry and type; its voxels follow.
DicomVolume decodeVolumeHeader(const std::vector<std::uint8_t>& bytes);
struct Failure {
  std::string source, where, reason;
};
Failure decodeFailure(const std::vector<std::uint8_t>& bytes);

// Blocking frame I/O on a file descriptor (EINTR retried, no SIGPIPE). writeFrame returns false when
// the other side has gone; readFrame returns false at a clean end of stream before a frame starts and
// throws util::Error on a frame cut short or too large.
bool writeFrame(int fd, Kind kind, const void* data, std::size_t size);
bool readFrameHeader(int fd, std::uint8_t& kind, std::uint64_t& size);
void readExactly(int fd, void* data, std::size_t size);

}  // namespace tessera::loaders::dicom::wire
