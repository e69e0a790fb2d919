// SPDX-License-Identifier: MIT
#pragma once
// Reading DICOM attributes out of a GDCM data set as text and numbers, with the file named in errors,
// and the names of the SOP classes Tessera meets. Internal to the DICOM loader.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gdcm {
class DataSet;
class File;
}  // namespace gdcm

namespace tessera::loaders::dicom {

struct TagId {
  std::uint16_t group, element;
  const char* name;  // the keyword in messages: "ImagePositionPatient"
};

// The attributes the loader reads.
namespace tag {
inline constexpr TagId SopClassUid{0x0008, 0x0016, "SOPClassUID"};
inline constexpr TagId SopInstanceUid{0x0008, 0x0018, "SOPInstanceUID"};
inline constexpr TagId ImageType{0x0008, 0x0008, "ImageType"};
inline constexpr TagId StudyDate{0x0008, 0x0020, "StudyDate"};
inline constexpr TagId SeriesDate{0x0008, 0x0021, "SeriesDate"};
inline constexpr TagId StudyTime{0x0008, 0x0030, "StudyTime"};
inline constexpr TagId SeriesTime{0x0008, 0x0031, "SeriesTime"};
inline constexpr TagId Modality{0x0008, 0x0060, "Modality"};
inline constexpr TagId StudyDescription{0x0008, 0x1030, "StudyDescription"};
inline constexpr TagId SeriesDescription{0x0008, 0x103E, "SeriesDescription"};
inline constexpr TagId PatientName{0x0010, 0x0010, "PatientName"};
inline constexpr TagId PatientId{0x0010, 0x0020, "PatientID"};
inline constexpr TagId PatientBirthDate{0x0010, 0x0030, "PatientBirthDate"};
inline constexpr TagId BodyPart{0x0018, 0x0015, "BodyPartExamined"};
inline constexpr TagId SliceThickness{0x0018, 0x0050, "SliceThickness"};
inline constexpr TagId EchoNumbers{0x0018, 0x0086, "EchoNumbers"};
inline constexpr TagId ConvolutionKernel{0x0018, 0x1210, "ConvolutionKernel"};
inline constexpr TagId ImagerPixelSpacing{0x0018, 0x1164, "ImagerPixelSpacing"};
inline constexpr TagId StudyInstanceUid{0x0020, 0x000D, "StudyInstanceUID"};
inline constexpr TagId SeriesInstanceUid{0x0020, 0x000E, "SeriesInstanceUID"};
inline constexpr TagId SeriesNumber{0x0020, 0x0011, "SeriesNumber"};
inline constexpr TagId ImagePosition{0x0020, 0x0032, "ImagePositionPatient"};
inline constexpr TagId ImageOrientation{0x0020, 0x0037, "ImageOrientationPatient"};
inline constexpr TagId TemporalPosition{0x0020, 0x0100, "TemporalPositionIdentifier"};
inline constexpr TagId PlanePositionSequence{0x0020, 0x9113, "PlanePositionSequence"};
inline constexpr TagId PlaneOrientationSequence{0x0020, 0x9116, "PlaneOrientationSequence"};
inline constexpr TagId SamplesPerPixel{0x0028, 0x0002, "SamplesPerPixel"};
inline constexpr TagId Photometric{0x0028, 0x0004, "PhotometricInterpretation"};
inline constexpr TagId NumberOfFrames{0x0028, 0x0008, "NumberOfFrames"};
inline constexpr TagId Rows{0x0028, 0x0010, "Rows"};
inline constexpr TagId Columns{0x0028, 0x0011, "Columns"};
inline constexpr TagId PixelSpacing{0x0028, 0x0030, "PixelSpacing"};
inline constexpr TagId BitsAllocated{0x0028, 0x0100, "BitsAllocated"};
inline constexpr TagId BitsStored{0x0028, 0x0101, "BitsStored"};
inline constexpr TagId PixelRepresentation{0x0028, 0x0103, "PixelRepresentation"};
inline constexpr TagId WindowCenter{0x0028, 0x1050, "WindowCenter"};
inline constexpr TagId WindowWidth{0x0028, 0x1051, "WindowWidth"};
inline constexpr TagId RescaleIntercept{0x0028, 0x1052, "RescaleIntercept"};
inline constexpr TagId RescaleSlope{0x0028, 0x1053, "RescaleSlope"};
inline constexpr TagId WindowExplanation{0x0028, 0x1055, "WindowCenterWidthExplanation"};
inline constexpr TagId PixelMeasuresSequence{0x0028, 0x9110, "PixelMeasuresSequence"};
inline constexpr TagId FrameVoiLutSequence{0x0028, 0x9132, "FrameVOILUTSequence"};
inline constexpr TagId PixelValueTransformationSequence{0x0028, 0x9145, "PixelValueTransformationSequence"};
inline constexpr TagId GridFrameOffsetVector{0x3004, 0x000C, "GridFrameOffsetVector"};
inline constexpr TagId DoseGridScaling{0x3004, 0x000E, "DoseGridScaling"};
inline constexpr TagId DoseUnits{0x3004, 0x0002, "DoseUnits"};
inline constexpr TagId DirectoryRecordSequence{0x0004, 0x1220, "DirectoryRecordSequence"};
inline constexpr TagId ReferencedFileId{0x0004, 0x1500, "ReferencedFileID"};
inline constexpr TagId SharedFunctionalGroups{0x5200, 0x9229, "SharedFunctionalGroupsSequence"};
inline constexpr TagId PerFrameFunctionalGroups{0x5200, 0x9230, "PerFrameFunctionalGroupsSequence"};
inline constexpr TagId FloatPixelData{0x7FE0, 0x0008, "FloatPixelData"};
inline constexpr TagId PixelData{0x7FE0, 0x0010, "PixelData"};
}  // namespace tag

// Reads attributes of one data set (the file's or a sequence item's); `source` names the file.
class TagReader {
 public:
  TagReader(const gdcm::File& file, const gdcm::DataSet& ds, std::string source)
      : file_(&file), ds_(&ds), source_(std::move(source)) {}

