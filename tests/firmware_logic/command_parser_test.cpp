// The serial command language: every command, every error, and no crash on junk.
#include "src/command_parser.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace fw {
namespace {

ParseError Parse(const char* line, Command* c) { return ParseCommand(line, c); }

bool Number(const char* text, float* v) { return ParseNumber(text, text + std::strlen(text), v); }

TEST(ParseNumber, AcceptsDecimalAndExponentForms) {
  float v = 0;
  ASSERT_TRUE(Number("10", &v));
  EXPECT_FLOAT_EQ(v, 10.0f);
  ASSERT_TRUE(Number("-2.5", &v));
  EXPECT_FLOAT_EQ(v, -2.5f);
  ASSERT_TRUE(Number("+.5", &v));
  EXPECT_FLOAT_EQ(v, 0.5f);
  ASSERT_TRUE(Number("5.", &v));
  EXPECT_FLOAT_EQ(v, 5.0f);
  ASSERT_TRUE(Number("0.000357", &v));
  EXPECT_FLOAT_EQ(v, 0.000357f);
  ASSERT_TRUE(Number("3.57e-4", &v));
  EXPECT_FLOAT_EQ(v, 0.000357f);
  ASSERT_TRUE(Number("2E3", &v));
  EXPECT_FLOAT_EQ(v, 2000.0f);
  ASSERT_TRUE(Number("0", &v));
  EXPECT_FLOAT_EQ(v, 0.0f);
  ASSERT_TRUE(Number("12345678901234", &v));  // more digits than a float keeps
  EXPECT_NEAR(v, 1.2345679e13f, 1e7f);
}

TEST(ParseNumber, RejectsMalformedAndUnrepresentable) {
  float v = 7.0f;
  for (const char* bad : {"", "-", "+", ".", "e5", "1e", "1e+", "abc", "1.2.3", "1x", "--1", "1e40", "1e-50", "0x10",
                          "1,5", "nan", "inf"}) {
    EXPECT_FALSE(Number(bad, &v)) << '"' << bad << '"';
  }
  EXPECT_FLOAT_EQ(v, 7.0f);  // untouched on failure
}

TEST(ParseCommand, Setpoint) {
  Command c{};
  ASSERT_EQ(Parse("sp 12.5", &c), ParseError::kNone);
  EXPECT_EQ(c.kind, CommandKind::kSetpoint);
  EXPECT_FLOAT_EQ(c.values[0], 12.5f);
  ASSERT_EQ(Parse("  sp\t-3  ", &c), ParseError::kNone);
  EXPECT_FLOAT_EQ(c.values[0], -3.0f);
  EXPECT_EQ(Parse("sp", &c), ParseError::kMissingArgument);
  EXPECT_EQ(Parse("sp 1 2", &c), ParseError::kTooManyArguments);
  EXPECT_EQ(Parse("sp ten", &c), ParseError::kBadNumber);
}

TEST(ParseCommand, Gains) {
  Command c{};
  ASSERT_EQ(Parse("ga 30 28.6 0.1", &c), ParseError::kNone);
  EXPECT_EQ(c.kind, CommandKind::kAngleGains);
  EXPECT_FLOAT_EQ(c.values[0], 30.0f);
  EXPECT_FLOAT_EQ(c.values[1], 28.6f);
  EXPECT_FLOAT_EQ(c.values[2], 0.1f);
  ASSERT_EQ(Parse("gp 0.1945 0 0.000357", &c), ParseError::kNone);
  EXPECT_EQ(c.kind, CommandKind::kPositionGains);
  EXPECT_FLOAT_EQ(c.values[2], 0.000357f);
  EXPECT_EQ(Parse("ga 1 2", &c), ParseError::kMissingArgument);
  EXPECT_EQ(Parse("ga 1 2 3 4", &c), ParseError::kTooManyArguments);
  EXPECT_EQ(Parse("gp -0.03 0 -0.24", &c), ParseError::kNegativeGain);  // the paper's sim gains
  EXPECT_EQ(Parse("ga 1 x 3", &c), ParseError::kBadNumber);
}

TEST(ParseCommand, DirectionAndWordCommands) {
  Command c{};
  ASSERT_EQ(Parse("dir p d", &c), ParseError::kNone);
  EXPECT_EQ(c.kind, CommandKind::kDirection);
  EXPECT_EQ(c.loop, LoopId::kPosition);
  EXPECT_EQ(c.direction, PidDirection::kDirect);
  ASSERT_EQ(Parse("dir a r", &c), ParseError::kNone);
  EXPECT_EQ(c.loop, LoopId::kAngle);
  EXPECT_EQ(c.direction, PidDirection::kReverse);
  EXPECT_EQ(Parse("dir x r", &c), ParseError::kBadLoop);
  EXPECT_EQ(Parse("dir a reverse", &c), ParseError::kBadDirection);
  EXPECT_EQ(Parse("dir a", &c), ParseError::kMissingArgument);
  ASSERT_EQ(Parse("en", &c), ParseError::kNone);
  EXPECT_EQ(c.kind, CommandKind::kEnable);
  ASSERT_EQ(Parse("dis", &c), ParseError::kNone);
  EXPECT_EQ(c.kind, CommandKind::kDisable);
  ASSERT_EQ(Parse("st", &c), ParseError::kNone);
  EXPECT_EQ(c.kind, CommandKind::kStatus);
  ASSERT_EQ(Parse("help", &c), ParseError::kNone);
  EXPECT_EQ(c.kind, CommandKind::kHelp);
  EXPECT_EQ(Parse("st now", &c), ParseError::kTooManyArguments);
}

TEST(ParseCommand, UnknownEmptyAndNearMisses) {
  Command c{};
  c.kind = CommandKind::kHelp;
  EXPECT_EQ(Parse("", &c), ParseError::kEmpty);
  EXPECT_EQ(Parse("   ", &c), ParseError::kEmpty);
  EXPECT_EQ(Parse("fly", &c), ParseError::kUnknownCommand);
  EXPECT_EQ(Parse("s", &c), ParseError::kUnknownCommand);      // prefix of sp/st
  EXPECT_EQ(Parse("spx 1", &c), ParseError::kUnknownCommand);  // sp as a prefix
  EXPECT_EQ(Parse("SP 1", &c), ParseError::kUnknownCommand);
  EXPECT_EQ(Parse("a b c d e f g", &c), ParseError::kTooManyArguments);
  EXPECT_EQ(c.kind, CommandKind::kHelp);  // untouched on error
  for (ParseError e :
       {ParseError::kEmpty, ParseError::kUnknownCommand, ParseError::kBadNumber, ParseError::kLineTooLong}) {
    EXPECT_GT(std::strlen(ParseErrorMessage(e)), 3u);
  }
}

TEST(LineAssembler, SplitsOnCrOrLf) {
  LineAssembler a;
  std::string got;
  for (char ch : std::string("sp 10\r\nst\n")) {
    if (a.Push(ch) == LineAssembler::Result::kLine) got += std::string(a.line()) + "|";
  }
  EXPECT_EQ(got, "sp 10||st|");  // CRLF gives an empty line, which parses as kEmpty
}

TEST(LineAssembler, OverlongLineIsDroppedWholeAndReportedOnce) {
  LineAssembler a;
  int too_long = 0, lines = 0;
  const std::string input = std::string(200, 'x') + "\nst\n";
  std::string last;
  for (char ch : input) {
    const LineAssembler::Result r = a.Push(ch);
    if (r == LineAssembler::Result::kTooLong) ++too_long;
    if (r == LineAssembler::Result::kLine) {
      ++lines;
      last = a.line();
    }
  }
  EXPECT_EQ(too_long, 1);
  EXPECT_EQ(lines, 1);
  EXPECT_EQ(last, "st");
  // Exactly the maximum fits.
  for (int i = 0; i < LineAssembler::kMaxLineLength; ++i) a.Push('y');
  EXPECT_EQ(a.Push('\n'), LineAssembler::Result::kLine);
  EXPECT_EQ(std::strlen(a.line()), size_t(LineAssembler::kMaxLineLength));
}

TEST(LineAssembler, ArbitraryBytesNeverBreakIt) {
  // Deterministic junk (LCG), including NUL and high bytes: every completed line
  // is NUL-terminated within the buffer and parses to some result.
  LineAssembler a;
  uint32_t x = 12345;
  int lines = 0;
  for (int i = 0; i < 20000; ++i) {
    x = x * 1103515245u + 12345u;
    char ch = static_cast<char>((x >> 16) & 0xFF);
    if ((x >> 8) % 29 == 0) ch = '\n';
    if (a.Push(ch) == LineAssembler::Result::kLine) {
      ++lines;
      ASSERT_LE(std::strlen(a.line()), size_t(LineAssembler::kMaxLineLength));
      Command c{};
      (void)ParseCommand(a.line(), &c);
    }
  }
  EXPECT_GT(lines, 100);
}

}  // namespace
}  // namespace fw
