// SPDX-License-Identifier: MIT
#pragma once
// What a JPEG 2000 codestream says about its first component (ISO/IEC 15444-1 Annex A.5.1, the SIZ
// marker segment: Ssiz bit 7 is the sign, bits 0-6 the precision minus one). The DICOM decoder compares
// it with Pixel Representation and Bits Stored: encoders disagree with the header in both directions.
#include <cstddef>
#include <cstdint>
#include <optional>

namespace tessera::loaders::dicom {

struct Jpeg2000Component {
  bool isSigned = false;
  int precision = 0;  // bits, 1..38
};

// The first component of the first SIZ marker segment (after SOC, FF4F FF51) within `data` (a raw
// codestream or one wrapped in JP2 boxes); nullopt when there is none or it is cut short.
std::optional<Jpeg2000Component> jpeg2000FirstComponent(const std::uint8_t* data, std::size_t size);

}  // namespace tessera::loaders::dicom
