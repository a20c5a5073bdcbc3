#pragma once
// Whether text is well-formed UTF-8 (RFC 3629). XML is UTF-8 unless it says
// otherwise, and TinyXML (under urdfdom) skips a multi-byte sequence by its
// lead byte's length without looking for the end of the text, so a sequence
// cut short at the end reads past the buffer (found by fuzz_urdf). Readers
// check their text here first and refuse it with the offset.

#include <cstddef>
#include <optional>
#include <string_view>

namespace fvp {

/// Offset of the first byte that does not start a well-formed UTF-8
/// sequence (a stray continuation byte, an overlong form, a surrogate, a
/// code point past U+10FFFF, or a sequence cut short); none when all do.
inline std::optional<std::size_t> firstInvalidUtf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    if (lead < 0x80) {
      ++i;
      continue;
    }
    // Sequence length and the range of its second byte (RFC 3629, table 3-7
    // of the Unicode standard); the bytes after it are 0x80-0xBF.
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) length = 2;
    else if (lead == 0xE0) length = 3, low = 0xA0;
    else if (lead == 0xED) length = 3, high = 0x9F;
    else if (lead >= 0xE1 && lead <= 0xEF) length = 3;
    else if (lead == 0xF0) length = 4, low = 0x90;
    else if (lead == 0xF4) length = 4, high = 0x8F;
    else if (lead >= 0xF1 && lead <= 0xF3) length = 4;
    else return i;
    if (text.size() - i < length) return i;
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if (next < (k == 1 ? low : 0x80) || next > (k == 1 ? high : 0xBF)) return i;
    }
    i += length;
  }
  return std::nullopt;
}

}  // namespace fvp
