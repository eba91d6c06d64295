#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

// Messages echo what hostile files hold: they must stay one readable line of UTF-8.

namespace glint {
namespace {

TEST(PrintableLine, LineBreaksBecomeSpacesAndOtherControlsEscapes) {
    EXPECT_EQ(printable_line("a\nb\r\tc\x01\x1b[2J\x7f", 100), "a b  c\\x01\\x1b[2J\\x7f");
}

TEST(PrintableLine, WellFormedUtf8StaysAndEveryIllFormedByteIsEscaped) {
    EXPECT_EQ(printable_line("caf\xc3\xa9 \xe2\x80\xa6 \xf0\x9f\x99\x82", 100),
              "caf\xc3\xa9 \xe2\x80\xa6 \xf0\x9f\x99\x82");
    EXPECT_EQ(printable_line("\xff", 100), "\\xff");
    EXPECT_EQ(printable_line("\xc0\x80", 100), "\\xc0\\x80");                    // overlong NUL
    EXPECT_EQ(printable_line("\xed\xa0\x80", 100), "\\xed\\xa0\\x80");           // a surrogate
    EXPECT_EQ(printable_line("\xf4\x90\x80\x80", 100), "\\xf4\\x90\\x80\\x80");  // > U+10FFFF
    EXPECT_EQ(printable_line("\xe2\x80", 100), "\\xe2\\x80");                    // cut short
}

TEST(PrintableLine, LongTextIsCutAtACharacterWithTheCountLeftOut) {
    std::string text = "ab";
    for (int i = 0; i < 10; ++i) text += "\xc3\xa9";
    EXPECT_EQ(printable_line(text, 5), "ab\xc3\xa9\xc3\xa9… (16 more bytes)");
    EXPECT_EQ(printable_line(text, 100), text);
}

TEST(InputError, NamesFileAndPlaceOnOneLine) {
    EXPECT_STREQ(InputError("f.json", "/a", "bad\nvalue").what(), "f.json:/a: bad value");
    EXPECT_STREQ(InputError("", "--width", "too big").what(), "--width: too big");
}

}  // namespace
}  // namespace glint
