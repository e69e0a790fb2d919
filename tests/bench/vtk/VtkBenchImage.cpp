// SPDX-License-Identifier: MIT
#include "tests/bench/vtk/VtkBenchImage.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "core/util/Error.h"

namespace tessera::vtkbench {

void writePpm(const render::Image& img, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw util::Error(path.string(), "", "cannot open for writing");
  out << "P6\n" << img.width << " " << img.height << "\n255\n";
  const std::size_t n = std::size_t(img.width) * img.height;
  std::vector<char> bytes(n * 3);
  for (std::size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c)
      bytes[p * 3 + c] = char(std::lround(std::clamp(img.rgba[p * 4 + c], 0.0f, 1.0f) * 255.0f));
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.close();
  if (!out) throw util::Error(path.string(), "", "write failed");
}

render::Image readPpm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw util::Error(path.string(), "", "missing");
  std::string magic;
  int w = 0, h = 0, maxval = 0;
  in >> magic >> w >> h >> maxval;
  if (magic != "P6" || w <= 0 || h <= 0 || maxval != 255)
    throw util::Error(path.string(), "", "not an 8-bit PPM");
  in.get();  // the one whitespace after maxval
  std::vector<unsigned char> bytes(std::size_t(w) * h * 3);
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!in) throw util::Error(path.string(), "", "truncated");
  render::Image img(w, h);
  for (std::size_t p = 0; p < std::size_t(w) * h; ++p) {
    for (int c = 0; c < 3; ++c) img.rgba[p * 4 + c] = bytes[p * 3 + c] / 255.0f;
    img.rgba[p * 4 + 3] = (bytes[p * 3] | bytes[p * 3 + 1] | bytes[p * 3 + 2]) ? 1.0f : 0.0f;
  }
  return img;
}

}  // namespace tessera::vtkbench
