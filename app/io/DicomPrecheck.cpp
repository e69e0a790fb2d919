// SPDX-License-Identifier: MIT
// checkStructure: an element-header walk over a DICOM file with bounds on every length.
#include "app/io/DicomPrecheck.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace tessera::loaders::dicom {
namespace {

constexpr std::uint32_t kUndefined = 0xFFFFFFFFu;
constexpr std::uint32_t kItem = 0xFFFEE000u, kItemEnd = 0xFFFEE00Du, kSequenceEnd = 0xFFFEE0DDu;
constexpr int kMaxDepth = 16;
constexpr std::uint64_t kMaxElements = 2'000'000;

std::string tagName(std::uint32_t tag) {
  char b[16];
  std::snprintf(b, sizeof b, "(%04X,%04X)", unsigned(tag >> 16), unsigned(tag & 0xFFFF));
  return b;
}

class Walker {
 public:
  explicit Walker(const std::filesystem::path& file) : in_(file, std::ios::binary) {
    in_.seekg(0, std::ios::end);
    size_ = in_ ? std::uint64_t(in_.tellg()) : 0;
  }

  std::string run() {
    if (!in_ || size_ < 8) return "too short for a DICOM file";
    std::uint64_t pos = 0;
    unsigned char head[132] = {};
    if (!read(0, head, std::size_t(std::min<std::uint64_t>(size_, 132)))) return "cannot be read";
    if (size_ >= 132 && std::memcmp(head + 128, "DICM", 4) == 0) {
      pos = 132;
      explicit_ = true;
      big_ = false;
      if (!meta(pos)) return error_;
      if (syntax_ == "1.2.840.10008.1.2.1.99") return {};  // deflated: GDCM inflates and parses it
      explicit_ = syntax_ != "1.2.840.10008.1.2";
      big_ = syntax_ == "1.2.840.10008.1.2.2";
    } else {
      // No preamble: the first element shows the encoding (a VR of two capitals, or a length).
      explicit_ = head[4] >= 'A' && head[4] <= 'Z' && head[5] >= 'A' && head[5] <= 'Z';
      big_ = false;
    }
    if (!elements(pos, size_, false, 0)) return error_;
    return {};
  }

