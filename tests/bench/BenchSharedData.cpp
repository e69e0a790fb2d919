// SPDX-License-Identifier: MIT
#include "tests/bench/BenchSharedData.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "app/io/VolumeLoader.h"
#include "core/util/Error.h"

namespace tessera::bench {
namespace {

const std::vector<std::string> kScivis{"bonsai", "engine", "heptane", "fuel"};

std::string describe(const volume::Volume& v) {
  const glm::ivec3 d = v.dims();
  const glm::dvec3 s = v.geometry().spacing;
  char text[160];
  std::snprintf(text, sizeof text, "%dx%dx%d %s, spacing %.4g x %.4g x %.4g mm", d.x, d.y, d.z,
                std::string(volume::voxelTypeName(v.type())).c_str(), s.x, s.y, s.z);
  return text;
}

}  // namespace

const std::vector<std::string>& sharedSceneNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"chest"};
    n.insert(n.end(), kScivis.begin(), kScivis.end());
    return n;
  }();
  return names;
}

bool isScivisScene(const std::string& name) {
  return std::find(kScivis.begin(), kScivis.end(), name) != kScivis.end();
}

BenchVolume loadSharedScene(const std::string& name, const std::filesystem::path& sharedDir) {
  const bool chest = name == "chest";
  if (!chest && !isScivisScene(name)) throw util::Error("<scene>", "", "unknown shared scene " + name);
  const std::filesystem::path p =
      chest ? sharedDir / "ct-chest-lidc0314" : sharedDir / "scivis" / (name + ".nii.gz");
  if (!std::filesystem::exists(p))
    throw util::Error(p.string(), "",
                      "shared data missing (pass --shared-data DIR: the folder of shared/data/README.md)");
  const auto t0 = std::chrono::steady_clock::now();
  loaders::LoadedVolume loaded = loaders::loadVolumeFile(p);
  BenchVolume b;
  b.preparationMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  b.name = name;
  b.preparation = chest ? "read DICOM series (GDCM)" : "read NIfTI (VTK)";
  b.description =
      (chest ? "chest CT LIDC-IDRI-0314, " : "Open SciVis " + name + ", ") + describe(*loaded.volume);
  b.volume = std::move(loaded.volume);
  return b;
}

}  // namespace tessera::bench
