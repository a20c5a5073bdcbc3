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

namespace detail {

/// A UTF-8 sequence's length and the range of its second byte, from its lead
/// byte (RFC 3629; table 3-7 of the Unicode standard). Length 0: not a lead.
struct Utf8Lead {
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;
};

inline Utf8Lead utf8Lead(unsigned char b) {
  if (b >= 0xC2 && b <= 0xDF) return {2};
  if (b == 0xE0) return {3, 0xA0, 0xBF};  // no overlong forms
  if (b == 0xED) return {3, 0x80, 0x9F};  // no UTF-16 surrogates
  if (b >= 0xE1 && b <= 0xEF) return {3};
  if (b == 0xF0) return {4, 0x90, 0xBF};  // no overlong forms
  if (b >= 0xF1 && b <= 0xF3) return {4};
  if (b == 0xF4) return {4, 0x80, 0x8F};  // nothing past U+10FFFF
  return {};
}

}  // namespace detail

/// Offset of the first byte that does not start a well-formed UTF-8
/// sequence (a stray continuation byte, an overlong form, a surrogate, a
/// code point past U+10FFFF, or a sequence cut short); none when all do.
inline std::optional<std::size_t> firstInvalidUtf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
    if (byte(0) < 0x80) {
      ++i;
      continue;
    }
    const detail::Utf8Lead lead = detail::utf8Lead(byte(0));
    if (lead.length == 0 || text.size() - i < lead.length) return i;
    if (byte(1) < lead.low || byte(1) > lead.high) return i;
    for (std::size_t k = 2; k < lead.length; ++k)
      if (byte(k) < 0x80 || byte(k) > 0xBF) return i;
    i += lead.length;
  }
  return std::nullopt;
}

}  // namespace fvp
