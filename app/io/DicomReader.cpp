// SPDX-License-Identifier: MIT
// readSeriesHere (readDicomSeries's work, in the DICOM worker process: DicomDecoder.h): decodes a
// scanned series' frames (GDCM, any transfer syntax), applies the rescale and writes them into a volume
// in the slice order and spacing planStack decided, interpolating where it resamples.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <type_traits>

#include "app/io/Dicom.h"
#include "app/io/DicomDecoder.h"
#include "app/io/DicomStack.h"
#include "app/io/DicomTags.h"
#include "app/io/Jpeg2000Header.h"
#include "core/util/Error.h"
#include "gdcmImage.h"
#include "gdcmImageReader.h"

namespace tessera::loaders {
namespace fs = std::filesystem;

namespace {

bool integral(double v) { return std::abs(v - std::round(v)) < 1e-6; }

// The engine type that holds every value the series can take after its rescale.
volume::VoxelType outputType(const DicomSeries& s) {
  if (s.floatPixels || s.bitsAllocated == 32) return volume::VoxelType::Float32;
  const bool isSigned = s.pixelRepresentation == 1;
  const double lo = isSigned ? -std::ldexp(1.0, s.bitsStored - 1) : 0.0;
  const double hi = isSigned ? std::ldexp(1.0, s.bitsStored - 1) - 1.0 : std::ldexp(1.0, s.bitsStored) - 1.0;
  double outLo = std::numeric_limits<double>::max(), outHi = -outLo;
  for (const DicomFrame& f : s.frames) {
    if (!integral(f.slope) || !integral(f.intercept)) return volume::VoxelType::Float32;
    const double a = lo * f.slope + f.intercept, b = hi * f.slope + f.intercept;
    outLo = std::min({outLo, a, b});
    outHi = std::max({outHi, a, b});
  }
  if (outLo >= 0.0 && outHi <= 255.0 && s.bitsAllocated == 8) return volume::VoxelType::UInt8;
  if (outLo >= -32768.0 && outHi <= 32767.0) return volume::VoxelType::Int16;
  if (outLo >= 0.0 && outHi <= 65535.0) return volume::VoxelType::UInt16;
  // 16-bit CT with an intercept of -1024 could reach beyond int16 in theory; Hounsfield units do not
  // (air -1000, dense metal about 30000), so CT stays int16 and readDicomSeries reports any clamping.
  if (s.meta.modality == "CT" && s.bitsStored <= 16) return volume::VoxelType::Int16;
  return volume::VoxelType::Float32;
}

// Stored integers in a container of T: the bits above Bits Stored are masked off (overlays, junk)
// and the sign extended from the stored width.
template <typename T>
void storedToFloat(const char* bytes, std::size_t n, int bitsStored, bool isSigned, double slope, double intercept,
                   float* out) {
  const T* src = reinterpret_cast<const T*>(bytes);
  if constexpr (std::is_floating_point_v<T>) {
    for (std::size_t i = 0; i < n; ++i) out[i] = float(double(src[i]) * slope + intercept);
  } else {
    using U = std::make_unsigned_t<T>;
    const int width = std::min<int>(bitsStored, int(sizeof(T) * 8));
    const std::uint64_t mask = width >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << width) - 1;
    const std::uint64_t sign = std::uint64_t(1) << (width - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t u = std::uint64_t(U(src[i])) & mask;
      const double v = (isSigned && (u & sign)) ? double(std::int64_t(u) - std::int64_t(mask) - 1) : double(u);
      out[i] = float(v * slope + intercept);
    }
  }
}

std::string gibibytes(double bytes) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f GiB", bytes / double(1u << 30));
  return b;
}

// Memory this process may still take: available RAM plus free swap, and no more than its address
// space limit (ulimit -v).
double availableBytes() {
  double available = 0.0;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemAvailable:" || key == "SwapFree:") available += kib * 1024.0;
  if (available <= 0.0) available = std::numeric_limits<double>::infinity();
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) available = std::min(available, double(limit.rlim_cur));
  return available;
}

// Refuses, before allocating, what the header asks for when this machine cannot give it.
void checkAffordable(const std::string& source, std::uint64_t bytes, const std::string& what) {
  const double available = availableBytes();
  if (double(bytes) > available)
    throw util::Error(source, "", what + " needs " + gibibytes(double(bytes)) + " of memory, and " +
                                      gibibytes(available) + " are available (a damaged header, or a larger image than this machine holds)");
}

// The decoded pixels of the file last asked for (a multi-frame file is decoded once).
class FrameDecoder {
 public:
  FrameDecoder(const DicomSeries& series, const dicom::Watch& watch) : series_(series), watch_(watch) {}
  // What decoding found and corrected (a codestream that disagrees with the header), once each.
  const std::vector<std::string>& warnings() const { return warnings_; }

