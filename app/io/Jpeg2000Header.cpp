// SPDX-License-Identifier: MIT
// The SIZ marker segment of a JPEG 2000 codestream (Jpeg2000Header.h).
#include "app/io/Jpeg2000Header.h"

namespace tessera::loaders::dicom {

std::optional<Jpeg2000Component> jpeg2000FirstComponent(const std::uint8_t* data, std::size_t size) {
  // SOC, SIZ, Lsiz(2) Rsiz(2) Xsiz Ysiz XOsiz YOsiz XTsiz YTsiz XTOsiz YTOsiz (4 each) Csiz(2), then
  // per component Ssiz XRsiz YRsiz (1 each): the first Ssiz is 42 bytes after SOC.
  constexpr std::size_t kFirstSsiz = 2 + 2 + 2 + 2 + 8 * 4 + 2;
  for (std::size_t i = 0; i + kFirstSsiz < size; ++i) {
    if (!(data[i] == 0xFF && data[i + 1] == 0x4F && data[i + 2] == 0xFF && data[i + 3] == 0x51)) continue;
    const unsigned length = unsigned(data[i + 4]) << 8 | data[i + 5];
    const unsigned components = unsigned(data[i + 40]) << 8 | data[i + 41];
    if (components < 1 || length != 38 + 3 * components) return std::nullopt;  // not a sound SIZ
    const std::uint8_t ssiz = data[i + kFirstSsiz];
    const int precision = (ssiz & 0x7F) + 1;
    if (precision > 38) return std::nullopt;
    return Jpeg2000Component{(ssiz & 0x80) != 0, precision};
  }
  return std::nullopt;
}

}  // namespace tessera::loaders::dicom
