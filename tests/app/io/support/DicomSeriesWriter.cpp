// SPDX-License-Identifier: MIT
// writeSeries: synthetic DICOM files through GDCM's ImageWriter (geometry via gdcm::Image, the rest of
// the attributes set directly), recompressed with ImageChangeTransferSyntax when asked.
#include "tests/app/io/support/DicomSeriesWriter.h"

#include <stdexcept>

#include "gdcmDICOMDIRGenerator.h"
#include "gdcmImageChangeTransferSyntax.h"
#include "gdcmImageWriter.h"
#include "gdcmUIDGenerator.h"
#include "gdcmWriter.h"

namespace tessera::loaders::testing {
namespace {

void setText(gdcm::DataSet& ds, std::uint16_t g, std::uint16_t e, const gdcm::VR& vr, std::string value) {
  if (value.size() % 2) value += (vr == gdcm::VR::UI) ? '\0' : ' ';
  gdcm::DataElement de(gdcm::Tag(g, e));
  de.SetVR(vr);
  de.SetByteValue(value.data(), std::uint32_t(value.size()));
  ds.Replace(de);
}

}  // namespace

std::vector<SliceSpec> evenSlices(int count, double dz, const glm::dvec3& start) {
  std::vector<SliceSpec> s;
  s.resize(std::size_t(count));
  for (int k = 0; k < count; ++k) {
    s[std::size_t(k)].position = start + glm::dvec3(0.0, 0.0, dz * k);
    s[std::size_t(k)].value = 10 * k;
  }
  return s;
}

std::vector<std::filesystem::path> writeSeries(const std::filesystem::path& dir, const SeriesSpec& spec) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> paths;
  gdcm::UIDGenerator uids;
  for (std::size_t n = 0; n < spec.slices.size(); ++n) {
    const SliceSpec& s = spec.slices[n];
    gdcm::ImageWriter writer;
    gdcm::Image& image = writer.GetImage();
    image.SetNumberOfDimensions(3);  // with 2, GDCM drops the origin's z when it writes the position
    image.SetDimension(2, 1);
    image.SetDimension(0, unsigned(s.columns));
    image.SetDimension(1, unsigned(s.rows));
    image.SetPixelFormat(gdcm::PixelFormat::INT16);
    image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    const double origin[3] = {s.position.x, s.position.y, s.position.z};
    const double cosines[6] = {spec.row.x, spec.row.y, spec.row.z, spec.column.x, spec.column.y, spec.column.z};
    image.SetOrigin(origin);
    image.SetDirectionCosines(cosines);
    image.SetSpacing(0, spec.pixelSpacing.x);
    image.SetSpacing(1, spec.pixelSpacing.y);
    image.SetSpacing(2, 1.0);
    image.SetIntercept(spec.intercept);
    image.SetSlope(spec.slope);
    std::vector<std::int16_t> pixels(std::size_t(s.columns) * std::size_t(s.rows));
    for (int j = 0; j < s.rows; ++j)
      for (int i = 0; i < s.columns; ++i) pixels[std::size_t(j * s.columns + i)] = std::int16_t(storedValue(s.value, i, j));
    gdcm::DataElement px(gdcm::Tag(0x7fe0, 0x0010));
    px.SetByteValue(reinterpret_cast<const char*>(pixels.data()), std::uint32_t(pixels.size() * 2));
    image.SetDataElement(px);
    image.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);

    gdcm::DataSet& ds = writer.GetFile().GetDataSet();
    setText(ds, 0x0008, 0x0016, gdcm::VR::UI, "1.2.840.10008.5.1.4.1.1.2");
    setText(ds, 0x0008, 0x0018, gdcm::VR::UI, uids.Generate());
    setText(ds, 0x0008, 0x0008, gdcm::VR::CS, s.imageType);
    setText(ds, 0x0008, 0x0060, gdcm::VR::CS, spec.modality);
    setText(ds, 0x0008, 0x103E, gdcm::VR::LO, spec.description);
    setText(ds, 0x0010, 0x0010, gdcm::VR::PN, "Test^Synthetic");
    setText(ds, 0x0020, 0x000E, gdcm::VR::UI, spec.seriesUid);
    setText(ds, 0x0020, 0x000D, gdcm::VR::UI, "1.2.826.0.1.3680043.8.498.100");
    setText(ds, 0x0010, 0x0020, gdcm::VR::LO, "TESSERA-TEST");
    setText(ds, 0x0008, 0x0020, gdcm::VR::DA, "20261213");
    setText(ds, 0x0008, 0x0030, gdcm::VR::TM, "120000");
    setText(ds, 0x0020, 0x0010, gdcm::VR::SH, "1");
    setText(ds, 0x0020, 0x0011, gdcm::VR::IS, "7");
    setText(ds, 0x0020, 0x0013, gdcm::VR::IS, std::to_string(spec.slices.size() - n));  // reversed on purpose
    setText(ds, 0x0028, 0x1050, gdcm::VR::DS, "40\\400");
    setText(ds, 0x0028, 0x1051, gdcm::VR::DS, "400\\2000");
    setText(ds, 0x0028, 0x1055, gdcm::VR::LO, "SOFT\\BONE");

    const gdcm::TransferSyntax target = gdcm::TransferSyntax::GetTSType(spec.transferSyntax.c_str());
    gdcm::ImageChangeTransferSyntax change;
    if (target != gdcm::TransferSyntax::ExplicitVRLittleEndian) {
      change.SetTransferSyntax(target);
      change.SetInput(image);
      if (!change.Change()) throw std::runtime_error("GDCM cannot write transfer syntax " + spec.transferSyntax);
      writer.SetImage(change.GetOutput());
    }
    const std::filesystem::path p = dir / (s.fileName.empty() ? "slice-" + std::to_string(n) + ".dcm" : s.fileName);
    writer.SetFileName(p.c_str());
    if (!writer.Write()) throw std::runtime_error("GDCM could not write " + p.string());
    paths.push_back(p);
  }
  return paths;
}

void writeDicomDir(const std::filesystem::path& root, const std::vector<std::filesystem::path>& files) {
  gdcm::DICOMDIRGenerator generator;
  gdcm::Directory::FilenamesType names;
  for (const auto& f : files) names.push_back(f.string());
  generator.SetFilenames(names);
  generator.SetRootDirectory(root.string());
  generator.SetDescriptor("TESSERA");
  if (!generator.Generate()) throw std::runtime_error("GDCM could not generate a DICOMDIR for " + root.string());
  gdcm::Writer writer;
  writer.SetFile(generator.GetFile());
  writer.SetFileName((root / "DICOMDIR").c_str());
  if (!writer.Write()) throw std::runtime_error("GDCM could not write " + (root / "DICOMDIR").string());
}

}  // namespace tessera::loaders::testing