  void frame(const DicomFrame& f, std::vector<float>& out) {
    if (f.file != file_) decode(f.file);
    const std::size_t pixels = std::size_t(series_.rows) * std::size_t(series_.columns);
    const std::size_t bytesPerPixel = std::size_t(bitsAllocated_ / 8);
    const std::size_t need = pixels * bytesPerPixel * std::size_t(f.frame + 1);
    if (buffer_.size() < need)
      throw util::Error(f.file.string(), "PixelData",
                        "holds " + std::to_string(buffer_.size()) + " bytes, frame " + std::to_string(f.frame + 1) +
                            " needs " + std::to_string(need) + " (truncated or damaged)");
    out.resize(pixels);
    const char* p = buffer_.data() + pixels * bytesPerPixel * std::size_t(f.frame);
    const bool s = isSigned_;
    switch (bitsAllocated_) {
      case 8:
        s ? storedToFloat<std::int8_t>(p, pixels, bitsStored_, s, f.slope, f.intercept, out.data())
          : storedToFloat<std::uint8_t>(p, pixels, bitsStored_, s, f.slope, f.intercept, out.data());
        break;
      case 16:
        s ? storedToFloat<std::int16_t>(p, pixels, bitsStored_, s, f.slope, f.intercept, out.data())
          : storedToFloat<std::uint16_t>(p, pixels, bitsStored_, s, f.slope, f.intercept, out.data());
        break;
      default:
        if (floating_)
          storedToFloat<float>(p, pixels, bitsStored_, s, f.slope, f.intercept, out.data());
        else
          s ? storedToFloat<std::int32_t>(p, pixels, bitsStored_, s, f.slope, f.intercept, out.data())
            : storedToFloat<std::uint32_t>(p, pixels, bitsStored_, s, f.slope, f.intercept, out.data());
    }
  }

 private:
  void decode(const fs::path& file) {
    file_.clear();
    buffer_.clear();
    if (watch_.opening) watch_.opening(file);
    checkNativeLength(file);  // before GDCM reads it: GDCM allocates what the header says
    std::uint64_t frames = 0;
    for (const DicomFrame& f : series_.frames) frames += f.file == file ? 1 : 0;
    const std::uint64_t decoded = std::uint64_t(series_.rows) * std::uint64_t(series_.columns) *
                                  std::uint64_t(std::max(series_.bitsAllocated, 8) / 8) * std::max<std::uint64_t>(frames, 1);
    checkAffordable(file.string(), 2 * decoded, "decoding its pixel data");  // GDCM's buffer and ours
    gdcm::ImageReader reader;
    reader.SetFileName(file.c_str());
    bool ok = false;
    try {
      ok = reader.Read();
    } catch (const std::exception&) {
      ok = false;
    }
    const std::string syntax = " (" + series_.meta.transferSyntax + ")";
    if (!ok) throw util::Error(file.string(), "PixelData", "cannot be decoded" + syntax + ": the file is truncated or damaged");
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    const gdcm::Tag pixelTag(dicom::tag::PixelData.group, dicom::tag::PixelData.element);
    if (!ds.FindDataElement(pixelTag) || ds.GetDataElement(pixelTag).IsEmpty())
      throw util::Error(file.string(), "PixelData", "missing: the file holds no image");
    const gdcm::Image& image = reader.GetImage();
    const gdcm::PixelFormat& pf = image.GetPixelFormat();
    if (pf.GetSamplesPerPixel() != 1) throw util::Error(file.string(), "PixelData", "is not greyscale");
    if (image.GetColumns() != unsigned(series_.columns) || image.GetRows() != unsigned(series_.rows))
      throw util::Error(file.string(), "PixelData", "decodes to a different image size than the header says");
    bitsAllocated_ = pf.GetBitsAllocated();
    bitsStored_ = pf.GetBitsStored();
    isSigned_ = pf.GetPixelRepresentation() == 1;
    floating_ = pf.GetScalarType() == gdcm::PixelFormat::FLOAT32;
    if (!(bitsAllocated_ == 8 || bitsAllocated_ == 16 || bitsAllocated_ == 32))
      throw util::Error(file.string(), "PixelData", "decodes to " + std::to_string(bitsAllocated_) + "-bit pixels");
    if (const gdcm::TransferSyntax ts = reader.GetFile().GetHeader().GetDataSetTransferSyntax();
        ts == gdcm::TransferSyntax::JPEG2000Lossless || ts == gdcm::TransferSyntax::JPEG2000 ||
        ts == gdcm::TransferSyntax::JPEG2000Part2Lossless || ts == gdcm::TransferSyntax::JPEG2000Part2)
      followJpeg2000Sign(file, ds.GetDataElement(pixelTag));
    try {
      buffer_.resize(image.GetBufferLength());
    } catch (const std::bad_alloc&) {
      throw util::Error(file.string(), "PixelData", "out of memory: decoding needs " + std::to_string(image.GetBufferLength()) + " bytes");
    }
    bool done = false;
    try {
      done = !buffer_.empty() && image.GetBuffer(buffer_.data());
    } catch (const std::exception&) {
      done = false;
    }
    if (!done)
      throw util::Error(file.string(), "PixelData", "cannot be decoded" + syntax + ": the data are truncated or damaged");
    file_ = file;
    if (watch_.opening) watch_.opening({});
  }

