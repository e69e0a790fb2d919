// SPDX-License-Identifier: MIT
#pragma once
// DICOM through GDCM (Debian's libgdcm-dev): series discovery, geometry from the patient positions, and
// the voxels in Hounsfield units (or the modality's own units after Rescale Slope / Intercept).
//
// Why GDCM: it decodes every transfer syntax a PACS export carries (JPEG baseline / lossless, JPEG-LS
// through CharLS, JPEG 2000 through OpenJPEG, RLE, deflate, explicit big endian) with no VTK pipeline
// in between, reads headers without the pixel data (fast scans of 1000-file folders), and is already a
// dependency of Debian's VTK. DCMTK in Debian has no JPEG 2000 decoder; vtk-dicom would route the
// voxels through vtkImageData and decide the slice geometry for us.
//
// 1. scanDicom(path): a folder (recursively), a DICOMDIR or one file. Every file is read up to its
//    pixel data. Images are grouped into series by Series Instance UID, split further by image size,
//    orientation, echo and temporal position (each part is its own entry, named "part 2 of 3").
//    Localizers (Image Type LOCALIZER), non-images (RT Plan, SR, segmentations, presentation states...)
//    and unreadable files are listed in `skipped` with the reason. Colour images and frames without
//    positions are listed as series that cannot be loaded, with the reason.
// 2. defaultSeries(scan): the loadable CT or MR series with the most voxels (else any loadable one).
// 3. readDicomSeries(series): sorts the frames by Image Position (Patient) along the slice normal from
//    Image Orientation (Patient) (never by file name or Instance Number) and takes the slice spacing
//    from the positions. Copies of one SOP instance are dropped (warning). Distinct frames at one
//    position are refused. Gantry tilt is kept exactly: the k axis follows the slice positions, so the
//    direction matrix is sheared (warning with the angle). Non-uniform spacing and missing slices are
//    resampled by linear interpolation between the neighbouring slices onto the median spacing
//    (warning naming the gaps). Positions off one line are refused.
//    Enhanced multi-frame CT / MR (per-frame functional groups) and RT Dose grids (Grid Frame Offset
//    Vector, Dose Grid Scaling) load as volumes. Output type: int16 (or uint16 / uint8) when the rescale
//    is integral and the stored range fits, float otherwise.
// Every failure is a util::Error naming the file (or folder) and the reason; a cancelled load throws
// "cancelled"; nothing is returned half-loaded.
//
// Isolation: scanDicom and readDicomSeries run GDCM in a worker process (tessera-dicom-worker,
// DicomDecoder.h), because Debian's GDCM aborts the process on assertions for some malformed files.
// When the worker dies on a file, the scan lists that file as skipped with the reason (the signal and
// GDCM's assertion) and goes on; a read throws util::Error naming it. What the libraries print (codec
// warnings) comes back as warnings instead of going to stderr.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/io/VolumeLoader.h"
#include "core/volume/Volume.h"

namespace tessera::loaders {

// What a viewer shows about a series.
struct DicomMetadata {
  std::string patientName, patientId, studyDescription, studyDate, seriesDescription, modality;
  std::string seriesNumber, sopClass, transferSyntax, bodyPart;
  // What a series chooser shows to tell patients, studies and series apart (DICOM's DA / TM text as
  // stored: "20061012", "143015.000000"; "" when absent).
  std::string patientBirthDate, studyUid, studyTime, seriesDate, seriesTime, kernel;
  std::vector<WindowPreset> windows;
  std::string units;  // "HU" for CT, "Gy" for RT dose, "" otherwise
};

// One frame of an image: a single-frame file or one frame of a multi-frame file.
struct DicomFrame {
  std::filesystem::path file;
  int frame = 0;
  std::string sopInstanceUid;
  bool hasPosition = false;
  glm::dvec3 position{0.0};                        // Image Position (Patient): first pixel's centre, LPS mm
  glm::dvec3 row{1.0, 0.0, 0.0}, column{0.0, 1.0, 0.0};  // Image Orientation (Patient)
  glm::dvec2 pixelSpacing{1.0};                    // (between columns = along a row, between rows)
  double sliceThickness = 0.0;
  double slope = 1.0, intercept = 0.0;
  std::uint64_t pixelDataOffset = 0;  // where the Pixel Data value starts (after its element header)
};

struct DicomSeries {
  std::string uid, label;  // label: "3: Thorax 1.0 B30f (CT, 275 images, 512x512)"
  DicomMetadata meta;
  int rows = 0, columns = 0;
  int bitsAllocated = 16, bitsStored = 16, pixelRepresentation = 0, samplesPerPixel = 1;
  bool floatPixels = false;
  std::vector<DicomFrame> frames;
  std::string notLoadable;  // why it is not a scalar volume, or "" when it loads
  bool secondaryCapture = false;
  int duplicateCopies = 0;  // further copies of SOP instances already listed, left out
  std::uint64_t voxels() const { return std::uint64_t(rows) * std::uint64_t(columns) * frames.size(); }
};

struct DicomScan {
  std::filesystem::path root;
  std::vector<DicomSeries> series;
  std::vector<std::string> skipped;  // "file: reason" for each file that is not a loadable image
  std::map<std::string, std::string> skippedSeries;  // Series Instance UID -> why its files were skipped
  std::vector<std::string> warnings;  // what the decoder's libraries said (GDCM, codecs), once each
  std::size_t filesRead = 0;
};

DicomScan scanDicom(const std::filesystem::path& path, const Progress& progress = {});

// The file or folder a series' messages name.
std::string seriesSource(const DicomSeries& series);

// Index of the series to open by default, or -1 when none loads.
int defaultSeries(const DicomScan& scan);

struct DicomVolume {
  volume::Volume volume;
  DicomMetadata meta;
  std::vector<std::string> warnings;  // what the load corrected or assumed (resampling, tilt, ...)
};

DicomVolume readDicomSeries(const DicomSeries& series, const Progress& progress = {});

// What loadVolumeFile reports for a DICOM volume: details (patient, study, series...), window presets,
// units and warnings.
LoadedVolume loadedFromDicom(DicomVolume volume);

// scanDicom + defaultSeries + readDicomSeries; when nothing loads, the error lists why.
DicomVolume readDicom(const std::filesystem::path& path, const Progress& progress = {});

}  // namespace tessera::loaders
