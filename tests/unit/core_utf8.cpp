// UTF-8 well-formedness: what protobuf would refuse to serialize is found, with its offset.
#include <gtest/gtest.h>

#include <string>

#include "hotbed/core/utf8.h"

using hotbed::first_invalid_utf8;

TEST(Utf8, WellFormedTextPasses) {
  EXPECT_FALSE(first_invalid_utf8(""));
  EXPECT_FALSE(first_invalid_utf8("x,y,z,diameter\n0.01,0.0005,0.02,0.001\n"));
  EXPECT_FALSE(first_invalid_utf8("ΔP/(W/A) ≈ 1 — 110 °C, 𝜀"));  // 2-, 3- and 4-byte forms
}

TEST(Utf8, TheFirstBadByteIsNamed) {
  EXPECT_EQ(first_invalid_utf8("ab\xff"
                               "cd"),
            2u);                                          // never a UTF-8 byte
  EXPECT_EQ(first_invalid_utf8("a\xc3"), 1u);             // truncated two-byte form
  EXPECT_EQ(first_invalid_utf8("a\xc3(b"), 1u);           // bad continuation
  EXPECT_EQ(first_invalid_utf8("\xc0\xaf"), 0u);          // overlong "/"
  EXPECT_EQ(first_invalid_utf8("ok \xed\xa0\x80"), 3u);   // a surrogate, U+D800
  EXPECT_EQ(first_invalid_utf8("\xf4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(first_invalid_utf8("°\x80"), 2u);             // a lone continuation byte
}
