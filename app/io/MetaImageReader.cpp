// SPDX-License-Identifier: MIT
// MetaImage (.mha with the voxels after the header, .mhd with ElementDataFile naming them): our own
// header parser; raw voxels through readRawFile (every element type, either byte order), compressed
// ones (CompressedData = True, zlib) through the streamed inflater for the engine's own types.
//
// Geometry: ElementSpacing (or ElementSize), Offset (or Origin / Position), TransformMatrix (or Rotation /
// Orientation) whose k-th row of three numbers is the direction of index axis k, as ITK writes it. World
// coordinates are taken as LPS, ITK's physical space (AnatomicalOrientation is informational).
#include <algorithm>
#include <bit>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include "app/io/Inflate.h"
#include "app/io/VolumeLoader.h"
#include "core/io/RawVolumeIO.h"
#include "core/util/Error.h"

namespace tessera::loaders {
namespace {

namespace fs = std::filesystem;

struct Header {
  std::map<std::string, std::string> fields;  // key (lower case) -> value
  std::uint64_t end = 0;                       // bytes up to and including the ElementDataFile line
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

Header readHeader(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw util::Error(path.string(), "", "cannot open the file");
  Header h;
  std::string line;
  while (std::getline(in, line)) {
    h.end += line.size() + 1;
    if (h.end > (std::uint64_t(1) << 16))
      throw util::Error(path.string(), "", "no ElementDataFile line in the first 64 KiB (not a MetaImage header?)");
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      if (trim(line).empty()) continue;
      throw util::Error(path.string(), "", "expected 'Key = Value', found '" + line.substr(0, 60) + "'");
    }
    const std::string key = lower(trim(line.substr(0, eq)));
    h.fields[key] = trim(line.substr(eq + 1));
    if (key == "elementdatafile") return h;
  }
  throw util::Error(path.string(), "ElementDataFile", "missing (the header must end with it)");
}

const std::string* field(const Header& h, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (auto it = h.fields.find(lower(n)); it != h.fields.end()) return &it->second;
  return nullptr;
}

std::vector<double> numbers(const std::string& source, const char* key, const std::string& value, std::size_t n) {
  std::istringstream s(value);
  std::vector<double> out;
  double v;
  while (s >> v) out.push_back(v);
  if (out.size() != n || !s.eof())
    throw util::Error(source, key, "expected " + std::to_string(n) + " numbers, found '" + value + "'");
  return out;
}

bool boolean(const std::string& source, const char* key, const std::string& value) {
  const std::string v = lower(value);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  throw util::Error(source, key, "expected True or False, found '" + value + "'");
}

std::string elementType(const std::string& source, const std::string& met) {
  static const std::map<std::string, std::string> types = {
      {"MET_UCHAR", "u8"}, {"MET_CHAR", "i8"}, {"MET_USHORT", "u16"}, {"MET_SHORT", "i16"},
      {"MET_UINT", "u32"}, {"MET_INT", "i32"}, {"MET_FLOAT", "f32"},  {"MET_DOUBLE", "f64"}};
  const auto it = types.find(met);
  if (it == types.end())
    throw util::Error(source, "ElementType",
                      "'" + met + "' is not supported (MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, MET_UINT, "
                                  "MET_INT, MET_FLOAT, MET_DOUBLE)");
  return it->second;
}


}  // namespace

volume::Volume readMetaImage(const std::filesystem::path& path, const Progress& progress) {
  const std::string source = path.string();
  const Header h = readHeader(path);
  if (const std::string* t = field(h, {"ObjectType"}); t && lower(*t) != "image")
    throw util::Error(source, "ObjectType", "is '" + *t + "', not an Image");
  const std::string* ndimsText = field(h, {"NDims"});
  if (!ndimsText) throw util::Error(source, "NDims", "missing");
  // Compared as a double: converting an out-of-range value such as 1e300 to int is undefined.
  const double ndimsValue = numbers(source, "NDims", *ndimsText, 1)[0];
  if (ndimsValue != 2.0 && ndimsValue != 3.0)
    throw util::Error(source, "NDims", "is " + *ndimsText + "; Tessera loads 2- and 3-dimensional images");
  const int ndims = int(ndimsValue);
  const std::string* dimText = field(h, {"DimSize"});
  if (!dimText) throw util::Error(source, "DimSize", "missing");
  const std::vector<double> dims = numbers(source, "DimSize", *dimText, std::size_t(ndims));
  if (const std::string* c = field(h, {"ElementNumberOfChannels"}); c && trim(*c) != "1")
    throw util::Error(source, "ElementNumberOfChannels", "is " + *c + "; a volume needs one channel per voxel");
  const std::string* typeText = field(h, {"ElementType"});
  if (!typeText) throw util::Error(source, "ElementType", "missing");

  RawSpec spec;
  spec.type = elementType(source, *typeText);
  for (int a = 0; a < ndims; ++a) {
    if (!(dims[std::size_t(a)] >= 1.0) || dims[std::size_t(a)] != std::floor(dims[std::size_t(a)]) ||
        dims[std::size_t(a)] > 2147483647.0)
      throw util::Error(source, "DimSize", "expected positive integers, found '" + *dimText + "'");
    spec.dims[a] = int(dims[std::size_t(a)]);
  }
  if (const std::string* s = field(h, {"ElementSpacing", "ElementSize"})) {
    const auto v = numbers(source, "ElementSpacing", *s, std::size_t(ndims));
    for (int a = 0; a < ndims; ++a) spec.spacing[a] = v[std::size_t(a)];
  }
  if (const std::string* s = field(h, {"Offset", "Origin", "Position"})) {
    const auto v = numbers(source, "Offset", *s, std::size_t(ndims));
    for (int a = 0; a < ndims; ++a) spec.origin[a] = v[std::size_t(a)];
  }
  glm::dmat3 direction(1.0);
  if (const std::string* s = field(h, {"TransformMatrix", "Rotation", "Orientation"})) {
    const auto v = numbers(source, "TransformMatrix", *s, std::size_t(ndims * ndims));
    for (int axis = 0; axis < ndims; ++axis)
      for (int r = 0; r < ndims; ++r) direction[axis][r] = v[std::size_t(axis * ndims + r)];
    if (!(std::abs(glm::determinant(direction)) > 1e-6))
      throw util::Error(source, "TransformMatrix", "the axes are (nearly) parallel: '" + *s + "'");
  }
  if (const std::string* s = field(h, {"BinaryDataByteOrderMSB", "ElementByteOrderMSB"}))
    spec.bigEndian = boolean(source, "BinaryDataByteOrderMSB", *s);
  const bool compressed = field(h, {"CompressedData"}) && boolean(source, "CompressedData", *field(h, {"CompressedData"}));

  // Where the voxels are.
  const std::string& dataName = *field(h, {"ElementDataFile"});
  fs::path dataFile = path;
  long long headerSize = 0;
  if (const std::string* s = field(h, {"HeaderSize"})) {
    const double value = numbers(source, "HeaderSize", *s, 1)[0];
    // Checked before the conversion, which is undefined for values out of range (1e300).
    if (!(value >= -1.0 && value <= 9007199254740992.0))
      throw util::Error(source, "HeaderSize", "expected -1 or a byte count, found '" + *s + "'");
    headerSize = (long long)value;
  }
  if (lower(dataName) == "local") {
    spec.headerOffset = h.end;
  } else if (lower(dataName).rfind("list", 0) == 0 || dataName.find('%') != std::string::npos ||
             dataName.find(' ') != std::string::npos) {
    throw util::Error(source, "ElementDataFile", "multi-file data ('" + dataName + "') is not supported");
  } else {
    dataFile = fs::path(dataName);
    if (dataFile.is_relative()) dataFile = path.parent_path() / dataFile;
    if (headerSize > 0) spec.headerOffset = std::uint64_t(headerSize);
  }
  const std::uint64_t voxels = io::checkedVoxelCount(spec.dims, source, "DimSize");
  if (headerSize == -1) {
    std::error_code ec;
    const std::uint64_t size = fs::file_size(dataFile, ec);
    if (ec) throw util::Error(source, "ElementDataFile", "cannot read " + dataFile.string());
    const std::uint64_t bytes = voxels * rawTypeInfo(spec.type, source).size;
    if (size < bytes) throw util::Error(source, "HeaderSize", "the data file is smaller than the voxels");
    spec.headerOffset = size - bytes;
  }

  volume::Volume v;
  if (!compressed) {
    v = readRawFile(dataFile, spec, progress);
  } else {
    const RawTypeInfo& info = rawTypeInfo(spec.type, source);
    if (!info.native)
      throw util::Error(source, "ElementType", "compressed " + *typeText + " data are not supported (uncompressed are)");
    const volume::VoxelType type = info.target;
    volume::Geometry g;
    g.dims = spec.dims;
    g.spacing = spec.spacing;
    g.origin = spec.origin;
    std::error_code ec;
    if (!fs::is_regular_file(dataFile, ec))  // a device or a pipe could block the open or never end
      throw util::Error(source, "ElementDataFile", "not a regular file: " + dataFile.string());
    std::ifstream in(dataFile, std::ios::binary);
    if (!in) throw util::Error(source, "ElementDataFile", "cannot open " + dataFile.string());
    in.seekg(0, std::ios::end);
    const std::uint64_t size = std::uint64_t(in.tellg());
    in.seekg(std::streamoff(spec.headerOffset));
    checkInflatable(size - std::min(size, spec.headerOffset), voxels * volume::voxelSize(type), source,
                    "data");
    v = volume::Volume(type, g, volume::Volume::Uninitialized{});
    const std::uint64_t got = inflateInto(in, size - std::min(size, spec.headerOffset), 0, v.bytes(), v.byteSize(),
                                          source, "data", progress);
    if (got != v.byteSize())
      throw util::Error(source, "data", "expected " + std::to_string(v.byteSize()) + " bytes of voxels after decoding, found " +
                                            std::to_string(got));
    if (spec.bigEndian != (std::endian::native == std::endian::big))
      io::swapBytes(v.bytes(), v.voxelCount(), volume::voxelSize(v.type()));
    v.updateRange();
  }
  v.geometry().direction = direction;
  return v;
}

}  // namespace tessera::loaders