  // A JPEG 2000 codestream that is signed holds signed samples, whatever Pixel Representation says (the
  // decoder gives their two's complement): they are read as signed, at the full width GDCM wrote. A
  // codestream that says unsigned under a signed header is the known encoder fault of writing signed
  // values' bit patterns as unsigned: the header is followed (as pydicom does). Either way, a warning.
  void followJpeg2000Sign(const fs::path& file, const gdcm::DataElement& pixels) {
    const gdcm::SequenceOfFragments* fragments = pixels.GetSequenceOfFragments();
    if (!fragments || fragments->GetNumberOfFragments() == 0) return;
    const gdcm::ByteValue* first = fragments->GetFragment(0).GetByteValue();
    if (!first) return;
    const auto c = dicom::jpeg2000FirstComponent(reinterpret_cast<const std::uint8_t*>(first->GetPointer()),
                                                 first->GetLength());
    if (!c || c->isSigned == isSigned_) return;
    const std::string header = isSigned_ ? "signed" : "unsigned";
    const std::string stream = std::string(c->isSigned ? "signed" : "unsigned") + " " + std::to_string(c->precision) + "-bit";
    if (c->isSigned) {
      isSigned_ = true;
      bitsStored_ = bitsAllocated_;
      note(file.filename().string() + ": the JPEG 2000 codestream is " + stream + ", Pixel Representation says " + header +
           ": the values are read as signed, as the codestream holds them");
    } else {
      note(file.filename().string() + ": the JPEG 2000 codestream is " + stream + ", Pixel Representation says " + header +
           ": the values are read as signed, as the header says (a known encoder fault)");
    }
  }

  void note(const std::string& warning) {
    if (std::find(warnings_.begin(), warnings_.end(), warning) == warnings_.end()) warnings_.push_back(warning);
  }

  // Native (uncompressed) pixel data must hold every frame of the file: GDCM pads a truncated value
  // with zeros, so the bytes after the element's header (where the header read stopped) are counted.
  void checkNativeLength(const fs::path& file) const {
    if (!dicom::nativePixelSyntax(series_.meta.transferSyntax)) return;
    std::uint64_t frames = 0, offset = 0;  // pixelDataOffset: where the value starts
    for (const DicomFrame& f : series_.frames)
      if (f.file == file) ++frames, offset = f.pixelDataOffset;
    if (!offset) return;
    const std::uint64_t need = std::uint64_t(series_.rows) * std::uint64_t(series_.columns) *
                               std::uint64_t(series_.bitsAllocated / 8) * frames;
    std::error_code ec;
    const std::uint64_t size = fs::file_size(file, ec);
    const std::uint64_t have = (ec || size < offset) ? 0 : size - offset;
    if (have < need)
      throw util::Error(file.string(), "PixelData",
                        "holds " + std::to_string(have) + " bytes, " + std::to_string(need) +
                            " expected: the file is truncated");
  }

  const DicomSeries& series_;
  const dicom::Watch& watch_;
  std::vector<std::string> warnings_;
  fs::path file_;
  std::vector<char> buffer_;
  int bitsAllocated_ = 16, bitsStored_ = 16;
  bool isSigned_ = false, floating_ = false;
};

// Writes one output slice (interpolated when b is given); returns how many values were clamped.
template <typename T>
std::size_t writeSlice(const float* a, const float* b, double w, std::size_t n, T* out) {
  std::size_t clamped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = b ? (1.0 - w) * double(a[i]) + w * double(b[i]) : double(a[i]);
    if constexpr (std::is_floating_point_v<T>) {
      out[i] = T(v);
    } else {
      constexpr double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
      const double r = std::round(v);
      clamped += (r < lo || r > hi) ? 1 : 0;
      out[i] = T(std::clamp(r, lo, hi));
    }
  }
  return clamped;
}

