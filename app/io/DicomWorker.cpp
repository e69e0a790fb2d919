// SPDX-License-Identifier: MIT
// scanDicom and readDicomSeries from the program's side: each call starts tessera-dicom-worker, the
// process that runs GDCM (DicomDecoder.h), sends it the request and reads back progress, the file it
// has open, and the result (DicomWire.h). The worker's end - an exit, a failure message, or a signal
// from an assertion inside GDCM - becomes a result or a util::Error naming the file; the program goes on.
// A scan whose worker dies on one file is run again without that file, which is listed as skipped.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <optional>
#include <regex>
#include <system_error>

#include "app/io/Dicom.h"
#include "app/io/DicomWire.h"
#include "core/util/Error.h"

extern char** environ;

namespace tessera::loaders {
namespace fs = std::filesystem;
namespace wire = dicom::wire;

namespace {

constexpr const char* kProgram = "tessera-dicom-worker";
// A scan gives up after this many files that each ended a worker.
constexpr std::size_t kMaxFatalFiles = 64;

// Where the worker is: $TESSERA_DICOM_WORKER, beside this program, in ../libexec/tessera (installed),
// else where the build tree put it.
fs::path workerProgram() {
  if (const char* forced = std::getenv("TESSERA_DICOM_WORKER"); forced && *forced) return forced;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) {
    candidates.push_back(self.parent_path() / kProgram);
    candidates.push_back(self.parent_path().parent_path() / "libexec" / "tessera" / kProgram);
  }
#ifdef TESSERA_DICOM_WORKER_BUILD_PATH
  candidates.emplace_back(TESSERA_DICOM_WORKER_BUILD_PATH);
#endif
  for (const fs::path& c : candidates)
    if (::access(c.c_str(), X_OK) == 0) return c;
  std::string looked;
  for (const fs::path& c : candidates) looked += (looked.empty() ? "" : ", ") + c.string();
  throw util::Error("<dicom>", "", std::string("the DICOM decoder program ") + kProgram + " is missing (looked in " +
                                       looked + "); reinstall Tessera or set TESSERA_DICOM_WORKER");
}

// An unlinked temporary file that collects the worker's stdout and stderr (library chatter).
int chatterFile() {
  const char* dir = std::getenv("TMPDIR");
  std::string name = std::string(dir && *dir ? dir : "/tmp") + "/tessera-dicom-XXXXXX";
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) throw util::Error("<dicom>", "", "cannot create a temporary file in " + name + ": " + std::strerror(errno));
  ::unlink(name.c_str());
  return fd;
}

std::vector<std::string> chatterLines(int fd) {
  std::vector<std::string> lines;
  std::string text(64 * 1024, '\0');
  const ssize_t n = ::pread(fd, text.data(), text.size(), 0);
  text.resize(n > 0 ? std::size_t(n) : 0);
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(at, end - at);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty() && std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(line);
    at = end + 1;
  }
  return lines;
}

// "aborted (SIGABRT) on an assertion inside GDCM (gdcmAttribute.h:443: Tag(...) == ...)"
std::string deathReason(int status, const std::vector<std::string>& chatter) {
  if (WIFEXITED(status)) {
    std::string why = "the DICOM decoder process ended with exit status " + std::to_string(WEXITSTATUS(status)) + " and no answer";
    for (auto line = chatter.rbegin(); line != chatter.rend(); ++line)  // a sanitizer's summary, else the last line
      if (line->find("SUMMARY") != std::string::npos || line == std::prev(chatter.rend())) return why + " (" + *line + ")";
    return why;
  }
  const int sig = WTERMSIG(status);
  const char* name = sigabbrev_np(sig);
  std::string why = "the DICOM decoder process (GDCM) ";
  why += sig == SIGABRT ? "aborted" : sig == SIGKILL ? "was killed" : sig == SIGSEGV || sig == SIGBUS ? "crashed" : "was stopped";
  why += std::string(" (SIG") + (name ? name : std::to_string(sig).c_str()) + ")";
  static const std::regex assertion(R"(([A-Za-z0-9_]+\.(?:h|txx|cxx|cpp|c)):([0-9]+):.*Assertion `(.*)' failed)");
  for (const std::string& line : chatter) {
    std::smatch m;
    if (std::regex_search(line, m, assertion)) {
      std::string condition = m[3].str();
      if (condition.size() > 120) condition = condition.substr(0, 117) + "...";
      return why + " on an internal assertion at " + m[1].str() + ":" + m[2].str() + " (" + condition +
             "): the file is damaged or malformed in a way GDCM does not report as an error";
    }
  }
  if (sig == SIGKILL) return why + ": out of memory?";
  return why + ": the file is damaged or malformed";
}

