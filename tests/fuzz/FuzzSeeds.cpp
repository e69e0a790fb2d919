// SPDX-License-Identifier: MIT
// tessera-fuzz-seeds OUTDIR: writes small valid inputs for every fuzz target into OUTDIR/<target>/,
// the part of each seed corpus that the shared data cannot give (scripts/fuzz.sh adds the shared
// files). Small on purpose: a fuzzer mutates a 200-byte file far faster than a 64 KiB one, and each
// seed reaches one branch of its parser (every voxel type, either byte order, detached / skipped /
// compressed data, each geometry field). Where a third-party writer exists (VTK's NIfTI and MetaImage
// writers) it writes some of the seeds, so that they are not only what our own writers produce.
#include <OpenImageIO/imageio.h>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "app/io/VolumeLoader.h"
#include "core/io/NrrdVolumeIO.h"
#include "core/io/Scene.h"
#include "core/util/Error.h"
#include "core/volume/Volume.h"
#include "tests/fuzz/RawSpecPrefix.h"
#include "tests/fuzz/ScratchFolder.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMetaImageWriter.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeFile(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw util::Error(p.string(), "", "cannot write the seed");
}

// A small volume with distinct values (so that swapped bytes or a wrong offset change them).
volume::Volume smallVolume(volume::VoxelType type, glm::ivec3 dims) {
  volume::Geometry g;
  g.dims = dims;
  g.spacing = {0.75, 1.25, 2.0};
  g.origin = {-10.5, 20.0, 3.25};
  volume::Volume v(type, g);
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i)
        v.setValue(i, j, k,
                   double((i * 7 + j * 13 + k * 29) % 200) - 50.0 * (type == volume::VoxelType::Int16));
  v.updateRange();
  return v;
}

std::string bytesOf(const volume::Volume& v) {
  return std::string(reinterpret_cast<const char*>(v.bytes()), v.byteSize());
}

std::string swapped(std::string bytes, std::size_t valueSize) {
  for (std::size_t i = 0; i + valueSize <= bytes.size(); i += valueSize)
    std::reverse(bytes.begin() + std::ptrdiff_t(i), bytes.begin() + std::ptrdiff_t(i + valueSize));
  return bytes;
}