std::string frameName(const DicomFrame& f) {
  return f.file.filename().string() + (f.frame > 0 ? " frame " + std::to_string(f.frame + 1) : "");
}

}  // namespace

StackInput stackInput(const DicomFrame& f) {
  return {f.position, f.row, f.column, f.pixelSpacing, f.sliceThickness, frameName(f)};
}

DicomVolume dicom::readSeriesHere(const DicomSeries& series, const dicom::Watch& watch) {
  const Progress& progress = watch.progress;
  const std::string source = seriesSource(series);
  if (!series.notLoadable.empty()) throw util::Error(source, "", series.label + " is " + series.notLoadable);
  if (series.frames.empty()) throw util::Error(source, "", "the series has no images");

  DicomVolume result;
  result.meta = series.meta;
  StackPlan plan;
  if (series.frames.size() == 1 && !series.frames.front().hasPosition) {
    const DicomFrame& f = series.frames.front();
    plan.geometry.dims = {series.columns, series.rows, 1};
    plan.geometry.spacing = {f.pixelSpacing.x, f.pixelSpacing.y, f.sliceThickness > 0 ? f.sliceThickness : f.pixelSpacing.x};
    plan.order = {0};
    plan.lower = {0};
    plan.weight = {0.0};
    result.warnings.push_back("the image has no patient position: it is placed at the origin, unrotated");
  } else {
    std::vector<StackInput> inputs;
    for (const DicomFrame& f : series.frames)
      inputs.push_back(stackInput(f));
    plan = planStack(inputs, series.columns, series.rows, source);
  }
  for (const std::string& w : plan.warnings) result.warnings.push_back(w);
  if (series.duplicateCopies)
    result.warnings.push_back(std::to_string(series.duplicateCopies) + " duplicate copies of images were left out");
  if (series.secondaryCapture) result.warnings.push_back("a secondary capture: its geometry may not be the patient's");

  const volume::VoxelType type = outputType(series);
  checkAffordable(source, std::uint64_t(plan.geometry.voxelCount()) * volume::voxelSize(type),
                  "the volume (" + std::to_string(plan.geometry.dims.x) + "x" + std::to_string(plan.geometry.dims.y) + "x" +
                      std::to_string(plan.geometry.dims.z) + ")");
  volume::Volume out(type, plan.geometry, volume::Volume::Uninitialized{});
  const std::size_t pixels = std::size_t(series.rows) * std::size_t(series.columns);
  FrameDecoder decoder(series, watch);
  // The two most recent decoded input slices by sorted index; outputs move forward only, so each
  // input slice is decoded once and the older entry is the one to replace.
  struct Cached {
    int index = -1;
    std::vector<float> data;
  } cache[2];
  auto slice = [&](int i) -> const float* {
    for (Cached& c : cache)
      if (c.index == i) return c.data.data();
    Cached& older = cache[0].index < cache[1].index ? cache[0] : cache[1];
    older.index = -1;
    decoder.frame(series.frames[std::size_t(plan.order[std::size_t(i)])], older.data);
    older.index = i;
    return older.data.data();
  };
  const int slices = plan.geometry.dims.z;
  std::size_t clamped = 0;
  for (int z = 0; z < slices; ++z) {
    if (progress && !progress(double(z) / double(slices))) throw util::Error(source, "", "cancelled");
    const int i = plan.lower[std::size_t(z)];
    const double w = plan.weight[std::size_t(z)];
    const float* a = slice(w < 1.0 ? i : i + 1);
    const float* b = (w > 0.0 && w < 1.0) ? slice(i + 1) : nullptr;
    std::byte* dst = out.bytes() + std::size_t(z) * pixels * volume::voxelSize(type);
    switch (type) {
      case volume::VoxelType::UInt8: clamped += writeSlice(a, b, w, pixels, reinterpret_cast<std::uint8_t*>(dst)); break;
      case volume::VoxelType::Int16: clamped += writeSlice(a, b, w, pixels, reinterpret_cast<std::int16_t*>(dst)); break;
      case volume::VoxelType::UInt16: clamped += writeSlice(a, b, w, pixels, reinterpret_cast<std::uint16_t*>(dst)); break;
      case volume::VoxelType::Float32: writeSlice(a, b, w, pixels, reinterpret_cast<float*>(dst)); break;
    }
  }
  for (const std::string& w : decoder.warnings()) result.warnings.push_back(w);
  if (clamped)
    result.warnings.push_back(std::to_string(clamped) + " voxels outside the " +
                              std::string(volume::voxelTypeName(type)) + " range were clamped");
  if (progress && !progress(1.0)) throw util::Error(source, "", "cancelled");
  out.updateRange();
  result.volume = std::move(out);
  return result;
}

}  // namespace tessera::loaders
