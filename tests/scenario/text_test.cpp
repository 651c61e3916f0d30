// Text from input: UTF-8 against RFC 3629's table (Sec. 4), and the printable form messages echo.
#include <gtest/gtest.h>

#include <string>

#include "ccsim/scenario/text.hpp"

using namespace ccsim::scenario;

TEST(Text, Utf8AcceptsEveryWellFormedSequenceLength) {
  EXPECT_TRUE(validUtf8(""));
  EXPECT_TRUE(validUtf8("plain ASCII"));
  EXPECT_TRUE(validUtf8("\xc3\xa9"));          // U+00E9
  EXPECT_TRUE(validUtf8("\xe2\x82\xac"));      // U+20AC
  EXPECT_TRUE(validUtf8("\xf0\x9f\x9a\x80"));  // U+1F680
  EXPECT_TRUE(validUtf8("\xf4\x8f\xbf\xbf"));  // U+10FFFF, the last code point
  EXPECT_EQ(utf8SequenceLength("a\xe2\x82\xac", 1), 3u);
}

TEST(Text, Utf8RefusesOverlongSurrogatesTruncationAndPastTheLastCodePoint) {
  EXPECT_FALSE(validUtf8("\xc0\xaf"));          // '/' in two bytes
  EXPECT_FALSE(validUtf8("\xe0\x80\xaf"));      // '/' in three
  EXPECT_FALSE(validUtf8("\xed\xa0\x80"));      // U+D800, a surrogate
  EXPECT_FALSE(validUtf8("\xf4\x90\x80\x80"));  // U+110000
  EXPECT_FALSE(validUtf8("\xe2\x82"));          // truncated
  EXPECT_FALSE(validUtf8("\x80"));              // a lone continuation byte
  EXPECT_FALSE(validUtf8("\xff"));
}

TEST(Text, PrintableEscapesControlsAndInvalidBytesAndCutsLongText) {
  EXPECT_EQ(printable("a\nb\x7f"), "a\\x0ab\\x7f");
  EXPECT_EQ(printable("caf\xc3\xa9"), "caf\xc3\xa9");       // valid UTF-8 shown as it is
  EXPECT_EQ(printable("x\xc0\xafy"), "x\\xc0\\xafy");       // an overlong form byte by byte
  EXPECT_EQ(printable("abcdef", 3), "abc... (6 bytes)");
  EXPECT_EQ(quoted("abc"), "'abc'");
  EXPECT_EQ(quoted(std::string(100, 'z')), "'" + std::string(80, 'z') + "'... (100 bytes)");
}
