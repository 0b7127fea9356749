#pragma once
// Quantities with explicit units, as scenario files write them: `10 cm`,
// `500 ms`, `1 N`, `3 deg`, `12 V`, `20 degC`. Each is parsed against the
// dimension the field expects and converted to SI once, at load time.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "cosim/dimension.h"

namespace cosim {

// "a length", "a time", ... for messages.
std::string DimensionName(Dimension d);
// The units accepted for a dimension, e.g. "m, cm, mm, um".
std::string UnitList(Dimension d);
// The unit values are stored in ("m", "s", "degC", "%"; "" if dimensionless).
std::string SiUnit(Dimension d);
// "12 V", "0.1 m", "3" (dimensionless): a stored value with its SI unit.
std::string FormatSi(double value, Dimension d);

// Thrown for a quantity that does not parse or has the wrong dimension. The
// message is "expected ..., got ..." without a location: the loader adds
// file:line:column in front.
class UnitError : public std::invalid_argument {
 public:
  UnitError(std::string expected, std::string got)
      : std::invalid_argument("expected " + expected + ", got " + got),
        expected_(std::move(expected)),
        got_(std::move(got)) {}
  const std::string& expected() const noexcept { return expected_; }
  const std::string& got() const noexcept { return got_; }

 private:
  std::string expected_;
  std::string got_;
};

// Parses "<number> <unit>" (space optional) and returns the SI value.
// Dimensionless quantities take a bare number only; every other dimension
// requires a unit of that dimension.
double ParseQuantity(std::string_view text, Dimension expected);

// Parses a plain decimal number (no unit), the whole text or it throws.
double ParseNumber(std::string_view text);

// A whole number as a seed is written, in a scenario or on the command line:
// decimal digits only, 0 to 2^64 - 1; nullopt for a sign, an exponent, a
// fraction or a value that does not fit (never wrapped or clamped).
std::optional<std::uint64_t> ParseWholeNumber(std::string_view text);
// What ParseWholeNumber accepts, for messages.
inline constexpr std::string_view kWholeNumberRange = "a whole number from 0 to 18446744073709551615";

}  // namespace cosim
