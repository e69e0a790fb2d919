// SPDX-License-Identifier: MIT
#pragma once
// The benchmark scenes read from the project's shared data (../shared/data, shared/data/README.md)
// through the application's loaders (app/io: GDCM for DICOM, VTK's NIfTI reader), so that core/ stays
// free of both:
//   chest    the LIDC-IDRI-0314 chest CT series (275 DICOM slices 512x512, int16 HU after the rescale),
//            the default series of ct-chest-lidc0314/;
//   bonsai, engine, heptane, fuel
//            the Open SciVis volumes of scivis/ (NIfTI, uint8, haze removed).
// A missing file is a util::Error naming the path (never a silent skip).
#include <filesystem>
#include <string>
#include <vector>

#include "tests/bench/BenchScenes.h"

namespace tessera::bench {

// The names loadSharedScene knows.
const std::vector<std::string>& sharedSceneNames();
bool isScivisScene(const std::string& name);

// Reads the scene from sharedDir (the folder holding ct-chest-lidc0314/ and scivis/).
BenchVolume loadSharedScene(const std::string& name, const std::filesystem::path& sharedDir);

}  // namespace tessera::bench
