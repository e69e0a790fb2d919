// SPDX-License-Identifier: MIT
// tessera-dicom-worker: the process in which GDCM parses untrusted DICOM (DicomDecoder.h). Started by
// scanDicom / readDicomSeries with a socket on descriptor 3 and stdout / stderr in a file the parent
// reads afterwards. It reads one request, answers with progress, the file it opens, and the scan or the
// volume (or a failure), and exits. An abort inside GDCM ends only this process.
#include <sys/prctl.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <new>

#include "app/io/DicomDecoder.h"
#include "app/io/DicomWire.h"
#include "core/util/Error.h"

using namespace tessera;
using namespace tessera::loaders;
namespace wire = dicom::wire;

namespace {

constexpr int kSocket = 3;

void send(wire::Kind kind, const void* data, std::size_t size) {
  if (!wire::writeFrame(kSocket, kind, data, size)) std::_Exit(3);  // the parent has gone
}
void send(wire::Kind kind, const std::vector<std::uint8_t>& bytes) { send(kind, bytes.data(), bytes.size()); }

}  // namespace

int main() {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the program that asked
  if (::getppid() == 1) return 3;
  std::uint8_t kind = 0;
  std::uint64_t size = 0;
  wire::Request request;
  try {
    if (!wire::readFrameHeader(kSocket, kind, size) || wire::Kind(kind) != wire::Kind::Request || size > (1u << 30)) {
      std::fprintf(stderr, "tessera-dicom-worker: start it through Tessera's DICOM loader, not by hand\n");
      return 2;
    }
    std::vector<std::uint8_t> bytes(size);
    wire::readExactly(kSocket, bytes.data(), bytes.size());
    request = wire::decodeRequest(bytes);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tessera-dicom-worker: %s\n", e.what());
    return 2;
  }

  std::filesystem::path open;
  dicom::Watch watch;
  watch.progress = [&](double f) {  // every report (a cancel is the parent killing this process)
    send(wire::Kind::Progress, &f, sizeof f);
    return true;
  };
  watch.opening = [&](const std::filesystem::path& file) {
    open = file;
    const std::string s = file.string();
    send(wire::Kind::Opening, s.data(), s.size());
  };
  const std::string source = request.op == "scan" ? request.path.string() : seriesSource(request.series);
  try {
    if (request.op == "scan") {
      send(wire::Kind::Scan, wire::encode(dicom::scanHere(request.path, request.exclude, watch)));
    } else {
      const DicomVolume v = dicom::readSeriesHere(request.series, watch);
      send(wire::Kind::Volume, wire::encodeVolumeHeader(v));
      send(wire::Kind::Voxels, v.volume.bytes(), v.volume.byteSize());
    }
  } catch (const util::Error& e) {
    send(wire::Kind::Failure, wire::encodeFailure(e.source(), e.where(), e.reason()));
  } catch (const std::bad_alloc&) {
    send(wire::Kind::Failure, wire::encodeFailure(open.empty() ? source : open.string(), "",
                                                  "out of memory while decoding it (the header asks for more than "
                                                  "this machine can give)"));
  } catch (const std::exception& e) {
    send(wire::Kind::Failure, wire::encodeFailure(open.empty() ? source : open.string(), "", e.what()));
  }
  return 0;
}
