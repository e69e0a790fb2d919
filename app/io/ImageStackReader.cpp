// SPDX-License-Identifier: MIT
// Image stacks through OpenImageIO: a folder of greyscale slice images (sorted by natural name order,
// so slice2 comes before slice10) or one multi-page TIFF (its pages in file order). Every slice must be
// one channel of the same size and pixel type: 8-bit -> u8, 16-bit unsigned -> u16, 16-bit signed ->
// i16, anything else -> f32. Spacing is the caller's (the files do not carry it reliably).
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "app/io/VolumeLoader.h"
#include "core/io/RawVolumeIO.h"
#include "core/util/Error.h"

namespace tessera::loaders {
namespace {

namespace fs = std::filesystem;
namespace oiio = OIIO;

bool isSliceImage(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".tif" || ext == ".tiff" || ext == ".png" || ext == ".pgm" || ext == ".bmp" || ext == ".jpg" ||
         ext == ".jpeg";
}

// Natural order: runs of digits compare by value, everything else by character.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit((unsigned char)a[i]) && std::isdigit((unsigned char)b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit((unsigned char)a[ie])) ++ie;
      while (je < b.size() && std::isdigit((unsigned char)b[je])) ++je;
      const std::string na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      const std::string ta = na.substr(std::min(na.find_first_not_of('0'), na.size()));
      const std::string tb = nb.substr(std::min(nb.find_first_not_of('0'), nb.size()));
      if (ta.size() != tb.size()) return ta.size() < tb.size();
      if (ta != tb) return ta < tb;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

volume::VoxelType typeFor(const oiio::TypeDesc& t) {
  if (t == oiio::TypeDesc::UINT8) return volume::VoxelType::UInt8;
  if (t == oiio::TypeDesc::UINT16) return volume::VoxelType::UInt16;
  if (t == oiio::TypeDesc::INT16) return volume::VoxelType::Int16;
  return volume::VoxelType::Float32;
}

oiio::TypeDesc oiioType(volume::VoxelType t) {
  switch (t) {
    case volume::VoxelType::UInt8: return oiio::TypeDesc::UINT8;
    case volume::VoxelType::UInt16: return oiio::TypeDesc::UINT16;
    case volume::VoxelType::Int16: return oiio::TypeDesc::INT16;
    case volume::VoxelType::Float32: return oiio::TypeDesc::FLOAT;
  }
  return oiio::TypeDesc::FLOAT;
}

// One slice: (file, subimage).
struct Slice {
  fs::path file;
  int subimage = 0;
};

std::vector<Slice> listSlices(const fs::path& path) {
  std::vector<Slice> slices;
  if (fs::is_directory(path)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(path))
      if (e.is_regular_file() && isSliceImage(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end(),
              [](const fs::path& a, const fs::path& b) { return naturalLess(a.filename().string(), b.filename().string()); });
    for (const auto& f : files) slices.push_back({f, 0});
    if (slices.empty()) throw util::Error(path.string(), "", "the folder holds no slice images (.tif, .png, .pgm, ...)");
    return slices;
  }
  auto in = oiio::ImageInput::open(path.string());
  if (!in) throw util::Error(path.string(), "", "not an image OpenImageIO can read (" + oiio::geterror() + ")");
  for (int s = 0; in->seek_subimage(s, 0); ++s) slices.push_back({path, s});
  return slices;
}

}  // namespace

volume::Volume readImageStack(const std::filesystem::path& path, const glm::dvec3& spacing, const Progress& progress) {
  const std::vector<Slice> slices = listSlices(path);
  volume::Volume v;
  oiio::ImageSpec first;
  for (std::size_t z = 0; z < slices.size(); ++z) {
    const Slice& s = slices[z];
    const std::string name = s.file.string() + (s.subimage ? " (page " + std::to_string(s.subimage + 1) + ")" : "");
    auto in = oiio::ImageInput::open(s.file.string());
    if (!in || !in->seek_subimage(s.subimage, 0))
      throw util::Error(name, "", "cannot be read as an image (" + oiio::geterror() + ")");
    const oiio::ImageSpec& spec = in->spec();
    if (spec.nchannels != 1)
      throw util::Error(name, "channels",
                        "has " + std::to_string(spec.nchannels) + " channels; slices must be greyscale (one channel)");
    if (z == 0) {
      first = spec;
      volume::Geometry g;
      g.dims = glm::ivec3(spec.width, spec.height, int(slices.size()));
      g.spacing = spacing;
      io::checkedVoxelCount(g.dims, name, "size");  // what the headers claim: at most 2^36 voxels
      // A tiny file that claims a huge image is damaged: no image codec OpenImageIO reads for
      // greyscale slices compresses beyond deflate's 1032:1 (checked before the memory is taken).
      std::uint64_t fileBytes = 0;
      for (const Slice& t : slices)
        if (t.subimage == 0) fileBytes += std::uint64_t(std::filesystem::file_size(t.file));
      const std::uint64_t claimed = std::uint64_t(g.voxelCount()) * volume::voxelSize(typeFor(spec.format));
      if (claimed / 1032 > fileBytes)
        throw util::Error(name, "size",
                          "the headers claim " + std::to_string(claimed) + " bytes of pixels, more than " +
                              std::to_string(fileBytes) + " bytes of files can hold");
      v = volume::Volume(typeFor(spec.format), g, volume::Volume::Uninitialized{});
    } else if (spec.width != first.width || spec.height != first.height || spec.format != first.format) {
      throw util::Error(name, "size",
                        "is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " " + spec.format.c_str() +
                            ", the first slice is " + std::to_string(first.width) + "x" + std::to_string(first.height) +
                            " " + first.format.c_str());
    }
    const std::size_t sliceBytes = std::size_t(spec.width) * spec.height * volume::voxelSize(v.type());
    if (!in->read_image(s.subimage, 0, 0, 1, oiioType(v.type()), v.bytes() + z * sliceBytes))
      throw util::Error(name, "", "the pixels could not be read (" + in->geterror() + ")");
    if (progress && !progress(double(z + 1) / double(slices.size()))) throw util::Error(path.string(), "", "cancelled");
  }
  v.updateRange();
  return v;
}

}  // namespace tessera::loaders
