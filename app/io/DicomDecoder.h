// SPDX-License-Identifier: MIT
#pragma once
// The DICOM loader's GDCM side: the code that parses untrusted files and decodes their pixels.
//
// Debian's GDCM 3.0 stops the whole process on assertions for some malformed files (SIGABRT in
// gdcmAttribute.h, gdcmExplicitDataElement.txx, gdcmFileMetaInformation.cxx, gdcmPixmapReader.cxx...),
// and a pre-check of each thing it asserts on cannot be complete. So this code runs in a process of its
// own, tessera-dicom-worker (DicomWorkerMain.cpp), started for each scan and each series read by
// scanDicom / readDicomSeries (Dicom.h, DicomWorker.cpp); an abort ends the worker and becomes a
// message naming the file. Nothing but that worker (and its tests) calls these functions.
#include <filesystem>
#include <functional>
#include <set>

#include "app/io/Dicom.h"

namespace tessera::loaders::dicom {

// What the worker reports while it works.
struct Watch {
  Progress progress;
  // Called with a file before GDCM reads it and with an empty path when GDCM is done with it, so that
  // the parent knows which file was open when the worker died.
  std::function<void(const std::filesystem::path&)> opening;
};

// scanDicom's work, leaving out the files in `exclude` (files that ended an earlier worker).
DicomScan scanHere(const std::filesystem::path& path, const std::set<std::filesystem::path>& exclude,
                   const Watch& watch);

// readDicomSeries's work.
DicomVolume readSeriesHere(const DicomSeries& series, const Watch& watch);

}  // namespace tessera::loaders::dicom