 private:
  bool read(std::uint64_t pos, void* out, std::size_t n) {
    if (pos + n > size_) return false;
    in_.seekg(std::streamoff(pos));
    in_.read(static_cast<char*>(out), std::streamsize(n));
    return bool(in_);
  }
  std::uint16_t u16(const unsigned char* p) const { return big_ ? std::uint16_t(p[0] << 8 | p[1]) : std::uint16_t(p[1] << 8 | p[0]); }
  std::uint32_t u32(const unsigned char* p) const {
    return big_ ? std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3]
                : std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[1]) << 8 | p[0];
  }
  bool fail(const std::string& why) {
    error_ = why;
    return false;
  }

  struct Header {
    std::uint32_t tag = 0, length = 0;
    char vr[3] = {0, 0, 0};
    std::uint64_t valueAt = 0;
  };

  bool header(std::uint64_t pos, std::uint64_t end, Header& h) {
    unsigned char b[12];
    if (pos + 8 > end || !read(pos, b, 8)) return fail("an element header at byte " + std::to_string(pos) + " is cut off");
    h.tag = std::uint32_t(u16(b)) << 16 | u16(b + 2);
    if ((h.tag >> 16) == 0xFFFE || !explicit_) {  // items and delimiters are always tag + 4-byte length
      h.length = u32(b + 4);
      h.valueAt = pos + 8;
      h.vr[0] = 0;
      return true;
    }
    h.vr[0] = char(b[4]);
    h.vr[1] = char(b[5]);
    // Only the VRs of the standard (PS3.5 6.2): GDCM reads an unknown one with a 4-byte length.
    static const char kVrs[] = "AEASATCSDADSDTFLFDISLOLTOBODOFOLOVOWPNSHSLSQSSSTSVTMUCUIULUNURUSUTUV";
    bool known = false;
    for (std::size_t i = 0; i + 1 < sizeof kVrs; i += 2) known = known || (h.vr[0] == kVrs[i] && h.vr[1] == kVrs[i + 1]);
    if (!known) return fail("element " + tagName(h.tag) + " has no valid value representation");
    static const char* kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
    bool longForm = false;
    for (const char* l : kLong) longForm = longForm || (h.vr[0] == l[0] && h.vr[1] == l[1]);
    if (longForm) {
      if (pos + 12 > end || !read(pos, b, 12)) return fail("element " + tagName(h.tag) + "'s header is cut off");
      h.length = u32(b + 8);
      h.valueAt = pos + 12;
    } else {
      h.length = u16(b + 6);
      h.valueAt = pos + 8;
    }
    return true;
  }

  // The meta group (explicit VR little endian), keeping the transfer syntax.
  bool meta(std::uint64_t& pos) {
    for (;;) {
      unsigned char b[2];
      if (!read(pos, b, 2) || u16(b) != 0x0002) return true;
      Header h;
      if (!header(pos, size_, h)) return false;
      if (h.length == kUndefined || h.valueAt + h.length > size_)
        return fail("meta element " + tagName(h.tag) + " claims more bytes than the file holds");
      if (h.tag == 0x00020010 && h.length < 128) {
        char v[128] = {};
        read(h.valueAt, v, h.length);
        syntax_.assign(v, h.length);
        while (!syntax_.empty() && (syntax_.back() == '\0' || syntax_.back() == ' ')) syntax_.pop_back();
      }
      pos = h.valueAt + h.length;
    }
  }

  // Elements from pos up to end, or (untilDelimiter) up to the item-end delimiter.
  bool elements(std::uint64_t& pos, std::uint64_t end, bool untilDelimiter, int depth) {
    if (depth > kMaxDepth) return fail("sequences are nested more than " + std::to_string(kMaxDepth) + " deep");
    while (pos < end) {
      if (++count_ > kMaxElements) return fail("more than 2 million elements");
      Header h;
      if (!header(pos, end, h)) return false;
      if (h.tag == kItemEnd) {
        if (!untilDelimiter) return fail("an item delimiter " + tagName(h.tag) + " outside an item at byte " + std::to_string(pos));
        pos = h.valueAt;
        return true;
      }
      if (h.tag == kItem || h.tag == kSequenceEnd)
        return fail("a stray item tag " + tagName(h.tag) + " at byte " + std::to_string(pos));
      const bool sequence = (h.vr[0] == 'S' && h.vr[1] == 'Q') || (!explicit_ && h.length == kUndefined);
      const bool fragments = h.length == kUndefined && !sequence;  // encapsulated pixel data, UN, OB
      if (h.length == kUndefined) {
        // Encapsulated pixel data is the one OB / OW element with an undefined length (GDCM asserts
        // on any other).
        const bool pixelData = h.tag == 0x7FE00010u && h.vr[0] == 'O' && (h.vr[1] == 'B' || h.vr[1] == 'W');
        const bool allowed = sequence || pixelData || (h.vr[0] == 'U' && h.vr[1] == 'N');
        if (!allowed) return fail("element " + tagName(h.tag) + " has an undefined length, which its VR does not allow");
        pos = h.valueAt;
        if (!items(pos, end, true, !fragments, depth + 1)) return false;
        continue;
      }
      if (h.valueAt + h.length > end)
        return fail("element " + tagName(h.tag) + " claims " + std::to_string(h.length) + " bytes, " +
                    std::to_string(end > h.valueAt ? end - h.valueAt : 0) + " are left (truncated or damaged)");
      if (sequence) {
        std::uint64_t inner = h.valueAt;
        if (!items(inner, h.valueAt + h.length, false, true, depth + 1)) return false;
      }
      pos = h.valueAt + h.length;
    }
    if (untilDelimiter) return fail("an item of undefined length has no delimiter");
    return true;
  }

  // Items of a sequence (their content walked as elements) or fragments (content skipped).
  bool items(std::uint64_t& pos, std::uint64_t end, bool untilDelimiter, bool nested, int depth) {
    while (pos < end) {
      Header h;
      if (!header(pos, end, h)) return false;
      if (h.tag == kSequenceEnd) {
        if (!untilDelimiter) return fail("a sequence delimiter in a sequence of defined length");
        pos = h.valueAt;
        return true;
      }
      if (h.tag != kItem) return fail("expected an item in a sequence, found " + tagName(h.tag));
      if (h.length == kUndefined) {
        if (!nested) return fail("a pixel-data fragment of undefined length");
        pos = h.valueAt;
        if (!elements(pos, end, true, depth)) return false;
        continue;
      }
      if (h.valueAt + h.length > end)
        return fail("an item claims " + std::to_string(h.length) + " bytes, " +
                    std::to_string(end > h.valueAt ? end - h.valueAt : 0) + " are left");
      if (nested) {
        std::uint64_t inner = h.valueAt;
        if (!elements(inner, h.valueAt + h.length, false, depth)) return false;
      }
      pos = h.valueAt + h.length;
    }
    if (untilDelimiter) return fail("a sequence of undefined length has no delimiter (truncated?)");
    return true;
  }

  std::ifstream in_;
  std::uint64_t size_ = 0, count_ = 0;
  bool explicit_ = true, big_ = false;
  std::string syntax_, error_;
};

}  // namespace

std::string checkStructure(const std::filesystem::path& file) { return Walker(file).run(); }

}  // namespace tessera::loaders::dicom
