// SPDX-License-Identifier: MIT
// loadVolumeFile: the reader for a file name's extension.
#include "app/io/VolumeLoader.h"

#include <algorithm>
#include <cctype>

#include "core/util/Error.h"

namespace tessera::loaders {

LoadedVolume loadVolumeFile(const std::filesystem::path& path, const Progress& progress) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".nrrd" || ext == ".nhdr") {
    std::string encoding;
    auto v = std::make_shared<volume::Volume>(readNrrdAnyEncoding(path, progress, &encoding));
    return {std::move(v), "nrrd (" + encoding + ")"};
  }
  const std::string name = path.filename().string();
  if (ext == ".nii" || (ext == ".gz" && name.size() > 7 && name.compare(name.size() - 7, 7, ".nii.gz") == 0))
    return {std::make_shared<volume::Volume>(readNifti(path, progress)), "nifti"};
  if (ext == ".mha" || ext == ".mhd")
    return {std::make_shared<volume::Volume>(readMetaImage(path, progress)), "metaimage"};
  throw util::Error(path.string(), "",
                    "unknown file type '" + ext + "' (Tessera loads .nrrd, .nhdr, .nii, .nii.gz, .mha and .mhd here)");
}

}  // namespace tessera::loaders