// What one worker run gave.
struct Outcome {
  std::optional<DicomScan> scan;
  std::optional<DicomVolume> volume;
  std::optional<wire::Failure> failure;
  fs::path openFile;  // the file GDCM had open when the worker ended
  std::string death;  // why it ended without an answer, or ""
  std::vector<std::string> chatter;
};

class Worker {
 public:
  explicit Worker(const fs::path& program) {
    int pair[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0)
      throw util::Error("<dicom>", "", std::string("cannot create a socket: ") + std::strerror(errno));
    socket_ = pair[0];
    const int child = pair[1];
    try {
      chatter_ = chatterFile();
    } catch (...) {
      ::close(child);
      ::close(socket_);
      throw;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, chatter_, 1);
    posix_spawn_file_actions_adddup2(&actions, chatter_, 2);
    posix_spawn_file_actions_adddup2(&actions, child, 3);
    std::string path = program.string();
    char* argv[] = {path.data(), nullptr};
    const int rc = ::posix_spawn(&pid_, path.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(child);
    if (rc != 0) {
      pid_ = -1;
      ::close(socket_);
      ::close(chatter_);
      throw util::Error("<dicom>", "", "cannot start " + path + ": " + std::strerror(rc));
    }
  }
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;
  ~Worker() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      reap();
    }
    if (socket_ >= 0) ::close(socket_);
    if (chatter_ >= 0) ::close(chatter_);
  }

  // Sends the request and reads until the worker closes its end; throws "cancelled" (after killing
  // it) when `progress` says so, and util::Error for a reply that is not what it should be.
  Outcome run(const wire::Request& request, const Progress& progress, const std::string& source) {
    const std::vector<std::uint8_t> bytes = wire::encode(request);
    wire::writeFrame(socket_, wire::Kind::Request, bytes.data(), bytes.size());  // a dead worker shows below
    Outcome out;
    try {
      readAnswer(progress, source, out);
    } catch (const util::Error& e) {
      if (e.reason() == "cancelled") throw;
      // A reply cut short by the worker's death is the death; a live worker that said nonsense is stopped.
      int status = 0;
      if (!exitedWithin(std::chrono::milliseconds(500), status)) {
        ::kill(pid_, SIGKILL);
        reap();
        throw;
      }
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) throw;
      out = Outcome{};
      out.chatter = chatterLines(chatter_);
      out.death = deathReason(status, out.chatter);
      return out;
    }
    const int status = reap();
    out.chatter = chatterLines(chatter_);
    const bool answered = out.scan || out.failure || (out.volume && request.op == "read");
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0) || !answered) {
      out.scan.reset();
      out.volume.reset();
      out.failure.reset();
      out.death = deathReason(status, out.chatter);
    }
    return out;
  }

 private:
  // Reads frames until the worker closes its end.
  void readAnswer(const Progress& progress, const std::string& source, Outcome& out) {
    double last = 0.0;
    const auto keepGoing = [&](double f) {
      if (progress && !progress(f)) {
        ::kill(pid_, SIGKILL);
        reap();
        throw util::Error(source, "", "cancelled");
      }
    };
    for (;;) {
      pollfd p{socket_, POLLIN, 0};
      const int ready = ::poll(&p, 1, 100);
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) {  // the worker is busy: the user may still cancel
        keepGoing(last);
        continue;
      }
      std::uint8_t kind = 0;
      std::uint64_t size = 0;
      if (!wire::readFrameHeader(socket_, kind, size)) break;
      if (wire::Kind(kind) == wire::Kind::Voxels) {
        if (!out.volume || out.volume->volume.byteSize() != size)
          throw util::Error("<dicom worker>", "reply", "voxels that do not match the volume's size");
        wire::readExactly(socket_, out.volume->volume.bytes(), std::size_t(size));
        out.volume->volume.updateRange();
        continue;
      }
      if (size > (std::uint64_t(1) << 30)) throw util::Error("<dicom worker>", "reply", "a message larger than 1 GiB");
      std::vector<std::uint8_t> payload(static_cast<std::size_t>(size));
      wire::readExactly(socket_, payload.data(), payload.size());
      switch (wire::Kind(kind)) {
        case wire::Kind::Opening: out.openFile = std::string(payload.begin(), payload.end()); break;
        case wire::Kind::Progress: {
          double f = 0.0;
          if (payload.size() != sizeof f) throw util::Error("<dicom worker>", "reply", "a progress message of the wrong size");
          std::memcpy(&f, payload.data(), sizeof f);
          if (std::isfinite(f)) last = std::clamp(f, 0.0, 1.0);
          keepGoing(last);
          break;
        }
        case wire::Kind::Scan: out.scan = wire::decodeScan(payload); break;
        case wire::Kind::Volume: out.volume = wire::decodeVolumeHeader(payload); break;
        case wire::Kind::Failure: out.failure = wire::decodeFailure(payload); break;
        default: throw util::Error("<dicom worker>", "reply", "a message of kind " + std::to_string(kind) + " out of place");
      }
    }
  }

  bool exitedWithin(std::chrono::milliseconds wait, int& status) {
    const auto until = std::chrono::steady_clock::now() + wait;
    do {
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        return true;
      }
      ::usleep(5000);
    } while (std::chrono::steady_clock::now() < until);
    return false;
  }

  int reap() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }

  pid_t pid_ = -1;
  int socket_ = -1, chatter_ = -1;
};

