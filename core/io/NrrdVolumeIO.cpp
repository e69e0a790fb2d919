// SPDX-License-Identifier: MIT
#include "core/io/NrrdVolumeIO.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/io/RawVolumeIO.h"
#include "core/util/Error.h"
#include "core/util/Json.h"

namespace tessera::io {
namespace {

constexpr std::size_t kMaxHeaderBytes = std::size_t(1) << 20;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitWords(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > start) words.push_back(s.substr(start, i - start));
  }
  return words;
}

// A header field, with the line it came from for messages.
struct Field {
  std::string value;
  int line = 0;
};

class HeaderReader {
 public:
  explicit HeaderReader(const std::filesystem::path& path) : path_(path), source_(path.string()) {}

  [[noreturn]] void fail(int line, const std::string& reason) const {
    throw util::Error(source_, line > 0 ? "line " + std::to_string(line) : "", reason);
  }
  [[noreturn]] void fail(const Field& f, const std::string& field, const std::string& reason) const {
    fail(f.line, "'" + field + "': " + reason);
  }

  // Reads the header lines into fields_. Returns the byte offset just after the blank line, or nullopt
  // when the header ends with the file (a detached header without a trailing blank line).
  std::optional<std::uint64_t> read() {
    std::error_code ec;
    const auto status = std::filesystem::status(path_, ec);
    if (ec || !std::filesystem::exists(status)) fail(0, "file not found");
    if (!std::filesystem::is_regular_file(status)) fail(0, "not a regular file");
    const std::uint64_t fileBytes = std::filesystem::file_size(path_, ec);
    if (ec) fail(0, "cannot read the file size: " + ec.message());

    std::ifstream in(path_, std::ios::binary);
    if (!in) fail(0, "cannot open the file");
    const std::size_t want = std::size_t(std::min<std::uint64_t>(fileBytes, kMaxHeaderBytes));
    std::string text(want, '\0');
    in.read(text.data(), std::streamsize(want));
    text.resize(std::size_t(in.gcount()));
    const bool wholeFile = fileBytes <= kMaxHeaderBytes;

    std::size_t pos = 0;
    int lineNo = 0;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      const bool lastLine = end == std::string::npos;
      if (lastLine && !wholeFile) break;  // the line may continue past the 1 MiB we read
      if (lastLine) end = text.size();
      std::string_view line(text.data() + pos, end - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++lineNo;
      pos = lastLine ? text.size() : end + 1;
      if (lineNo == 1) {
        checkMagic(line);
        continue;
      }
      if (line.empty()) return pos;
      parseLine(line, lineNo);
    }
    if (lineNo == 0) fail(0, "the file is empty (expected the magic line NRRD0001..NRRD0005)");
    if (!wholeFile) fail(0, "no blank line ends the header within its first 1 MiB (not a NRRD header?)");
    return std::nullopt;
  }

  const Field* get(const std::string& name) const {
    const auto it = fields_.find(name);
    return it == fields_.end() ? nullptr : &it->second;
  }

 private:
  void checkMagic(std::string_view line) const {
    if (line.substr(0, 4) != "NRRD")
      fail(1, "not a NRRD file (the first line must be the magic NRRD0001..NRRD0005)");
    if (line.size() != 8 || line.substr(0, 7) != "NRRD000" || line[7] < '1' || line[7] > '5')
      fail(1, "unsupported NRRD magic '" + printable(line.substr(0, 16)) + "' (expected NRRD0001..NRRD0005)");
  }

  static std::string printable(std::string_view s) {
    std::string out;
    for (const char c : s) out += (c >= 0x20 && c < 0x7F) ? c : '?';
    return out;
  }

  void parseLine(std::string_view line, int lineNo) {
    for (const char c : line)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7F)
        fail(lineNo, "unexpected control character in the header (binary data before the blank line?)");
    if (line.front() == '#') return;  // comment
    const std::size_t kv = line.find(":=");
    const std::size_t colon = line.find(": ");
    if (kv != std::string_view::npos && (colon == std::string_view::npos || kv < colon))
      return;  // key:=value
    if (colon == std::string_view::npos)
      fail(lineNo, "expected 'field: value', found '" + printable(line.substr(0, 60)) + "'");
    std::string name(trim(line.substr(0, colon)));
    const std::string_view value = trim(line.substr(colon + 2));
    // The format allows these spellings without the space.
    static const std::map<std::string, std::string> aliases = {{"datafile", "data file"},
                                                               {"byteskip", "byte skip"},
                                                               {"lineskip", "line skip"},
                                                               {"centerings", "centers"}};
    if (const auto it = aliases.find(name); it != aliases.end()) name = it->second;
    if (fields_.count(name)) fail(lineNo, "field '" + name + "' is given twice");
    fields_[name] = Field{std::string(value), lineNo};
  }

  std::filesystem::path path_;
  std::string source_;
  std::map<std::string, Field> fields_;
};