  bool has(TagId t) const;
  // The value as text with padding (spaces, NULs) removed; "" when absent or empty. Binary VRs (US,
  // UL, ...) are converted to decimal text.
  std::string text(TagId t) const;
  // The backslash-separated components of text(t).
  std::vector<std::string> parts(TagId t) const;
  // Decimal / integer strings: nullopt when absent or empty; util::Error(source, name, ...) when a
  // component is not a finite number or there are fewer than `count` of them (0: any number).
  std::optional<std::vector<double>> numbers(TagId t, std::size_t count = 0) const;
  std::optional<double> number(TagId t) const;
  // The first item of a sequence as a reader, or nullopt.
  std::optional<TagReader> item(TagId sequence, std::size_t index = 0) const;
  std::size_t items(TagId sequence) const;
  const std::string& source() const { return source_; }

 private:
  const gdcm::File* file_;
  const gdcm::DataSet* ds_;
  std::string source_;
  std::shared_ptr<const void> keep_;  // the sequence an item's data set lives in
};

// "CT Image Storage", "RT Plan Storage", ...; the UID itself for classes not in the table.
std::string sopClassName(const std::string& uid);
// Why a SOP class holds no scalar volume ("" for image classes): RT plans, structured reports, ...
std::string nonImageReason(const std::string& uid);
bool isSecondaryCapture(const std::string& uid);
std::string transferSyntaxName(const std::string& uid);
// Whether a syntax (by transferSyntaxName's name) keeps the pixel data native: their length is known
// from the header (implicit or explicit VR little endian, explicit big endian; not deflated).
bool nativePixelSyntax(const std::string& name);

}  // namespace tessera::loaders::dicom