Outcome runWorker(const wire::Request& request, const Progress& progress, const std::string& source) {
  Worker worker(workerProgram());
  return worker.run(request, progress, source);
}

// The library messages of a successful run, as warnings.
void addChatter(const std::vector<std::string>& chatter, std::vector<std::string>& warnings) {
  constexpr std::size_t kShown = 8;
  for (std::size_t i = 0; i < chatter.size() && i < kShown; ++i) warnings.push_back("DICOM decoder: " + chatter[i]);
  if (chatter.size() > kShown)
    warnings.push_back("DICOM decoder: and " + std::to_string(chatter.size() - kShown) + " more messages");
}

[[noreturn]] void rethrow(const wire::Failure& f) { throw util::Error(f.source, f.where, f.reason); }

}  // namespace

DicomScan scanDicom(const fs::path& path, const Progress& progress) {
  wire::Request request;
  request.op = "scan";
  request.path = path;
  std::vector<std::string> fatal;  // "file: why" for each file that ended a worker
  std::error_code ec;
  const fs::path root = fs::is_directory(path, ec) ? path : path.parent_path();
  for (;;) {
    Outcome o = runWorker(request, progress, path.string());
    if (o.failure) rethrow(*o.failure);
    if (o.scan) {
      DicomScan scan = std::move(*o.scan);
      scan.skipped.insert(scan.skipped.end(), fatal.begin(), fatal.end());
      scan.filesRead += fatal.size();
      addChatter(o.chatter, scan.warnings);
      return scan;
    }
    if (o.openFile.empty() || request.exclude.count(o.openFile) || request.exclude.size() >= kMaxFatalFiles)
      throw util::Error(o.openFile.empty() ? path.string() : o.openFile.string(), "", o.death);
    request.exclude.insert(o.openFile);
    const fs::path rel = fs::relative(o.openFile, root, ec);
    fatal.push_back((ec || rel.empty() ? o.openFile.filename() : rel).string() + ": " + o.death);
  }
}

DicomVolume readDicomSeries(const DicomSeries& series, const Progress& progress) {
  wire::Request request;
  request.op = "read";
  request.series = series;
  const std::string source = seriesSource(series);
  Outcome o = runWorker(request, progress, source);
  if (o.failure) rethrow(*o.failure);
  if (!o.volume) throw util::Error(o.openFile.empty() ? source : o.openFile.string(), "", o.death);
  addChatter(o.chatter, o.volume->warnings);
  return std::move(*o.volume);
}

}  // namespace tessera::loaders
