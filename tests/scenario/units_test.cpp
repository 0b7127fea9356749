#include "cosim/units.h"

#include <gtest/gtest.h>

#include <numbers>

namespace cosim {
namespace {

TEST(Units, ConvertsToSi) {
  EXPECT_DOUBLE_EQ(ParseQuantity("10 cm", Dimension::kLength), 0.10);
  EXPECT_DOUBLE_EQ(ParseQuantity("500 ms", Dimension::kTime), 0.5);
  EXPECT_DOUBLE_EQ(ParseQuantity("2.0 s", Dimension::kTime), 2.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("1 N", Dimension::kForce), 1.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("180 deg", Dimension::kAngle), std::numbers::pi);
  EXPECT_DOUBLE_EQ(ParseQuantity("12 V", Dimension::kVoltage), 12.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("20 degC", Dimension::kTemperature), 20.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("0 K", Dimension::kTemperature), -273.15);
  EXPECT_DOUBLE_EQ(ParseQuantity("800 rpm", Dimension::kAngularVelocity), 800.0 * 2.0 * std::numbers::pi / 60.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("10 %", Dimension::kPercent), 10.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("-0.03", Dimension::kDimensionless), -0.03);
}

TEST(Units, AcceptsCommonSpellings) {
  EXPECT_DOUBLE_EQ(ParseQuantity("10cm", Dimension::kLength), 0.10);
  EXPECT_DOUBLE_EQ(ParseQuantity("+3 deg", Dimension::kAngle), 3.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("4.5017e-4 kg*m^2", Dimension::kInertia), 4.5017e-4);
  EXPECT_DOUBLE_EQ(ParseQuantity("10 \xC2\xB5s", Dimension::kTime), 10e-6);
  EXPECT_DOUBLE_EQ(ParseQuantity("20 \xC2\xB0"
                                 "C",
                                 Dimension::kTemperature),
                   20.0);
  EXPECT_DOUBLE_EQ(ParseQuantity("0.5 N s/m", Dimension::kLinearDamping), 0.5);
}

std::string MessageOf(std::string_view text, Dimension d) {
  try {
    ParseQuantity(text, d);
  } catch (const UnitError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Units, WrongDimensionNamesBoth) {
  EXPECT_EQ(MessageOf("10 kg", Dimension::kLength), "expected a length (m, cm, mm, um), got a mass `10 kg`");
}

TEST(Units, BareNumberNeedsUnit) {
  EXPECT_EQ(MessageOf("10", Dimension::kTime),
            "expected a time (s, ms, us, ns, min) with its unit, got the bare number `10`");
}

TEST(Units, UnknownUnit) {
  EXPECT_EQ(MessageOf("3 furlong", Dimension::kLength),
            "expected a length (m, cm, mm, um), got unknown unit `furlong` in `3 furlong`");
}

TEST(Units, NotANumber) {
  EXPECT_EQ(MessageOf("ten cm", Dimension::kLength), "expected a length (m, cm, mm, um), got `ten cm`");
  EXPECT_EQ(MessageOf("3 N", Dimension::kDimensionless), "expected a plain number without a unit, got `3 N`");
}

TEST(Units, CaseMatters) {
  // "Ms" would be megaseconds in SI; only "ms" is a unit here.
  EXPECT_EQ(MessageOf("5 Ms", Dimension::kTime),
            "expected a time (s, ms, us, ns, min), got unknown unit `Ms` in `5 Ms`");
}

}  // namespace
}  // namespace cosim