// zlib (windowBits 15) or gzip (31) stream of the bytes.
std::string deflated(const std::string& bytes, int windowBits) {
  z_stream z{};
  if (deflateInit2(&z, 9, Z_DEFLATED, windowBits, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw util::Error("zlib init");
  std::string out(deflateBound(&z, uLong(bytes.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = uInt(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  const int status = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (status != Z_STREAM_END) throw util::Error("zlib deflate");
  return out;
}

void nrrdSeeds(const fs::path& core, const fs::path& any) {
  using volume::VoxelType;
  // Our writer: every engine type, a rotated direction.
  int n = 0;
  for (VoxelType t : {VoxelType::UInt8, VoxelType::Int16, VoxelType::UInt16, VoxelType::Float32}) {
    volume::Volume v = smallVolume(t, {3, 2, 2});
    if (t == VoxelType::Int16) v.geometry().direction = glm::dmat3(0, 1, 0, -1, 0, 0, 0, 0, 1);
    const fs::path p = core / ("written-" + std::to_string(n++) + ".nrrd");
    io::writeNrrd(p, v);
    fs::copy_file(p, any / p.filename(), fs::copy_options::overwrite_existing);
  }
  // Hand-written headers for the fields our writer never uses.
  const std::string i16 = bytesOf(smallVolume(VoxelType::Int16, {2, 2, 2}));
  const std::string head = "NRRD0005\n# a comment\ntype: short\ndimension: 3\nsizes: 2 2 2\n";
  const std::vector<std::pair<std::string, std::string>> raw = {
      {"big-endian-spacings",
       head + "endian: big\nencoding: raw\nspacings: 0.5 0.5 2\ncontent:=ct\n\n" + swapped(i16, 2)},
      {"ras-origin", head +
                         "endian: little\nencoding: raw\nspace: RAS\nspace dimension: 3\n"
                         "space directions: (1,0,0) (0,1,0) (0,0,2.5)\nspace origin: (10,-20,30)\n\n" +
                         i16},
      {"byte-skip-end", head + "endian: little\nencoding: raw\nbyte skip: -1\n\n" + "junk" + i16},
      {"byte-skip", head + "endian: little\nencoding: raw\nbyteskip: 3\n\n" + "abc" + i16},
      {"line-skip", head + "endian: little\nencoding: raw\nline skip: 1\n\n" + "one line\n" + i16},
      {"uint8-no-endian", "NRRD0001\ntype: uchar\ndimension: 3\nsizes: 2 1 3\nencoding: raw\n\nabcdef"},
      {"gzip", head + "endian: little\nencoding: gzip\n\n" + deflated(i16, 31)},
  };
  for (const auto& [name, text] : raw) {
    if (name != "gzip") writeFile(core / (name + ".nrrd"), text);
    writeFile(any / (name + ".nrrd"), text);
  }
  writeFile(any / "gzip-byte-skip.nrrd",
            head + "endian: big\nencoding: gz\nbyte skip: 4\n\n" + deflated("skip" + swapped(i16, 2), 31));
  writeFile(any / "zlib-float.nrrd",
            "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 1\nendian: little\nencoding: gzip\n\n" +
                deflated(bytesOf(smallVolume(VoxelType::Float32, {2, 2, 1})), 15));
}

void metaImageSeeds(const fs::path& dir) {
  using volume::VoxelType;
  const std::string head =
      "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementSpacing = 0.5 0.5 1.5\n"
      "Offset = -1 2 3.5\nTransformMatrix = 0 1 0 1 0 0 0 0 1\n";
  const std::string i16 = bytesOf(smallVolume(VoxelType::Int16, {2, 2, 2}));
  // Every element type, uncompressed (the value bytes need not be meaningful for the parser).
  for (const char* type : {"MET_UCHAR", "MET_CHAR", "MET_USHORT", "MET_SHORT", "MET_UINT", "MET_INT",
                           "MET_FLOAT", "MET_DOUBLE"}) {
    const std::size_t size = std::string(type).find("CHAR") != std::string::npos    ? 1
                             : std::string(type).find("SHORT") != std::string::npos ? 2
                             : std::string(type) == "MET_DOUBLE"                    ? 8
                                                                                    : 4;
    std::string data(8 * size, '\0');
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = char(i * 37 + 5);
    writeFile(dir / (std::string("type-") + type + ".mha"),
              head + "ElementType = " + type + "\nElementDataFile = LOCAL\n" + data);
  }
  writeFile(dir / "msb.mha",
            head + "BinaryDataByteOrderMSB = True\nElementType = MET_SHORT\nElementDataFile = LOCAL\n" +
                swapped(i16, 2));
  writeFile(
      dir / "compressed.mha",
      head + "CompressedData = True\nElementType = MET_SHORT\nElementDataFile = LOCAL\n" + deflated(i16, 15));
  writeFile(dir / "header-size.mha",
            head + "HeaderSize = -1\nElementType = MET_SHORT\nElementDataFile = input.mha\n" + i16);
  writeFile(dir / "2d.mha",
            "ObjectType = Image\nNDims = 2\nDimSize = 3 2\nElementSize = 1 1\nPosition = 0 0\n"
            "Rotation = 1 0 0 1\nElementNumberOfChannels = 1\nElementType = MET_UCHAR\nElementDataFile = "
            "LOCAL\nabcdef");
  // VTK's writer (attached data; compressed and not).
  for (const bool compress : {false, true}) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(3, 2, 2);
    image->SetSpacing(0.5, 1.0, 2.0);
    image->AllocateScalars(VTK_SHORT, 1);
    auto* p = static_cast<short*>(image->GetScalarPointer());
    for (int i = 0; i < 12; ++i) p[i] = short(i * 100 - 300);
    const fs::path file = dir / (compress ? "vtk-compressed.mha" : "vtk.mha");
    auto writer = vtkSmartPointer<vtkMetaImageWriter>::New();
    writer->SetInputData(image);
    writer->SetFileName(file.c_str());
    writer->SetCompression(compress);
    writer->Write();
  }
}

void niftiSeeds(const fs::path& dir) {
  int n = 0;
  for (const int type : {VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_FLOAT, VTK_DOUBLE}) {
    for (const char* ext : {".nii", ".nii.gz"}) {
      auto image = vtkSmartPointer<vtkImageData>::New();
      image->SetDimensions(3, 2, 2);
      image->SetSpacing(0.8, 0.8, 2.5);
      image->SetOrigin(-5, 10, 0);
      image->AllocateScalars(type, 1);
      for (int i = 0; i < 12; ++i) image->GetPointData()->GetScalars()->SetComponent(i, 0, double(i * 9));
      const fs::path file = dir / ("vtk-" + std::to_string(n++) + ext);
      auto writer = vtkSmartPointer<vtkNIFTIImageWriter>::New();
      writer->SetInputData(image);
      writer->SetFileName(file.c_str());
      if (type == VTK_SHORT) {
        writer->SetRescaleSlope(0.5);
        writer->SetRescaleIntercept(-1024);
      }
      writer->Write();
    }
  }
}

// TIFF (one page and multi-page, every pixel type the stack reader maps) and PNG, through OpenImageIO.
void stackSeeds(const fs::path& dir) {
  struct Kind {
    const char* name;
    OIIO::TypeDesc type;
    int pages;
  };
  for (const Kind& k :
       {Kind{"u8-pages.tif", OIIO::TypeDesc::UINT8, 3}, Kind{"u16.tif", OIIO::TypeDesc::UINT16, 1},
        Kind{"i16-pages.tif", OIIO::TypeDesc::INT16, 2}, Kind{"f32.tif", OIIO::TypeDesc::FLOAT, 1},
        Kind{"u8.png", OIIO::TypeDesc::UINT8, 1}}) {
    const fs::path file = dir / k.name;
    OIIO::ImageSpec spec(4, 3, 1, k.type);
    if (std::string(k.name).find(".tif") != std::string::npos) spec.attribute("compression", "zip");
    std::vector<float> pixels(12);
    for (int i = 0; i < 12; ++i) pixels[std::size_t(i)] = float(i) / 12.0f;
    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) throw util::Error(file.string(), "", "OpenImageIO cannot write it: " + OIIO::geterror());
    for (int page = 0; page < k.pages; ++page) {
      if (!out->open(file.string(), spec,
                     page == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage) ||
          !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()))
        throw util::Error(file.string(), "", "OpenImageIO: " + out->geterror());
    }
    out->close();
  }
}

void rawSeeds(const fs::path& dir) {
  const glm::ivec3 dims{3, 2, 2};
  for (const char* type : fuzz::kRawTypeNames) {
    if (std::string(type) == "c64") continue;  // the unknown type: every seed with it is refused
    const std::size_t size = std::string(type).find('8') != std::string::npos && std::string(type) != "f64"
                                 ? 1
                             : std::string(type).find("16") != std::string::npos ? 2
                             : std::string(type) == "f64"                        ? 8
                                                                                 : 4;
    std::string data(12 * size, '\0');
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = char(i * 41 + 3);
    for (const bool big : {false, true}) {
      const auto prefix = fuzz::rawSpecPrefix(dims, type, big, big ? 5 : 0);
      std::string seed(prefix.begin(), prefix.end());
      seed += (big ? std::string("hdr!!") : std::string()) + data;
      writeFile(dir / (std::string(type) + (big ? "-big" : "-little") + ".seed"), seed);
    }
  }
}

void sceneSeeds(const fs::path& dir) {
  // Relative paths: the scene target resolves them in its scratch folder, which has these files and
  // the folder "series" (SceneFuzzer.cpp).
  const std::vector<std::pair<std::string, std::string>> scenes = {
      {"minimal", R"({"volume": {"fixture": "sphere"}})"},
      {"nrrd-fit", R"({"version": 1, "volume": {"path": "volume.nrrd"},
 "transfer": {"color": [[-1000, 0, 0, 0], [300, 0.9, 0.8, 0.6]], "opacity": [[150, 0], [400, 0.6]], "gradientOpacity": [[0, 0], [50, 1]]},
 "shading": {"enabled": true, "ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "power": 10},
 "interpolation": "nearest", "blend": "maximum", "sampleDistance": 0.5, "jitter": true, "opacityUnitDistance": 2.0, "terminationThreshold": 0.95,
 "camera": {"fit": "left", "zoom": 1.5, "azimuth": 30, "elevation": -10, "parallel": true, "viewAngle": 20},
 "image": {"width": 64, "height": 48}, "crop": {"min": [0, 0, 1], "max": [10, 10, 5]},
 "engine": {"brickSize": 16, "entryPoints": false, "cellCache": false, "brickSkipping": false, "gradientCache": false,
            "earlyTermination": false, "threads": 2, "subsample": 2}})"},
      {"raw-camera",
       R"({"volume": {"path": "volume.raw", "format": "raw", "dims": [4, 3, 2], "type": "uint16", "endian": "big",
 "offset": 16, "spacing": [0.5, 0.5, 1.25], "origin": [1, -2, 3.5]},
 "camera": {"position": [0, -500, 0], "focalPoint": [0, 0, 0], "viewUp": [0, 0, 1], "viewAngle": 30, "parallelScale": 100,
            "parallel": false, "windowCenter": [0.1, -0.2]},
 "clipPlanes": [{"point": [0, 0, 0], "normal": [0, 1, 0]}], "blend": "average",
 "volumeTransform": [1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})"},
      {"nifti", R"({"volume": {"path": "volume.nii.gz"}, "camera": {"fit": "superior"}})"},
      {"metaimage", R"({"volume": {"path": "volume.mha", "format": "metaimage"}})"},
      {"dicom-folder",
       R"({"volume": {"path": "series", "series": "1.2.840.113619.2.55.3"}, "blend": "maximum"})"},
      {"dicom-file", R"({"volume": {"path": "volume.dcm", "format": "dicom"}})"},
      {"stack", R"({"volume": {"path": "series", "format": "stack", "spacing": [0.5, 0.5, 1]}})"},
      {"raw-float64",
       R"({"volume": {"path": "volume.raw", "dims": [2, 2, 2], "type": "float64", "endian": "big"}})"},
      {"lighting", R"({"volume": {"fixture": "sphere"}, "shading": {"enabled": true},
 "lighting": {"ambient": [0.2, 0.3, 0.4], "twoSided": false, "lights": [{"type": "headlight", "color": [0.5, 0.5, 0.5]},
   {"type": "directional", "direction": [1, 2, 3], "diffuseColor": [1, 0, 0], "specularColor": [0, 0, 1], "intensity": 2},
   {"type": "positional", "position": [10, 20, 30], "direction": [0, 0, -1], "coneAngle": 15, "exponent": 3,
    "attenuation": [1, 0.01, 0.001]}]}})"},
      {"fixture-params", R"({"volume": {"fixture": "marschner-lobb", "dims": [16, 16, 16], "type": "float32",
 "spacing": [1, 1, 2], "origin": [0, 0, 0], "params": {"fm": 6, "alpha": 0.25}}, "blend": "minimum"})"},
  };
  for (const auto& [name, text] : scenes) writeFile(dir / (name + ".json"), text);
}

