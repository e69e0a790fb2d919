// SPDX-License-Identifier: MIT
// NIfTI-1 (.nii, .nii.gz) through VTK's vtkNIFTIImageReader: voxels, then the patient geometry from the
// sform (preferred when its code is set) or the qform, converted from NIfTI's RAS to Tessera's LPS
// (x and y negated), and the rescale slope / intercept applied (float voxels when they change values).
#include <cmath>

#include "app/io/VolumeLoader.h"
#include "core/util/Error.h"
#include "plugins/RenderingTessera/TesseraVtkConversion.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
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

}  // namespace

volume::Volume readNifti(const std::filesystem::path& path, const Progress& progress) {
  const std::string source = path.string();
  auto reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
  if (!reader->CanReadFile(source.c_str()))
    throw util::Error(source, "", "not a NIfTI-1 file (no valid header)");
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
  if (form) placeInLps(image, form);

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