std::optional<double> toDouble(std::string_view s) {
  s = trim(s);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<long long> toInteger(std::string_view s) {
  s = trim(s);
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

struct TypeInfo {
  std::optional<volume::VoxelType> type;
  const char* canonical;  // NRRD's own name, for messages
};

std::optional<TypeInfo> nrrdType(std::string_view s) {
  using volume::VoxelType;
  static const std::map<std::string_view, TypeInfo> table = {
      {"signed char", {std::nullopt, "int8"}},
      {"int8", {std::nullopt, "int8"}},
      {"int8_t", {std::nullopt, "int8"}},
      {"uchar", {VoxelType::UInt8, "uint8"}},
      {"unsigned char", {VoxelType::UInt8, "uint8"}},
      {"uint8", {VoxelType::UInt8, "uint8"}},
      {"uint8_t", {VoxelType::UInt8, "uint8"}},
      {"short", {VoxelType::Int16, "int16"}},
      {"short int", {VoxelType::Int16, "int16"}},
      {"signed short", {VoxelType::Int16, "int16"}},
      {"signed short int", {VoxelType::Int16, "int16"}},
      {"int16", {VoxelType::Int16, "int16"}},
      {"int16_t", {VoxelType::Int16, "int16"}},
      {"ushort", {VoxelType::UInt16, "uint16"}},
      {"unsigned short", {VoxelType::UInt16, "uint16"}},
      {"unsigned short int", {VoxelType::UInt16, "uint16"}},
      {"uint16", {VoxelType::UInt16, "uint16"}},
      {"uint16_t", {VoxelType::UInt16, "uint16"}},
      {"int", {std::nullopt, "int32"}},
      {"signed int", {std::nullopt, "int32"}},
      {"int32", {std::nullopt, "int32"}},
      {"int32_t", {std::nullopt, "int32"}},
      {"uint", {std::nullopt, "uint32"}},
      {"unsigned int", {std::nullopt, "uint32"}},
      {"uint32", {std::nullopt, "uint32"}},
      {"uint32_t", {std::nullopt, "uint32"}},
      {"longlong", {std::nullopt, "int64"}},
      {"long long", {std::nullopt, "int64"}},
      {"long long int", {std::nullopt, "int64"}},
      {"signed long long", {std::nullopt, "int64"}},
      {"signed long long int", {std::nullopt, "int64"}},
      {"int64", {std::nullopt, "int64"}},
      {"int64_t", {std::nullopt, "int64"}},
      {"ulonglong", {std::nullopt, "uint64"}},
      {"unsigned long long", {std::nullopt, "uint64"}},
      {"unsigned long long int", {std::nullopt, "uint64"}},
      {"uint64", {std::nullopt, "uint64"}},
      {"uint64_t", {std::nullopt, "uint64"}},
      {"float", {VoxelType::Float32, "float"}},
      {"double", {std::nullopt, "double"}},
      {"block", {std::nullopt, "block"}},
  };
  const auto it = table.find(s);
  if (it == table.end()) return std::nullopt;
  return it->second;
}

// "(a,b,c)" groups separated by spaces; "none" stands for a non-spatial axis.
std::vector<std::optional<glm::dvec3>> parseVectors(const HeaderReader& h, const Field& f, const char* name) {
  std::vector<std::optional<glm::dvec3>> out;
  std::string_view s = f.value;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= s.size()) break;
    if (s.substr(i, 4) == "none") {
      out.push_back(std::nullopt);
      i += 4;
      continue;
    }
    if (s[i] != '(')
      h.fail(f, name, "expected vectors like (1,0,0), found '" + std::string(s.substr(i, 20)) + "'");
    const std::size_t close = s.find(')', i);
    if (close == std::string_view::npos) h.fail(f, name, "missing ')' in a vector");
    const std::string_view inner = s.substr(i + 1, close - i - 1);
    glm::dvec3 v(0.0);
    std::size_t start = 0;
    int n = 0;
    for (;;) {
      const std::size_t comma = inner.find(',', start);
      const std::string_view part =
          inner.substr(start, comma == std::string_view::npos ? inner.npos : comma - start);
      if (n >= 3) h.fail(f, name, "vectors must have 3 components");
      const auto d = toDouble(part);
      if (!d) h.fail(f, name, "'" + std::string(trim(part)) + "' is not a number");
      v[n++] = *d;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (n != 3) h.fail(f, name, "vectors must have 3 components");
    out.push_back(v);
    i = close + 1;
  }
  return out;
}

bool finiteVec(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string vectorText(const glm::dvec3& v) {
  std::string out(1, '(');
  for (int a = 0; a < 3; ++a) {
    if (a > 0) out += ',';
    out += util::Json::formatNumber(v[a]);
  }
  out += ')';
  return out;
}

}  // namespace

NrrdLayout readNrrdHeader(const std::filesystem::path& path) {
  HeaderReader h(path);
  const std::optional<std::uint64_t> headerEnd = h.read();
  const auto require = [&](const char* name) -> const Field& {
    const Field* f = h.get(name);
    if (!f) h.fail(0, "the header has no '" + std::string(name) + "' field");
    return *f;
  };

  // type
  const Field& typeField = require("type");
  const auto typeInfo = nrrdType(typeField.value);
  if (!typeInfo) h.fail(typeField.line, "unknown type '" + typeField.value + "'");
  if (!typeInfo->type) {
    const std::string alias =
        typeField.value == typeInfo->canonical ? "" : " (" + std::string(typeInfo->canonical) + ")";
    h.fail(typeField.line, "voxel type '" + typeField.value + "'" + alias +
                               " is not supported; Tessera reads uint8, int16, uint16 and float");
  }
  const volume::VoxelType type = *typeInfo->type;

  // dimension and sizes
  const Field& dimField = require("dimension");
  const auto dimension = toInteger(dimField.value);
  if (!dimension) h.fail(dimField, "dimension", "expected an integer, found '" + dimField.value + "'");
  if (*dimension != 3)
    h.fail(dimField, "dimension",
           "only 3-dimensional volumes are supported, this one has dimension " + std::to_string(*dimension));
  const Field& sizesField = require("sizes");
  const auto sizeWords = splitWords(sizesField.value);
  if (sizeWords.size() != 3)
    h.fail(sizesField, "sizes", "expected 3 sizes, found " + std::to_string(sizeWords.size()));
  volume::Geometry g;
  for (int a = 0; a < 3; ++a) {
    const auto n = toInteger(sizeWords[std::size_t(a)]);
    if (!n || *n < 1 || *n > std::numeric_limits<int>::max())
      h.fail(sizesField, "sizes",
             "expected positive integers, found '" + std::string(sizeWords[std::size_t(a)]) + "'");
    g.dims[a] = int(*n);
  }
  checkedVoxelCount(g.dims, path.string(), "line " + std::to_string(sizesField.line));

  // encoding and byte order
  const Field& encField = require("encoding");
  NrrdLayout layout;
  layout.encodingLine = encField.line;
  layout.encoding = encField.value == "gz" ? "gzip" : encField.value;
  if (encField.value != "raw") {
    static constexpr std::array<std::string_view, 9> known = {"gzip", "gz",   "bzip2", "bz2", "ascii",
                                                              "txt",  "text", "hex",   "zstd"};
    if (std::find(known.begin(), known.end(), encField.value) == known.end())
      h.fail(encField.line, "unknown encoding '" + encField.value + "'");
  }
  bool bigEndian = false;
  if (const Field* f = h.get("endian")) {
    if (f->value == "big")
      bigEndian = true;
    else if (f->value != "little")
      h.fail(*f, "endian", "expected 'little' or 'big', found '" + f->value + "'");
  } else if (volume::voxelSize(type) > 1) {
    h.fail(0, "the header has no 'endian' field, required for " + std::string(typeInfo->canonical) + " data");
  }

  // space
  bool ras = false;
  if (const Field* f = h.get("space")) {
    if (f->value == "right-anterior-superior" || f->value == "RAS")
      ras = true;
    else if (f->value != "left-posterior-superior" && f->value != "LPS")
      h.fail(*f, "space",
             "space '" + f->value +
                 "' is not supported (expected left-posterior-superior or right-anterior-superior)");
  }
  if (const Field* f = h.get("space dimension")) {
    const auto n = toInteger(f->value);
    if (!n || *n != 3) h.fail(*f, "space dimension", "only 3 is supported, found '" + f->value + "'");
  }

  // spacing and directions
  const Field* spacings = h.get("spacings");
  const Field* directions = h.get("space directions");
  if (spacings && directions)
    h.fail(*spacings, "spacings", "may not be given together with 'space directions'");
  if (spacings) {
    const auto words = splitWords(spacings->value);
    if (words.size() != 3)
      h.fail(*spacings, "spacings", "expected 3 values, found " + std::to_string(words.size()));
    for (int a = 0; a < 3; ++a) {
      const auto v = toDouble(words[std::size_t(a)]);
      if (!v || !std::isfinite(*v) || *v <= 0.0)
        h.fail(*spacings, "spacings",
               "expected positive finite numbers, found '" + std::string(words[std::size_t(a)]) + "'");
      g.spacing[a] = *v;
    }
  }
  if (directions) {
    const auto vecs = parseVectors(h, *directions, "space directions");
    if (vecs.size() != 3)
      h.fail(*directions, "space directions", "expected 3 vectors, found " + std::to_string(vecs.size()));
    for (int a = 0; a < 3; ++a) {
      if (!vecs[std::size_t(a)])
        h.fail(*directions, "space directions", "every axis must be spatial (no 'none')");
      glm::dvec3 col = *vecs[std::size_t(a)];
      const double len = glm::length(col);
      if (!finiteVec(col) || !(len > 0.0) || !std::isfinite(len))
        h.fail(*directions, "space directions", "vectors must be finite and non-zero");
      if (ras) col = glm::dvec3(-col.x, -col.y, col.z);
      g.spacing[a] = len;
      g.direction[a] = col / len;
    }
    if (!(std::abs(glm::determinant(g.direction)) > 1e-6))
      h.fail(*directions, "space directions", "the axes are (nearly) parallel");
  }
  if (const Field* f = h.get("space origin")) {
    const auto vecs = parseVectors(h, *f, "space origin");
    if (vecs.size() != 1 || !vecs[0] || !finiteVec(*vecs[0]))
      h.fail(*f, "space origin", "expected one finite vector like (0,0,0)");
    g.origin = *vecs[0];
    if (ras) g.origin = glm::dvec3(-g.origin.x, -g.origin.y, g.origin.z);
  }

  // where the voxels are
  std::filesystem::path dataFile = path;
  std::string where = "data";
  std::uint64_t offset = 0;
  if (const Field* f = h.get("data file")) {
    if (f->value == "LIST" || f->value.find('%') != std::string::npos || splitWords(f->value).size() > 1)
      h.fail(*f, "data file", "multi-file data (LIST or a file-name pattern) is not supported");
    if (f->value.empty()) h.fail(*f, "data file", "the file name is empty");
    dataFile = std::filesystem::path(f->value);
    if (dataFile.is_relative()) dataFile = path.parent_path() / dataFile;
    where = "data file " + dataFile.string();
    // Before anything opens it (line skip below, the gzip reader): a device or a pipe (/dev/zero,
    // /dev/stdin) could block the open or never end. A missing file is reported where it is read.
    std::error_code ec;
    const auto status = std::filesystem::status(dataFile, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
      h.fail(*f, "data file", "not a regular file: " + dataFile.string());
  } else if (!headerEnd) {
    h.fail(0, "the header does not end with a blank line and names no 'data file' (truncated?)");
  } else {
    offset = *headerEnd;
  }

  long long lineSkip = 0, byteSkip = 0;
  if (const Field* f = h.get("line skip")) {
    const auto n = toInteger(f->value);
    if (!n || *n < 0) h.fail(*f, "line skip", "expected a non-negative integer, found '" + f->value + "'");
    lineSkip = *n;
  }
  if (const Field* f = h.get("byte skip")) {
    const auto n = toInteger(f->value);
    if (!n || *n < -1 || *n > (1LL << 53))
      h.fail(*f, "byte skip", "expected an integer >= -1, found '" + f->value + "'");
    byteSkip = *n;
  }
  // Line skip counts lines of the file; byte skip counts bytes of the (decoded) data, and -1 (data at
  // the end of the file) only makes sense for raw data.
  if (byteSkip == -1 && layout.encoding != "raw")
    h.fail(*h.get("byte skip"), "byte skip", "-1 is only allowed with raw encoding");
  if (lineSkip > 0 && byteSkip != -1) {
    std::ifstream in(dataFile, std::ios::binary);
    if (!in) throw util::Error(path.string(), where, "cannot open the data");
    in.seekg(std::streamoff(offset));
    for (long long i = 0; i < lineSkip; ++i) {
      in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
      if (!in)
        throw util::Error(path.string(), where,
                          "the data end before the " + std::to_string(lineSkip) + " lines of 'line skip'");
    }
    offset = std::uint64_t(in.tellg());
  }
  layout.type = type;
  layout.geometry = g;
  layout.bigEndian = bigEndian;
  layout.dataFile = dataFile;
  layout.where = where;
  layout.offset = offset;
  layout.byteSkip = byteSkip;
  return layout;
}

volume::Volume readNrrd(const std::filesystem::path& path) {
  const NrrdLayout l = readNrrdHeader(path);
  if (l.encoding != "raw")
    throw util::Error(path.string(), "line " + std::to_string(l.encodingLine),
                      "encoding '" + l.encoding + "' is not supported by the core reader (raw only; "
                      "tessera's application loaders read gzip)");
  const std::uint64_t offset = l.offset + (l.byteSkip > 0 ? std::uint64_t(l.byteSkip) : 0);
  return readVoxels(l.dataFile, offset, l.byteSkip == -1, l.type, l.geometry, l.bigEndian, path.string(), l.where);
}


void writeNrrd(const std::filesystem::path& path, const volume::Volume& vol, bool detached,
               const util::Progress& progress) {
  const std::string source = path.string();
  const volume::Geometry& g = vol.geometry();
  if (vol.byteSize() != vol.voxelCount() * volume::voxelSize(vol.type()) || vol.voxelCount() == 0)
    throw util::Error(source, "", "cannot write an empty volume");
  std::filesystem::path dataPath = path;
  if (detached) {
    dataPath.replace_extension(".raw");
    if (dataPath == path)
      throw util::Error(source, "", "a detached header may not itself end in .raw (the data go there)");
  }

  std::string header = "NRRD0004\n# Written by Tessera\n";
  const char* typeName = "uint8";
  switch (vol.type()) {
    case volume::VoxelType::UInt8:
      typeName = "uint8";
      break;
    case volume::VoxelType::Int16:
      typeName = "int16";
      break;
    case volume::VoxelType::UInt16:
      typeName = "uint16";
      break;
    case volume::VoxelType::Float32:
      typeName = "float";
      break;
  }
  header += std::string("type: ") + typeName + "\n";
  header += "dimension: 3\n";
  header += "space: left-posterior-superior\n";
  header += "sizes: " + std::to_string(g.dims.x) + " " + std::to_string(g.dims.y) + " " +
            std::to_string(g.dims.z) + "\n";
  header += "space directions:";
  for (int a = 0; a < 3; ++a) {
    header += ' ';
    header += vectorText(g.direction[a] * g.spacing[a]);
  }
  header += "\nkinds: domain domain domain\n";
  header += "endian: little\n";
  header += "encoding: raw\n";
  header += "space origin: " + vectorText(g.origin) + "\n";
  if (detached) header += "data file: " + dataPath.filename().string() + "\n";
  header += "\n";

  // Little-endian on disk whatever the host.
  const std::byte* data = vol.bytes();
  std::vector<std::byte> swapped;
  if (std::endian::native == std::endian::big && volume::voxelSize(vol.type()) > 1) {
    swapped.assign(vol.bytes(), vol.bytes() + vol.byteSize());
    swapBytes(swapped.data(), vol.voxelCount(), volume::voxelSize(vol.type()));
    data = swapped.data();
  }

  // Each file is written beside its final name and renamed into place when complete, so that a failed
  // or cancelled write leaves any earlier file of that name untouched and no partial file behind.
  const std::uint64_t total = vol.byteSize();
  std::uint64_t done = 0;
  const auto writeFile = [&](const std::filesystem::path& file, const std::string& head, bool withData) {
    std::filesystem::path partial = file;
    partial += ".partial-" + std::to_string(::getpid());
    const auto discard = [&] {
      std::error_code ec;
      std::filesystem::remove(partial, ec);
    };
    {
      std::ofstream out(partial, std::ios::binary | std::ios::trunc);
      if (!out) throw util::Error(file.string(), "", "cannot open the file for writing");
      out.write(head.data(), std::streamsize(head.size()));
      constexpr std::uint64_t kChunk = std::uint64_t(16) << 20;
      while (withData && done < total && out) {
        const std::uint64_t n = std::min(kChunk, total - done);
        out.write(reinterpret_cast<const char*>(data + done), std::streamsize(n));
        done += n;
        if (progress && !progress(double(done) / double(total))) {
          out.close();
          discard();
          throw util::Error(file.string(), "", "cancelled");
        }
      }
      out.close();
      if (!out) {
        discard();
        throw util::Error(file.string(), "", "write error (disk full?)");
      }
    }
    std::error_code ec;
    std::filesystem::rename(partial, file, ec);
    if (ec) {
      discard();
      throw util::Error(file.string(), "", "cannot replace the file: " + ec.message());
    }
  };
  if (detached) {
    writeFile(dataPath, "", true);
    writeFile(path, header, false);
  } else {
    writeFile(path, header, true);
  }
  if (progress && total == 0) progress(1.0);
}

}  // namespace tessera::io
