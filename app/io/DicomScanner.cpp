// SPDX-License-Identifier: MIT
// scanHere (scanDicom's work): which files a path names (folder, DICOMDIR, file), what each holds (read up to the pixel
// data), and the series they form. Runs in the DICOM worker process (DicomDecoder.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <system_error>

#include "app/io/Dicom.h"
#include "app/io/DicomDecoder.h"
#include "app/io/DicomPrecheck.h"
#include "app/io/DicomStack.h"
#include "app/io/DicomTags.h"
#include "core/util/Error.h"
#include "gdcmReader.h"
#include "gdcmTrace.h"

namespace tessera::loaders {
namespace fs = std::filesystem;
using dicom::TagReader;
namespace tag = dicom::tag;

namespace {

constexpr const char* kDicomDirClass = "1.2.840.10008.1.3.10";

void quietGdcm() {
  gdcm::Trace::SetDebug(false);
  gdcm::Trace::SetWarning(false);
  gdcm::Trace::SetError(false);
}

// Part 10 files have "DICM" after a 128-byte preamble; older ones (ACR-NEMA style, no meta header)
// start with a group 0x0008 element. Anything else is not handed to GDCM, which would try to parse
// any file as a headerless data set (a NRRD or a movie in the same folder).
bool looksLikeDicom(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char head[132] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const std::streamsize n = in.gcount();
  if (n == 132 && std::memcmp(head + 128, "DICM", 4) == 0) return true;
  return n >= 8 && ((head[0] == 0x08 && head[1] == 0x00) || (head[0] == 0x00 && head[1] == 0x08));
}

// "" with the header read into `reader`, else why the file is not read.
std::string readHeader(gdcm::Reader& reader, const fs::path& file) {
  const std::string damaged = "not a DICOM file, or its header is damaged";
  if (!looksLikeDicom(file)) return damaged;
  if (const std::string why = dicom::checkStructure(file); !why.empty()) return "damaged: " + why;
  reader.SetFileName(file.c_str());
  const gdcm::Tag pixels(tag::PixelData.group, tag::PixelData.element);
  try {
    return reader.ReadUpToTag(pixels, {pixels}) ? std::string() : damaged;
  } catch (const std::exception&) {
    return damaged;
  }
}

// A DICOMDIR's Referenced File IDs, resolved against its folder (components matched case-insensitively
// when the exact name is absent: CDs write upper case, copies are often lower case).
fs::path resolveFileId(const fs::path& base, const std::vector<std::string>& components) {
  fs::path p = base;
  for (const std::string& c : components) {
    fs::path exact = p / c;
    std::error_code ec;
    if (!fs::exists(exact, ec)) {
      for (const auto& e : fs::directory_iterator(p, ec)) {
        const std::string n = e.path().filename().string();
        if (n.size() == c.size() && std::equal(n.begin(), n.end(), c.begin(), [](char a, char b) {
              return std::tolower((unsigned char)a) == std::tolower((unsigned char)b);
            })) {
          exact = e.path();
          break;
        }
      }
    }
    p = exact;
  }
  return p;
}

// The files a directory file lists, resolved against the file-set root.
std::vector<fs::path> dicomDirFiles(const fs::path& root, const fs::path& path, gdcm::Reader& reader) {
  const TagReader top(reader.GetFile(), reader.GetFile().GetDataSet(), path.string());
  std::vector<fs::path> files;
  const std::size_t n = top.items(tag::DirectoryRecordSequence);
  for (std::size_t i = 0; i < n; ++i) {
    const auto record = top.item(tag::DirectoryRecordSequence, i);
    const std::vector<std::string> id = record ? record->parts(tag::ReferencedFileId) : std::vector<std::string>{};
    if (!id.empty()) files.push_back(resolveFileId(root, id));
  }
  return files;
}

// Sorted file list of a folder tree (symbolic links to folders are not followed: no cycles).
std::vector<fs::path> folderFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end; it != end;
       it.increment(ec)) {
    if (ec) break;
    if (it->is_regular_file(ec)) files.push_back(it->path());
  }
  if (ec) throw util::Error(dir.string(), "", "cannot list the folder: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

std::string fileName(const fs::path& p, const fs::path& root) {
  std::error_code ec;
  const fs::path rel = fs::relative(p, root, ec);
  return (ec || rel.empty() || rel == ".") ? p.filename().string() : rel.string();
}

glm::dvec3 vec3(const std::vector<double>& v, std::size_t at) { return {v[at], v[at + 1], v[at + 2]}; }

// The functional group item `sequence` for a frame: its own, else the shared one.
std::optional<TagReader> group(const std::optional<TagReader>& perFrame, const std::optional<TagReader>& shared,
                               dicom::TagId sequence) {
  if (perFrame) {
    if (auto it = perFrame->item(sequence)) return it;
  }
  if (shared) return shared->item(sequence);
  return std::nullopt;
}

void readPlaneGeometry(const TagReader& r, DicomFrame& f, bool needPosition) {
  if (const auto ipp = r.numbers(tag::ImagePosition, 3)) {
    f.position = vec3(*ipp, 0);
    f.hasPosition = true;
  } else if (needPosition) {
    f.hasPosition = false;
  }
  if (const auto iop = r.numbers(tag::ImageOrientation, 6)) {
    f.row = vec3(*iop, 0);
    f.column = vec3(*iop, 3);
  }
}

void readPixelMeasures(const TagReader& r, DicomFrame& f) {
  if (const auto ps = r.numbers(tag::PixelSpacing, 2))
    f.pixelSpacing = {(*ps)[1], (*ps)[0]};  // DICOM gives (between rows, between columns)
  else if (const auto ips = r.numbers(tag::ImagerPixelSpacing, 2))
    f.pixelSpacing = {(*ips)[1], (*ips)[0]};
  if (const auto t = r.number(tag::SliceThickness)) f.sliceThickness = *t;
}

void readRescale(const TagReader& r, DicomFrame& f) {
  if (const auto s = r.number(tag::RescaleSlope)) f.slope = *s;
  if (const auto i = r.number(tag::RescaleIntercept)) f.intercept = *i;
}

void readWindows(const TagReader& r, std::vector<WindowPreset>& out) {
  const auto c = r.numbers(tag::WindowCenter), w = r.numbers(tag::WindowWidth);
  if (!c || !w) return;
  const std::vector<std::string> names = r.parts(tag::WindowExplanation);
  for (std::size_t i = 0; i < std::min(c->size(), w->size()); ++i) {
    const WindowPreset p{(*c)[i], (*w)[i], i < names.size() ? names[i] : std::string()};
    const bool known = std::any_of(out.begin(), out.end(), [&](const WindowPreset& q) {
      return q.centre == p.centre && q.width == p.width && q.name == p.name;
    });
    if (p.width > 0.0 && !known) out.push_back(p);
  }
}

struct FileImage {
  DicomSeries series;  // one file's contribution: geometry of its frames, pixel format, metadata
  std::string key;     // what must match for two files to share an entry
};

// Reads what one file holds; returns the reason it is skipped, or "" with `out` filled.
std::string describeFile(const fs::path& file, gdcm::Reader& reader, FileImage& out) {
  const gdcm::File& gf = reader.GetFile();
  const TagReader r(gf, gf.GetDataSet(), file.string());
  std::string sop = r.text(tag::SopClassUid);
  if (sop.empty()) {
    const gdcm::FileMetaInformation& meta = gf.GetHeader();
    if (meta.FindDataElement(gdcm::Tag(0x0002, 0x0002)))
      sop = TagReader(gf, meta, file.string()).text({0x0002, 0x0002, "MediaStorageSOPClassUID"});
  }
  DicomSeries& s = out.series;
  s.uid = r.text(tag::SeriesInstanceUid);
  if (const std::string why = dicom::nonImageReason(sop); !why.empty()) return why;
  DicomMetadata& m = s.meta;
  m.sopClass = dicom::sopClassName(sop);
  m.transferSyntax = dicom::transferSyntaxName(gf.GetHeader().GetDataSetTransferSyntax().GetString());
  m.modality = r.text(tag::Modality);
  m.patientName = r.text(tag::PatientName);
  m.patientId = r.text(tag::PatientId);
  m.studyDescription = r.text(tag::StudyDescription);
  m.studyDate = r.text(tag::StudyDate);
  m.seriesDescription = r.text(tag::SeriesDescription);
  m.seriesNumber = r.text(tag::SeriesNumber);
  m.bodyPart = r.text(tag::BodyPart);
  m.patientBirthDate = r.text(tag::PatientBirthDate);
  m.studyUid = r.text(tag::StudyInstanceUid);
  m.studyTime = r.text(tag::StudyTime);
  m.seriesDate = r.text(tag::SeriesDate);
  m.seriesTime = r.text(tag::SeriesTime);
  m.kernel = r.text(tag::ConvolutionKernel);
  m.units = m.modality == "CT" ? "HU" : "";
  s.secondaryCapture = dicom::isSecondaryCapture(sop);

  // The header is read up to Pixel Data, exclusive: whether pixels follow shows when they are decoded.
  const auto rows = r.number(tag::Rows), columns = r.number(tag::Columns);
  if (!rows || !columns) return m.sopClass + ": no image (no Rows / Columns)";
  s.rows = int(*rows);
  s.columns = int(*columns);
  if (s.rows < 1 || s.columns < 1 || s.rows > 65535 || s.columns > 65535)
    return "image size " + std::to_string(s.columns) + "x" + std::to_string(s.rows) + " is invalid";
  s.samplesPerPixel = int(r.number(tag::SamplesPerPixel).value_or(1));
  s.bitsAllocated = int(r.number(tag::BitsAllocated).value_or(16));
  s.bitsStored = int(r.number(tag::BitsStored).value_or(s.bitsAllocated));
  s.pixelRepresentation = int(r.number(tag::PixelRepresentation).value_or(0));
  s.floatPixels = r.has(tag::FloatPixelData);
  const std::string photometric = r.text(tag::Photometric);
  if (s.samplesPerPixel != 1 || (photometric.rfind("MONOCHROME", 0) != 0 && !photometric.empty()))
    s.notLoadable = "a colour image (" + (photometric.empty() ? std::string("RGB") : photometric) + ", " +
                    std::to_string(s.samplesPerPixel) + " samples per pixel), not a scalar volume";
  const std::vector<std::string> type = r.parts(tag::ImageType);
  if (std::find(type.begin(), type.end(), "LOCALIZER") != type.end()) return "a localizer (scout) image";
  if (!(s.bitsAllocated == 8 || s.bitsAllocated == 16 || s.bitsAllocated == 32) || s.bitsStored < 1 ||
      s.bitsStored > s.bitsAllocated)
    return "unsupported pixel format: " + std::to_string(s.bitsAllocated) + " bits allocated, " +
           std::to_string(s.bitsStored) + " stored";

  const auto frameCount = r.number(tag::NumberOfFrames);
  const int frames = int(frameCount.value_or(1));
  if (frames < 1 || double(frames) != frameCount.value_or(1))
    return "NumberOfFrames " + r.text(tag::NumberOfFrames) + " is not a positive integer";

  DicomFrame base;
  base.file = file;
  base.pixelDataOffset = reader.GetStreamCurrentPosition();
  std::error_code sizeError;
  const std::uintmax_t fileSize = fs::file_size(file, sizeError);
  if (!s.floatPixels && !sizeError && base.pixelDataOffset >= fileSize)
    return m.sopClass + " without pixel data (the file has no Pixel Data element): nothing to show";
  base.sopInstanceUid = r.text(tag::SopInstanceUid);
  readPlaneGeometry(r, base, true);
  readPixelMeasures(r, base);
  readRescale(r, base);
  readWindows(r, m.windows);
  const std::string echo = r.text(tag::EchoNumbers), temporal = r.text(tag::TemporalPosition);

  if (r.has(tag::PerFrameFunctionalGroups)) {  // enhanced multi-frame
    const std::size_t items = r.items(tag::PerFrameFunctionalGroups);
    if (items != std::size_t(frames))
      return "PerFrameFunctionalGroupsSequence has " + std::to_string(items) + " items for " +
             std::to_string(frames) + " frames";
    const auto shared = r.item(tag::SharedFunctionalGroups);
    for (int k = 0; k < frames; ++k) {
      const auto own = r.item(tag::PerFrameFunctionalGroups, std::size_t(k));
      DicomFrame f = base;
      f.frame = k;
      f.hasPosition = false;
      if (const auto pos = group(own, shared, tag::PlanePositionSequence)) readPlaneGeometry(*pos, f, true);
      if (const auto ori = group(own, shared, tag::PlaneOrientationSequence)) readPlaneGeometry(*ori, f, false);
      if (const auto pm = group(own, shared, tag::PixelMeasuresSequence)) readPixelMeasures(*pm, f);
      if (const auto pv = group(own, shared, tag::PixelValueTransformationSequence)) readRescale(*pv, f);
      if (k == 0)
        if (const auto voi = group(own, shared, tag::FrameVoiLutSequence)) readWindows(*voi, m.windows);
      s.frames.push_back(f);
    }
  } else if (frames > 1 && r.has(tag::GridFrameOffsetVector)) {  // RT dose grid
    const auto offsets = r.numbers(tag::GridFrameOffsetVector, std::size_t(frames));
    if (!base.hasPosition) return "RT Dose grid without ImagePositionPatient";
    const glm::dvec3 normal = glm::normalize(glm::cross(base.row, base.column));
    for (int k = 0; k < frames; ++k) {
      DicomFrame f = base;
      f.frame = k;
      f.position = base.position + normal * ((*offsets)[k] - (*offsets)[0]);
      s.frames.push_back(f);
    }
    if (const auto scale = r.number(tag::DoseGridScaling))
      for (DicomFrame& f : s.frames) f.slope = *scale;
    m.units = r.text(tag::DoseUnits) == "GY" ? "Gy" : r.text(tag::DoseUnits);
  } else if (frames > 1) {
    if (s.notLoadable.empty())
      s.notLoadable = "a multi-frame image (" + std::to_string(frames) +
                      " frames) without per-frame positions, not a volume";
    for (int k = 0; k < frames; ++k) {
      DicomFrame f = base;
      f.frame = k;
      s.frames.push_back(f);
    }
  } else {
    s.frames.push_back(base);
  }

  char orient[96];
  std::snprintf(orient, sizeof orient, "%.3f %.3f %.3f %.3f %.3f %.3f", base.row.x, base.row.y, base.row.z,
                base.column.x, base.column.y, base.column.z);
  out.key = s.uid + "|" + std::to_string(s.columns) + "x" + std::to_string(s.rows) + "|" +
            std::to_string(s.bitsAllocated) + "/" + std::to_string(s.pixelRepresentation) + "/" +
            std::to_string(s.samplesPerPixel) + "|" + orient + "|" + echo + "|" + temporal;
  if (frames > 1) out.key += "|" + file.string();  // a multi-frame file is a volume of its own
  return {};
}

std::string describeSeries(const DicomSeries& s) {
  const DicomMetadata& m = s.meta;
  std::string label = m.seriesNumber.empty() ? std::string() : m.seriesNumber + ": ";
  label += m.seriesDescription.empty() ? "(no description)" : m.seriesDescription;
  label += " (" + (m.modality.empty() ? std::string("?") : m.modality) + ", " + std::to_string(s.frames.size()) +
           (s.frames.size() == 1 ? " image, " : " images, ") + std::to_string(s.columns) + "x" +
           std::to_string(s.rows) + ")";
  return label;
}

}  // namespace

DicomScan dicom::scanHere(const fs::path& path, const std::set<fs::path>& exclude, const dicom::Watch& watch) {
  quietGdcm();
  const Progress& progress = watch.progress;
  const auto opening = [&](const fs::path& file) {
    if (watch.opening) watch.opening(file);
  };
  DicomScan scan;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw util::Error(path.string(), "", "no such file or folder");
  std::vector<fs::path> files;
  if (fs::is_directory(path, ec)) {
    scan.root = path;
    files = folderFiles(path);
  } else {
    scan.root = path.parent_path();
    if (!fs::is_regular_file(path, ec)) throw util::Error(path.string(), "", "not a regular file");
    gdcm::Reader reader;
    opening(path);
    if (!exclude.count(path) && readHeader(reader, path).empty()) {
      const TagReader r(reader.GetFile(), reader.GetFile().GetHeader(), path.string());
      if (r.text({0x0002, 0x0002, "MediaStorageSOPClassUID"}) == kDicomDirClass) {
        files = dicomDirFiles(scan.root, path, reader);
        if (files.empty()) throw util::Error(path.string(), "", "the DICOMDIR lists no files");
      }
    }
    opening({});
    if (files.empty()) files.push_back(path);
  }

  // From a DICOMDIR, the files it lists; a listed file that is itself a directory file (Philips CDs:
  // DICOMDIR -> S*/DIRFILE -> S*/S*/DIRFILE -> images) adds its own records, whose File IDs are relative
  // to the file-set root too. In a folder scan, directory files are passed over (their images are
  // listed by the folder walk).
  const bool fromDicomDir = !fs::is_directory(path, ec) && !(files.size() == 1 && files.front() == path);
  std::set<fs::path> listed(files.begin(), files.end());
  std::map<std::string, std::size_t> byKey;
  std::vector<std::set<std::pair<std::string, int>>> seen;
  double reported = 0.0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    reported = std::max(reported, double(i) / double(files.size()));  // rises as nested lists add files
    if (progress && !progress(reported)) throw util::Error(path.string(), "", "cancelled");
    const fs::path file = files[i];  // a copy: the list may grow below
    const std::string name = fileName(file, scan.root);
    if (file.filename() == "DICOMDIR" || exclude.count(file)) continue;
    if (fromDicomDir && !fs::exists(file, ec)) {
      ++scan.filesRead;
      scan.skipped.push_back(name + ": listed in the DICOMDIR but missing (was the file set copied in part?)");
      continue;
    }
    gdcm::Reader reader;
    opening(file);
    if (const std::string why = readHeader(reader, file); !why.empty()) {
      opening({});
      ++scan.filesRead;
      scan.skipped.push_back(name + ": " + why);
      continue;
    }
    if (TagReader(reader.GetFile(), reader.GetFile().GetHeader(), file.string())
            .text({0x0002, 0x0002, "MediaStorageSOPClassUID"}) == kDicomDirClass) {
      if (fromDicomDir)
        for (const fs::path& more : dicomDirFiles(scan.root, file, reader))
          if (listed.insert(more).second) files.push_back(more);
      opening({});
      continue;
    }
    ++scan.filesRead;
    FileImage image;
    std::string why;
    try {
      why = describeFile(file, reader, image);
    } catch (const util::Error& e) {
      why = e.where() + ": " + e.reason();
    }
    opening({});
    if (!why.empty()) {
      scan.skipped.push_back(name + ": " + why);
      if (!image.series.uid.empty()) scan.skippedSeries.emplace(image.series.uid, why);
      continue;
    }
    std::vector<DicomFrame> frames = std::move(image.series.frames);
    image.series.frames.clear();
    auto [it, fresh] = byKey.emplace(image.key, scan.series.size());
    if (fresh) {
      scan.series.push_back(image.series);
      seen.emplace_back();
    }
    DicomSeries& s = scan.series[it->second];
    if (s.notLoadable.empty() && !image.series.notLoadable.empty()) s.notLoadable = image.series.notLoadable;
    for (DicomFrame& f : frames) {
      if (!f.sopInstanceUid.empty() && !seen[it->second].emplace(f.sopInstanceUid, f.frame).second) {
        ++s.duplicateCopies;
        continue;
      }
      s.frames.push_back(std::move(f));
    }
  }
  if (progress && !progress(1.0)) throw util::Error(path.string(), "", "cancelled");

