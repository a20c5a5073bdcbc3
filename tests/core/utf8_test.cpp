// firstInvalidUtf8 against the byte sequences RFC 3629 allows and forbids.

#include <gtest/gtest.h>

#include <fvp/core/utf8.hpp>
#include <string>

namespace fvp {
namespace {

TEST(Utf8, WellFormedTextPasses) {
  EXPECT_FALSE(firstInvalidUtf8(""));
  EXPECT_FALSE(firstInvalidUtf8("<robot name='ur5'/>"));
  EXPECT_FALSE(firstInvalidUtf8("caf\xC3\xA9"));                   // U+00E9
  EXPECT_FALSE(firstInvalidUtf8("\xE2\x82\xAC 5"));                // U+20AC
  EXPECT_FALSE(firstInvalidUtf8("\xF0\x9F\x8D\x8F"));              // U+1F34F
  EXPECT_FALSE(firstInvalidUtf8("\xEF\xBF\xBD\xF4\x8F\xBF\xBF"));  // U+FFFD, U+10FFFF
}

TEST(Utf8, TheFirstBadByteIsFound) {
  EXPECT_EQ(firstInvalidUtf8("ab\x80"), 2u);              // a continuation byte alone
  EXPECT_EQ(firstInvalidUtf8("name=\"s\xE9\xE9\""), 7u);  // a lead byte without its tail
  EXPECT_EQ(firstInvalidUtf8("x\xE9"), 1u);               // cut short by the end
  EXPECT_EQ(firstInvalidUtf8("\xE2\x82"), 0u);
  EXPECT_EQ(firstInvalidUtf8("\xC0\xAF"), 0u);                 // overlong '/'
  EXPECT_EQ(firstInvalidUtf8("\xE0\x80\xAF"), 0u);             // overlong, three bytes
  EXPECT_EQ(firstInvalidUtf8("\xED\xA0\x80"), 0u);             // a UTF-16 surrogate
  EXPECT_EQ(firstInvalidUtf8("\xF4\x90\x80\x80"), 0u);         // past U+10FFFF
  EXPECT_EQ(firstInvalidUtf8("ok\xF5\x80\x80\x80"), 2u);       // no such lead byte
  EXPECT_EQ(firstInvalidUtf8(std::string("a\0\xFF", 3)), 2u);  // NUL is text, 0xFF is not
}

}  // namespace
}  // namespace fvp
