#include "cosim/terminal_text.h"

#include <gtest/gtest.h>

namespace cosim {
namespace {

TEST(TerminalText, ColourCodesAndTheNewlineGo) {
  EXPECT_EQ(StripTerminalEscapes("\x1b[31mCORE: *** 01a2: Invalid Opcode\x1b[0m\n"), "CORE: *** 01a2: Invalid Opcode");
  EXPECT_EQ(StripTerminalEscapes("a\x1b[1;32mb\x1b"
                                 "7c\r\n"),
            "abc");
}

TEST(TerminalText, PlainTextAndTabsStay) {
  EXPECT_EQ(StripTerminalEscapes("UART: overrun\tat 0x1f"), "UART: overrun\tat 0x1f");
  EXPECT_EQ(StripTerminalEscapes(""), "");
}

TEST(TerminalText, ATruncatedEscapeAtTheEndIsDropped) {
  EXPECT_EQ(StripTerminalEscapes("text\x1b["), "text");
  EXPECT_EQ(StripTerminalEscapes("text\x1b"), "text");
}

}  // namespace
}  // namespace cosim
