// UTF-8 validation (RFC 3629): what the JSON and JUnit reports may hold.
#include "cosim/utf8.h"

#include <gtest/gtest.h>

namespace cosim {
namespace {

TEST(Utf8, WellFormedTextPasses) {
  EXPECT_EQ(FirstInvalidUtf8(""), std::nullopt);
  EXPECT_EQ(FirstInvalidUtf8("plain ASCII\n"), std::nullopt);
  EXPECT_EQ(FirstInvalidUtf8("caf\xC3\xA9 \xE2\x9C\x93 \xF0\x9F\x99\x82 \xF4\x8F\xBF\xBF"), std::nullopt);
}

TEST(Utf8, IllFormedTextIsFoundAtItsFirstBadByte) {
  EXPECT_EQ(FirstInvalidUtf8("caf\xE9"), 3u) << "Latin-1";
  EXPECT_EQ(FirstInvalidUtf8("ab\x80"), 2u) << "a lone continuation byte";
  EXPECT_EQ(FirstInvalidUtf8("\xC0\xAF"), 0u) << "overlong /";
  EXPECT_EQ(FirstInvalidUtf8("\xE0\x80\xAF"), 0u) << "overlong, 3 bytes";
  EXPECT_EQ(FirstInvalidUtf8("x\xED\xA0\x80"), 1u) << "a surrogate (U+D800)";
  EXPECT_EQ(FirstInvalidUtf8("\xF4\x90\x80\x80"), 0u) << "past U+10FFFF";
  EXPECT_EQ(FirstInvalidUtf8("ok\xE2\x9C"), 2u) << "cut short";
  EXPECT_EQ(FirstInvalidUtf8("\xE2\x9C"
                             "A"),
            0u)
      << "a continuation missing";
  EXPECT_EQ(FirstInvalidUtf8("\xFF"), 0u);
}

TEST(Utf8, ReplacementKeepsWhatIsValid) {
  EXPECT_EQ(ReplaceInvalidUtf8("caf\xC3\xA9"), "caf\xC3\xA9");
  EXPECT_EQ(ReplaceInvalidUtf8("a\xFF"
                               "b\xE2\x9C"),
            "a\xEF\xBF\xBD"
            "b\xEF\xBF\xBD\xEF\xBF\xBD");
}

}  // namespace
}  // namespace cosim
