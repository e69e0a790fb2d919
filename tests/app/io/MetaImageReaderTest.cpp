// SPDX-License-Identifier: MIT
// MetaImage (app/io/MetaImageReader.cpp): attached and detached data, byte orders, zlib compression,
// the TransformMatrix convention, a file written by VTK's own writer, and refusals.
#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cstring>
#include <fstream>

#include "app/io/VolumeLoader.h"
#include "tests/app/io/LoaderChecks.h"
#include "vtkImageData.h"
#include "vtkMetaImageWriter.h"
#include "vtkSmartPointer.h"

namespace tessera::loaders {
namespace {

namespace fs = std::filesystem;

// 4x3x2 int16 voxels valued i * 3 - 7, in the given byte order.
std::string voxels16(bool big) {
  std::string out;
  for (int i = 0; i < 24; ++i) {
    const std::int16_t v = std::int16_t(i * 3 - 7);
    char b[2];
    std::memcpy(b, &v, 2);
    if (big != (std::endian::native == std::endian::big)) std::swap(b[0], b[1]);
    out.append(b, 2);
  }
  return out;
}

std::string zlibCompress(const std::string& data) {
  uLongf size = compressBound(uLong(data.size()));
  std::string out(size, '\0');
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data.data()),
                      uLong(data.size()), 6),
            Z_OK);
  out.resize(size);
  return out;
}

const char* kHeader =
    "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\nElementSpacing = 0.5 0.75 2\n"
    "Offset = 10 -20 30\n";

class MetaImage : public LoaderTest {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  void expectVoxels(const volume::Volume& v) {
    ASSERT_EQ(v.dims(), glm::ivec3(4, 3, 2));
    for (int i = 0; i < 24; ++i) ASSERT_EQ(v.value(i % 4, (i / 4) % 3, i / 12), i * 3 - 7) << i;
  }
};

TEST_F(MetaImage, AttachedDataWithATransformMatrix) {
  // Axis i points along +y, axis j along -x, axis k along +z (a 90 degree turn about z).
  const fs::path p = write("a.mha", std::string(kHeader) +
                                        "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nBinaryData = True\n"
                                        "BinaryDataByteOrderMSB = False\nElementDataFile = LOCAL\n" +
                                        voxels16(false));
  const LoadedVolume l = loadVolumeFile(p);
  EXPECT_EQ(l.format, "metaimage");
  expectVoxels(*l.volume);
  const glm::dvec3 w = l.volume->geometry().indexToWorld(glm::dvec3(1, 1, 1));
  // origin + 1 * 0.5 * (0, 1, 0) + 1 * 0.75 * (-1, 0, 0) + 1 * 2 * (0, 0, 1)
  EXPECT_NEAR(w.x, 10 - 0.75, 1e-12);
  EXPECT_NEAR(w.y, -20 + 0.5, 1e-12);
  EXPECT_NEAR(w.z, 30 + 2, 1e-12);
}

TEST_F(MetaImage, DetachedBigEndianDataAfterAHeaderSize) {
  write("d.raw", "HEAD" + voxels16(true));
  const fs::path p = write("d.mhd", std::string(kHeader) + "BinaryDataByteOrderMSB = True\nHeaderSize = 4\n"
                                                            "ElementDataFile = d.raw\n");
  expectVoxels(readMetaImage(p));
  write("e.raw", "some leading bytes" + voxels16(false));
  expectVoxels(readMetaImage(write("e.mhd", std::string(kHeader) + "HeaderSize = -1\nElementDataFile = e.raw\n")));
}

TEST_F(MetaImage, CompressedData) {
  const std::string packed = zlibCompress(voxels16(false));
  const fs::path p = write("c.mha", std::string(kHeader) + "CompressedData = True\nCompressedDataSize = " +
                                        std::to_string(packed.size()) + "\nElementDataFile = LOCAL\n" + packed);
  expectVoxels(readMetaImage(p));
  const fs::path cut = write("cut.mha", std::string(kHeader) + "CompressedData = True\nElementDataFile = LOCAL\n" +
                                            packed.substr(0, packed.size() / 2));
  expectRefused(cut, "ends early");
}

// A file from VTK's own writer reads back with the same voxels, spacing and origin.
TEST_F(MetaImage, FilesWrittenByVtkLoad) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(5, 4, 3);
  image->SetSpacing(0.7, 0.8, 2.5);
  image->SetOrigin(-5, 6, 7);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* p = static_cast<short*>(image->GetScalarPointer());
  for (int i = 0; i < 60; ++i) p[i] = short(i * 11 - 300);
  auto writer = vtkSmartPointer<vtkMetaImageWriter>::New();
  writer->SetInputData(image);
  const fs::path mhd = dir_ / "vtk.mhd";
  writer->SetFileName(mhd.string().c_str());
  writer->SetRAWFileName((dir_ / "vtk.raw").string().c_str());
  writer->SetCompression(false);
  writer->Write();
  const volume::Volume v = readMetaImage(mhd);
  EXPECT_EQ(v.dims(), glm::ivec3(5, 4, 3));
  EXPECT_NEAR(v.geometry().spacing.z, 2.5, 1e-9);
  EXPECT_NEAR(v.geometry().origin.x, -5.0, 1e-9);
  EXPECT_EQ(v.value(4, 3, 2), 59 * 11 - 300);
}

TEST_F(MetaImage, BrokenHeadersAreRefusedNamingTheField) {
  const std::string tail = "ElementDataFile = LOCAL\n" + voxels16(false);
  expectRefused(write("nodim.mha", "NDims = 3\nElementType = MET_SHORT\n" + tail), "DimSize");
  expectRefused(write("long.mha", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_LONG_LONG\n" + tail),
                "'MET_LONG_LONG' is not supported");
  expectRefused(write("mesh.mha", "ObjectType = Mesh\nNDims = 3\n" + tail), "not an Image");
  expectRefused(write("rgb.mha", std::string(kHeader) + "ElementNumberOfChannels = 3\n" + tail), "one channel");
  expectRefused(write("short.mha", std::string(kHeader) + "ElementDataFile = LOCAL\n" + voxels16(false).substr(0, 40)),
                "expected");
  expectRefused(write("list.mhd", std::string(kHeader) + "ElementDataFile = LIST\n"), "multi-file");
  expectRefused(write("flat.mha", std::string(kHeader) + "TransformMatrix = 1 0 0 1 0 0 0 0 1\n" + tail), "parallel");
  expectRefused(write("noend.mha", std::string(kHeader)), "ElementDataFile");
}

}  // namespace
}  // namespace tessera::loaders