  // Parts of one series (sizes, orientations, echoes) are numbered; positions are needed to order
  // more than one frame.
  std::map<std::string, int> parts, numbered;
  for (const DicomSeries& s : scan.series) ++parts[s.uid];
  for (std::size_t i = 0; i < scan.series.size(); ++i) {
    DicomSeries& s = scan.series[i];
    s.label = describeSeries(s);
    if (parts[s.uid] > 1)
      s.label += " part " + std::to_string(++numbered[s.uid]) + " of " + std::to_string(parts[s.uid]);
    if (s.duplicateCopies)
      s.label += ", " + std::to_string(s.duplicateCopies) + " duplicate cop" + (s.duplicateCopies > 1 ? "ies" : "y") +
                 " skipped";
    const bool unplaced = std::any_of(s.frames.begin(), s.frames.end(), [](const DicomFrame& f) { return !f.hasPosition; });
    if (s.notLoadable.empty() && unplaced && s.frames.size() > 1)
      s.notLoadable = "its images have no ImagePositionPatient, so they cannot be ordered into a volume";
    if (s.notLoadable.empty() && !unplaced) {  // the geometry checks, so that the list says what fails
      std::vector<StackInput> inputs;
      for (const DicomFrame& f : s.frames) inputs.push_back(stackInput(f));
      try {
        planStack(inputs, s.columns, s.rows, "");
      } catch (const util::Error& e) {
        s.notLoadable = "not one volume: " + e.reason();
      }
    }
  }
  return scan;
}

}  // namespace tessera::loaders
