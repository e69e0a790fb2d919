// SPDX-License-Identifier: MIT
// TagReader over GDCM data sets, and the SOP class / transfer syntax tables.
#include "app/io/DicomTags.h"

#include <cmath>
#include <cstdlib>
#include <utility>

#include "core/util/Error.h"
#include "gdcmDataSet.h"
#include "gdcmFile.h"
#include "gdcmSequenceOfItems.h"
#include "gdcmStringFilter.h"
#include "gdcmTag.h"

namespace tessera::loaders::dicom {
namespace {

gdcm::Tag gdcmTag(TagId t) { return gdcm::Tag(t.group, t.element); }

std::string trimmed(std::string s) {
  const auto pad = [](char c) { return c == ' ' || c == '\0' || c == '\r' || c == '\n' || c == '\t'; };
  while (!s.empty() && pad(s.back())) s.pop_back();
  std::size_t b = 0;
  while (b < s.size() && pad(s[b])) ++b;
  return s.substr(b);
}

struct Named {
  const char* uid;
  const char* name;
};

// The image storage classes a CT / MR viewer meets, and the non-image ones it must refuse by name.
constexpr Named kClasses[] = {
    {"1.2.840.10008.5.1.4.1.1.2", "CT Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.2.1", "Enhanced CT Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.2.2", "Legacy Converted Enhanced CT Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.4", "MR Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.4.1", "Enhanced MR Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.4.4", "Legacy Converted Enhanced MR Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.128", "PET Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.130", "Enhanced PET Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.20", "NM Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.1", "CR Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.1.1", "Digital X-Ray Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.12.1", "X-Ray Angiographic Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.6.1", "Ultrasound Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.3.1", "Ultrasound Multi-frame Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.7", "Secondary Capture Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.7.1", "Multi-frame Single Bit Secondary Capture Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.7.2", "Multi-frame Grayscale Byte Secondary Capture Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.7.3", "Multi-frame Grayscale Word Secondary Capture Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.7.4", "Multi-frame True Color Secondary Capture Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.481.2", "RT Dose Storage"},
    {"1.2.840.10008.5.1.4.1.1.481.1", "RT Image Storage"},
    {"1.2.840.10008.5.1.4.1.1.481.3", "RT Structure Set Storage"},
    {"1.2.840.10008.5.1.4.1.1.481.5", "RT Plan Storage"},
    {"1.2.840.10008.5.1.4.1.1.481.8", "RT Ion Plan Storage"},
    {"1.2.840.10008.5.1.4.1.1.66.4", "Segmentation Storage"},
    {"1.2.840.10008.5.1.4.1.1.66.1", "Spatial Registration Storage"},
    {"1.2.840.10008.5.1.4.1.1.104.1", "Encapsulated PDF Storage"},
    {"1.2.840.10008.5.1.4.1.1.88.11", "Basic Text SR Storage"},
    {"1.2.840.10008.5.1.4.1.1.88.22", "Enhanced SR Storage"},
    {"1.2.840.10008.5.1.4.1.1.88.33", "Comprehensive SR Storage"},
    {"1.2.840.10008.5.1.4.1.1.88.59", "Key Object Selection Document Storage"},
    {"1.2.840.10008.5.1.4.1.1.11.1", "Grayscale Softcopy Presentation State Storage"},
    {"1.2.840.10008.1.3.10", "Media Storage Directory Storage (DICOMDIR)"},
};

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

bool TagReader::has(TagId t) const { return ds_->FindDataElement(gdcmTag(t)); }

std::string TagReader::text(TagId t) const {
  if (!has(t)) return {};
  const gdcm::DataElement& de = ds_->GetDataElement(gdcmTag(t));
  if (de.IsEmpty() || de.IsUndefinedLength()) return {};
  const gdcm::ByteValue* bv = de.GetByteValue();
  if (!bv) return {};
  const gdcm::VR vr = de.GetVR();
  if (vr == gdcm::VR::US || vr == gdcm::VR::UL || vr == gdcm::VR::SS || vr == gdcm::VR::SL || vr == gdcm::VR::FL ||
      vr == gdcm::VR::FD || vr == gdcm::VR::INVALID || vr == gdcm::VR::UN) {
    gdcm::StringFilter sf;
    sf.SetFile(*file_);
    return trimmed(sf.ToString(de));
  }
  return trimmed(std::string(bv->GetPointer(), bv->GetLength()));
}

std::vector<std::string> TagReader::parts(TagId t) const {
  std::vector<std::string> out;
  const std::string s = text(t);
  if (s.empty()) return out;
  std::size_t b = 0;
  for (;;) {
    const std::size_t e = s.find('\\', b);
    out.push_back(trimmed(s.substr(b, e == std::string::npos ? std::string::npos : e - b)));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  return out;
}

std::optional<std::vector<double>> TagReader::numbers(TagId t, std::size_t count) const {
  const std::vector<std::string> p = parts(t);
  if (p.empty()) return std::nullopt;
  std::vector<double> v;
  for (const std::string& s : p) {
    char* end = nullptr;
    const double x = s.empty() ? NAN : std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(x))
      throw util::Error(source_, t.name, "'" + s + "' is not a number");
    v.push_back(x);
  }
  if (count && v.size() < count)
    throw util::Error(source_, t.name,
                      "expected " + std::to_string(count) + " values, found " + std::to_string(v.size()));
  return v;
}

std::optional<double> TagReader::number(TagId t) const {
  const auto v = numbers(t);
  if (!v) return std::nullopt;
  return v->front();
}

std::size_t TagReader::items(TagId sequence) const {
  if (!has(sequence)) return 0;
  const gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds_->GetDataElement(gdcmTag(sequence)).GetValueAsSQ();
  return sq ? sq->GetNumberOfItems() : 0;
}

std::optional<TagReader> TagReader::item(TagId sequence, std::size_t index) const {
  if (!has(sequence)) return std::nullopt;
  const gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds_->GetDataElement(gdcmTag(sequence)).GetValueAsSQ();
  if (!sq || index >= sq->GetNumberOfItems()) return std::nullopt;
  // GetValueAsSQ may parse the value into a new sequence: the reader keeps it alive. Items count from 1.
  TagReader r(*file_, sq->GetItem(index + 1).GetNestedDataSet(), source_);
  // ... and whatever keeps this reader's own data set alive.
  r.keep_ = std::make_shared<std::pair<std::shared_ptr<const void>, gdcm::SmartPointer<gdcm::SequenceOfItems>>>(keep_, sq);
  return r;
}

std::string sopClassName(const std::string& uid) {
  for (const Named& c : kClasses)
    if (uid == c.uid) return c.name;
  return uid.empty() ? "unknown SOP class" : "SOP class " + uid;
}

std::string nonImageReason(const std::string& uid) {
  if (startsWith(uid, "1.2.840.10008.5.1.4.1.1.88."))
    return sopClassName(uid) + ": a structured report, not an image";
  if (uid == "1.2.840.10008.5.1.4.1.1.481.5" || uid == "1.2.840.10008.5.1.4.1.1.481.8" ||
      uid == "1.2.840.10008.5.1.4.1.1.481.3")
    return sopClassName(uid) + ": radiotherapy data without an image";
  if (uid == "1.2.840.10008.5.1.4.1.1.66.4") return "Segmentation Storage: a label map, not a scalar volume";
  if (startsWith(uid, "1.2.840.10008.5.1.4.1.1.11.")) return sopClassName(uid) + ": display settings, not an image";
  if (uid == "1.2.840.10008.5.1.4.1.1.66.1" || uid == "1.2.840.10008.5.1.4.1.1.104.1")
    return sopClassName(uid) + ": not an image";
  if (uid == "1.2.840.10008.1.3.10") return "a DICOMDIR index (open it directly to load what it lists)";
  return {};
}

bool isSecondaryCapture(const std::string& uid) { return startsWith(uid, "1.2.840.10008.5.1.4.1.1.7"); }

std::string transferSyntaxName(const std::string& uid) {
  static constexpr Named kSyntaxes[] = {
      {"1.2.840.10008.1.2", "implicit VR little endian"},
      {"1.2.840.10008.1.2.1", "explicit VR little endian"},
      {"1.2.840.10008.1.2.1.99", "deflated explicit VR little endian"},
      {"1.2.840.10008.1.2.2", "explicit VR big endian"},
      {"1.2.840.10008.1.2.4.50", "JPEG baseline"},
      {"1.2.840.10008.1.2.4.51", "JPEG extended"},
      {"1.2.840.10008.1.2.4.57", "JPEG lossless"},
      {"1.2.840.10008.1.2.4.70", "JPEG lossless (first-order prediction)"},
      {"1.2.840.10008.1.2.4.80", "JPEG-LS lossless"},
      {"1.2.840.10008.1.2.4.81", "JPEG-LS near-lossless"},
      {"1.2.840.10008.1.2.4.90", "JPEG 2000 lossless"},
      {"1.2.840.10008.1.2.4.91", "JPEG 2000"},
      {"1.2.840.10008.1.2.5", "RLE lossless"},
  };
  for (const Named& s : kSyntaxes)
    if (uid == s.uid) return s.name;
  return uid;
}

bool nativePixelSyntax(const std::string& name) {
  return name == "implicit VR little endian" || name == "explicit VR little endian" || name == "explicit VR big endian";
}

}  // namespace tessera::loaders::dicom
