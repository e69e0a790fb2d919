// SPDX-License-Identifier: MIT
#pragma once
// A structural check of a DICOM file before GDCM parses it. Debian's GDCM 3.0 believes element
// lengths (a 244-byte file can make it allocate and zero 1 GiB) and stops the whole process on
// assertions for some malformed elements, so every file is walked here first, element by element:
// each declared length must fit in what is left of the file (or of the enclosing sequence or item),
// undefined lengths are allowed only where DICOM allows them (sequences, items, encapsulated pixel
// data (7FE0,0010), UN) and must end in their delimiter, nesting is at most 16 deep. Only element headers are
// read, so the check costs little even for large files. The meta header is explicit VR little
// endian; the data set follows its transfer syntax (implicit, explicit little or big endian; a
// deflated data set is not walked). Files without the DICM preamble are walked from the start, in
// the encoding their first element shows.
#include <filesystem>
#include <string>

namespace tessera::loaders::dicom {

// "" when the structure is sound, else the reason ("element (7FE0,0010) claims 1073741824 bytes,
// 212 are left").
std::string checkStructure(const std::filesystem::path& file);

}  // namespace tessera::loaders::dicom
