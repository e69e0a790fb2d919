// SPDX-License-Identifier: MIT
// NIfTI-1 (.nii, .nii.gz) through VTK's vtkNIFTIImageReader: voxels, then the patient geometry from the
// sform (preferred when its code is set) or the qform, converted from NIfTI's RAS to Tessera's LPS
// (x and y negated), and the rescale slope / intercept applied (float voxels when they change values).
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>

#include "app/io/VolumeLoader.h"
#include "core/util/Error.h"
#include "plugins/RenderingTessera/TesseraVtkBridge.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNIFTIImageHeader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

namespace tessera::loaders {
namespace {

// Index-to-LPS placement of the reader's output from the chosen form matrix (which maps VTK data
// coordinates, origin + index * spacing, to RAS).
void placeInLps(vtkImageData* image, vtkMatrix4x4* form) {
  double spacing[3], origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  double direction[9], lpsOrigin[3];
  for (int r = 0; r < 3; ++r) {
    const double flip = r < 2 ? -1.0 : 1.0;
    lpsOrigin[r] = flip * (form->GetElement(r, 0) * origin[0] + form->GetElement(r, 1) * origin[1] +
                           form->GetElement(r, 2) * origin[2] + form->GetElement(r, 3));
    for (int c = 0; c < 3; ++c) direction[r * 3 + c] = flip * form->GetElement(r, c);
  }
  // The form's columns may carry a residual scale (sform): move it into the spacing.
  for (int c = 0; c < 3; ++c) {
    const double len = std::sqrt(direction[c] * direction[c] + direction[3 + c] * direction[3 + c] +
                                 direction[6 + c] * direction[6 + c]);
    if (!(len > 0.0)) throw util::Error("<nifti>", "orientation", "the orientation matrix has a zero column");
    for (int r = 0; r < 3; ++r) direction[r * 3 + c] /= len;
    spacing[c] *= len;
  }
  image->SetSpacing(spacing);
  image->SetOrigin(lpsOrigin);
  image->SetDirectionMatrix(direction);
}

// Collects what a VTK reader reports through vtkErrorMacro (ErrorEvent), so that a file it could only
// read in part is refused instead of coming back half-loaded.
struct ReaderErrors {
  std::string message;
  static void onError(vtkObject*, unsigned long, void* clientData, void* callData) {
    auto* self = static_cast<ReaderErrors*>(clientData);
    if (self->message.empty() && callData) self->message = static_cast<const char*>(callData);
    if (self->message.empty()) self->message = "the reader reported an error";
  }
};

// VTK 9.1's reader believes the header: a data type missing from its table makes it read past the
// table (a crash, or a garbage voxel type and size), and it allocates what dim[] announces before it
// reads a byte. So the header is checked here first: the NIfTI-1 single-file magic, a data type VTK
// knows, 1..7 dimensions of at least 1, vox_offset after the header, and a file that can hold the
// voxels (gzip: deflate expands at most 1032:1).
void checkHeader(const std::filesystem::path& path, const std::string& source) {
  unsigned char h[348];
  gzFile file = gzopen(path.c_str(), "rb");  // plain and gzip files alike, as VTK reads them
  if (!file) throw util::Error(source, "", "cannot open the file");
  const int got = gzread(file, h, sizeof h);
  gzclose(file);
  if (got != int(sizeof h)) throw util::Error(source, "header", "shorter than a NIfTI-1 header (348 bytes)");
  std::int32_t size;
  std::memcpy(&size, h, 4);
  const bool swap = size != 348;
  if (swap && __builtin_bswap32(std::uint32_t(size)) != 348)
    throw util::Error(source, "sizeof_hdr", "not a NIfTI-1 header (sizeof_hdr is not 348)");
  const auto i16 = [&](int at) {
    std::uint16_t v;
    std::memcpy(&v, h + at, 2);
    return int(std::int16_t(swap ? __builtin_bswap16(v) : v));
  };
  const auto f32 = [&](int at) {
    std::uint32_t v;
    std::memcpy(&v, h + at, 4);
    if (swap) v = __builtin_bswap32(v);
    float f;
    std::memcpy(&f, &v, 4);
    return double(f);
  };
  if (std::memcmp(h + 344, "n+1", 4) != 0)
    throw util::Error(source, "magic",
                      "not a single-file NIfTI-1 image (no 'n+1' magic; Analyze 7.5 is not read)");
  // NIfTI data type -> bits per voxel, for the types VTK 9.1's reader maps.
  static const std::map<int, int> kBits = {{2, 8},   {4, 16},     {8, 32},   {16, 32},   {64, 64},
                                           {256, 8}, {512, 16},   {768, 32}, {1024, 64}, {1280, 64},
                                           {32, 64}, {1792, 128}, {128, 24}, {2304, 32}};
  const auto bits = kBits.find(i16(70));
  if (bits == kBits.end())
    throw util::Error(source, "datatype", "unknown NIfTI data type " + std::to_string(i16(70)));
  const int ndim = i16(40);
  if (ndim < 1 || ndim > 7)
    throw util::Error(source, "dim", "dim[0] must be 1..7, is " + std::to_string(ndim));
  std::uint64_t voxels = 1;
  for (int d = 1; d <= ndim; ++d) {
    const int n = i16(40 + 2 * d);
    if (n < 1) throw util::Error(source, "dim", "dim[" + std::to_string(d) + "] must be at least 1");
    voxels *= std::uint64_t(n);  // each factor is below 2^15: the check after each step prevents overflow
    if (voxels > (std::uint64_t(1) << 40)) throw util::Error(source, "dim", "more than 2^40 voxels");
  }
  const double voxOffset = f32(108);
  if (!(voxOffset >= 348.0 && voxOffset <= 9007199254740992.0))
    throw util::Error(source, "vox_offset", "must lie after the 348-byte header");
  std::ifstream raw(path, std::ios::binary | std::ios::ate);
  const std::uint64_t fileBytes = std::uint64_t(raw.tellg());
  raw.seekg(0);
  unsigned char magic[2] = {0, 0};
  raw.read(reinterpret_cast<char*>(magic), 2);
  const bool gzip = magic[0] == 0x1f && magic[1] == 0x8b;
  const std::uint64_t need = std::uint64_t(voxOffset) + voxels * std::uint64_t(bits->second) / 8;
  if (gzip ? need / 1032 > fileBytes : need > fileBytes)
    throw util::Error(source, "dim",
                      "the header announces " + std::to_string(need) + " bytes, the file " +
                          (gzip ? "cannot hold them compressed" : "has " + std::to_string(fileBytes)));
}

}  // namespace

volume::Volume readNifti(const std::filesystem::path& path, const Progress& progress) {
  const std::string source = path.string();
  auto reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
  if (!reader->CanReadFile(source.c_str()))
    throw util::Error(source, "", "not a NIfTI-1 file (no valid header)");
  checkHeader(path, source);
  reader->SetFileName(source.c_str());
  ReaderErrors errors;
  auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
  observer->SetCallback(&ReaderErrors::onError);
  observer->SetClientData(&errors);
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->Update();
  if (!errors.message.empty()) {
    // VTK's message starts with its own source location; keep the part after the last ": ".
    std::string why = errors.message;
    if (const std::size_t at = why.rfind("): "); at != std::string::npos) why = why.substr(at + 3);
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    throw util::Error(source, "data", "the file could not be read completely (" + why + ")");
  }
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  int dims[3] = {0, 0, 0};
  if (image) image->GetDimensions(dims);
  if (!scalars || dims[0] < 1 || dims[1] < 1 || dims[2] < 1 ||
      scalars->GetNumberOfTuples() != vtkIdType(dims[0]) * dims[1] * dims[2])
    throw util::Error(source, "data", "the voxels could not be read (truncated or corrupt file?)");
  if (scalars->GetNumberOfComponents() != 1)
    throw util::Error(source, "data", "the image has " + std::to_string(scalars->GetNumberOfComponents()) +
                                          " components per voxel (RGB or a vector field), not a scalar volume");
  if (reader->GetTimeDimension() > 1)
    throw util::Error(source, "dim", "the file holds " + std::to_string(reader->GetTimeDimension()) +
                                         " volumes (a time series); Tessera loads one volume");
  vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
  vtkMatrix4x4* form = header && header->GetSFormCode() > 0 ? reader->GetSFormMatrix() : reader->GetQFormMatrix();
  if (form) {
    try {
      placeInLps(image, form);
    } catch (const util::Error& e) {
      throw util::Error(source, e.where(), e.reason());
    }
  }
  {
    double o[3], sp[3];
    image->GetOrigin(o);
    image->GetSpacing(sp);
    const double* d = image->GetDirectionMatrix()->GetData();
    bool finite = true;
    for (int i = 0; i < 9; ++i) finite = finite && std::isfinite(d[i]);
    for (int i = 0; i < 3; ++i) finite = finite && std::isfinite(o[i]) && std::isfinite(sp[i]);
    if (!finite)
      throw util::Error(source, "orientation", "the header's geometry is not finite (qform / sform)");
  }

  std::shared_ptr<volume::Volume> v;
  try {
    v = plugin::volumeFromImage(image, scalars);
  } catch (const util::Error& e) {
    throw util::Error(source, e.where(), e.reason());
  }
  const double slope = reader->GetRescaleSlope(), intercept = reader->GetRescaleIntercept();
  volume::Volume out = std::move(*v);  // keeps the reader's array alive (no copy)
  if ((slope != 0.0 && slope != 1.0) || intercept != 0.0) {
    volume::Volume scaled(volume::VoxelType::Float32, out.geometry(), volume::Volume::Uninitialized{});
    float* dst = scaled.data<float>();
    volume::dispatchVoxelType(out.type(), [&](auto t) {
      const auto* src = out.data<decltype(t)>();
      for (std::size_t i = 0; i < out.voxelCount(); ++i) dst[i] = float(double(src[i]) * (slope == 0.0 ? 1.0 : slope) + intercept);
    });
    scaled.updateRange();
    out = std::move(scaled);
  }
  if (progress && !progress(1.0)) throw util::Error(source, "", "cancelled");
  return out;
}

}  // namespace tessera::loaders