// Every seed must be accepted, read the way its target reads it (file name included): a refused seed
// would only exercise the first refusal it reaches. Returns the number refused.
int refusedSeeds(const fs::path& out) {
  const fuzz::ScratchFolder& scratch = fuzz::ScratchFolder::get();
  for (const char* name : {"volume.nrrd", "volume.raw", "volume.nii.gz", "volume.mha", "volume.dcm"})
    scratch.write(name, nullptr, 0);
  fs::create_directories(scratch.path() / "series");
  int refused = 0;
  for (const auto& dir : fs::directory_iterator(out)) {
    const std::string target = dir.path().filename().string();
    for (const auto& file : fs::directory_iterator(dir.path())) {
      const std::string bytes = readFile(file.path());
      const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
      try {
        if (target == "scene")
          io::parseScene(bytes, file.path().string(), scratch.path());
        else if (target == "nrrd")
          io::readNrrd(scratch.write("input.nrrd", data, bytes.size()));
        else if (target == "nrrd-any")
          loaders::readNrrdAnyEncoding(scratch.write("input.nrrd", data, bytes.size()));
        else if (target == "metaimage")
          loaders::readMetaImage(scratch.write("input.mha", data, bytes.size()));
        else if (target == "nifti")
          loaders::readNifti(scratch.write("input.nii.gz", data, bytes.size()));
        else if (target == "stack")
          loaders::readImageStack(scratch.write("input.tif", data, bytes.size()), glm::dvec3(1.0));
        else if (target == "raw")
          loaders::readRawFile(
              scratch.write("input.raw", data + fuzz::kRawSpecBytes, bytes.size() - fuzz::kRawSpecBytes),
              fuzz::rawSpecFromPrefix(data));
      } catch (const util::Error& e) {
        std::cerr << "tessera-fuzz-seeds: seed " << file.path() << " is refused: " << e.what() << "\n";
        ++refused;
      }
    }
  }
  return refused;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: tessera-fuzz-seeds OUTDIR (writes OUTDIR/<target>/ seed files)\n";
    return 2;
  }
  const fs::path out = argv[1];
  try {
    for (const char* target : {"scene", "nrrd", "nrrd-any", "metaimage", "nifti", "raw", "stack"})
      fs::create_directories(out / target);
    sceneSeeds(out / "scene");
    nrrdSeeds(out / "nrrd", out / "nrrd-any");
    metaImageSeeds(out / "metaimage");
    niftiSeeds(out / "nifti");
    rawSeeds(out / "raw");
    stackSeeds(out / "stack");
    if (refusedSeeds(out) > 0) return 1;
  } catch (const std::exception& e) {
    std::cerr << "tessera-fuzz-seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
