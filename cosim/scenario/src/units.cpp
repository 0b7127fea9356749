#include "cosim/units.h"
#include "cosim/math_constants.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace cosim {
namespace {

struct Unit {
  std::string_view symbol;
  Dimension dimension;
  double scale;  // SI = value * scale + offset
  double offset;
};

// Listed in the order the messages show them; the first unit of each
// dimension is its SI unit.
constexpr std::array kUnits{
    Unit{"m", Dimension::kLength, 1.0, 0.0},
    Unit{"cm", Dimension::kLength, 1e-2, 0.0},
    Unit{"mm", Dimension::kLength, 1e-3, 0.0},
    Unit{"um", Dimension::kLength, 1e-6, 0.0},
    Unit{"s", Dimension::kTime, 1.0, 0.0},
    Unit{"ms", Dimension::kTime, 1e-3, 0.0},
    Unit{"us", Dimension::kTime, 1e-6, 0.0},
    Unit{"ns", Dimension::kTime, 1e-9, 0.0},
    Unit{"min", Dimension::kTime, 60.0, 0.0},
    Unit{"N", Dimension::kForce, 1.0, 0.0},
    Unit{"mN", Dimension::kForce, 1e-3, 0.0},
    Unit{"rad", Dimension::kAngle, 1.0, 0.0},
    Unit{"mrad", Dimension::kAngle, 1e-3, 0.0},
    Unit{"deg", Dimension::kAngle, kDegToRad, 0.0},
    Unit{"rev", Dimension::kAngle, 2.0 * std::numbers::pi, 0.0},
    Unit{"V", Dimension::kVoltage, 1.0, 0.0},
    Unit{"mV", Dimension::kVoltage, 1e-3, 0.0},
    Unit{"A", Dimension::kCurrent, 1.0, 0.0},
    Unit{"mA", Dimension::kCurrent, 1e-3, 0.0},
    Unit{"degC", Dimension::kTemperature, 1.0, 0.0},
    Unit{"K", Dimension::kTemperature, 1.0, -273.15},
    Unit{"kg", Dimension::kMass, 1.0, 0.0},
    Unit{"g", Dimension::kMass, 1e-3, 0.0},
    Unit{"m/s", Dimension::kVelocity, 1.0, 0.0},
    Unit{"cm/s", Dimension::kVelocity, 1e-2, 0.0},
    Unit{"mm/s", Dimension::kVelocity, 1e-3, 0.0},
    Unit{"rad/s", Dimension::kAngularVelocity, 1.0, 0.0},
    Unit{"deg/s", Dimension::kAngularVelocity, kDegToRad, 0.0},
    Unit{"rpm", Dimension::kAngularVelocity, 2.0 * std::numbers::pi / 60.0, 0.0},
    Unit{"Hz", Dimension::kFrequency, 1.0, 0.0},
    Unit{"kHz", Dimension::kFrequency, 1e3, 0.0},
    Unit{"MHz", Dimension::kFrequency, 1e6, 0.0},
    Unit{"kg m^2", Dimension::kInertia, 1.0, 0.0},
    Unit{"g cm^2", Dimension::kInertia, 1e-7, 0.0},
    Unit{"N m", Dimension::kTorque, 1.0, 0.0},
    Unit{"mN m", Dimension::kTorque, 1e-3, 0.0},
    Unit{"ohm", Dimension::kResistance, 1.0, 0.0},
    Unit{"H", Dimension::kInductance, 1.0, 0.0},
    Unit{"mH", Dimension::kInductance, 1e-3, 0.0},
    Unit{"N s/m", Dimension::kLinearDamping, 1.0, 0.0},
    Unit{"N m s/rad", Dimension::kRotaryDamping, 1.0, 0.0},
    Unit{"N s", Dimension::kImpulse, 1.0, 0.0},
    Unit{"%", Dimension::kPercent, 1.0, 0.0},
    Unit{"m/s^2", Dimension::kAcceleration, 1.0, 0.0},
    Unit{"N m/A", Dimension::kTorqueConstant, 1.0, 0.0},
    Unit{"mN m/A", Dimension::kTorqueConstant, 1e-3, 0.0},
    Unit{"V s/rad", Dimension::kTorqueConstant, 1.0, 0.0},
};

// Spellings that mean the same unit: "kg*m^2", "N·s", "µs", "°C", extra spaces.
std::string NormaliseUnit(std::string_view raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    if (raw.substr(i).starts_with("\xC2\xB7")) {  // middle dot
      out += ' ';
      ++i;
    } else if (raw.substr(i).starts_with("\xC2\xB5") || raw.substr(i).starts_with("\xCE\xBC")) {  // micro
      out += 'u';
      ++i;
    } else if (raw.substr(i).starts_with("\xC2\xB0")) {  // degree sign
      out += "deg";
      ++i;
    } else if (c == '*' || c == '\t') {
      out += ' ';
    } else {
      out += c;
    }
  }
  // Collapse runs of spaces.
  std::string collapsed;
  for (char c : out) {
    if (c == ' ' && (collapsed.empty() || collapsed.back() == ' ')) continue;
    collapsed += c;
  }
  while (!collapsed.empty() && collapsed.back() == ' ') collapsed.pop_back();
  if (collapsed == "deg C") collapsed = "degC";
  return collapsed;
}

const Unit* FindUnit(std::string_view symbol) {
  for (const Unit& u : kUnits) {
    if (u.symbol == symbol) return &u;
  }
  return nullptr;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Length of the leading number in s (0 if none).
std::size_t NumberPrefix(std::string_view s, double& value) {
  // from_chars rejects a leading '+', which people write ("+3 deg").
  std::size_t skip = (!s.empty() && s.front() == '+') ? 1 : 0;
  const char* begin = s.data() + skip;
  const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), value);
  if (ec != std::errc{}) return 0;
  return static_cast<std::size_t>(end - s.data());
}

std::string Quoted(std::string_view s) { return "`" + std::string(s) + "`"; }

}  // namespace

std::string DimensionName(Dimension d) {
  switch (d) {
    case Dimension::kDimensionless:
      return "a plain number";
    case Dimension::kLength:
      return "a length";
    case Dimension::kTime:
      return "a time";
    case Dimension::kForce:
      return "a force";
    case Dimension::kAngle:
      return "an angle";
    case Dimension::kVoltage:
      return "a voltage";
    case Dimension::kCurrent:
      return "a current";
    case Dimension::kTemperature:
      return "a temperature";
    case Dimension::kMass:
      return "a mass";
    case Dimension::kVelocity:
      return "a velocity";
    case Dimension::kAngularVelocity:
      return "an angular velocity";
    case Dimension::kFrequency:
      return "a frequency";
    case Dimension::kInertia:
      return "a moment of inertia";
    case Dimension::kTorque:
      return "a torque";
    case Dimension::kResistance:
      return "a resistance";
    case Dimension::kInductance:
      return "an inductance";
    case Dimension::kLinearDamping:
      return "a linear damping";
    case Dimension::kRotaryDamping:
      return "a rotary damping";
    case Dimension::kImpulse:
      return "an impulse";
    case Dimension::kPercent:
      return "a percentage";
    case Dimension::kAcceleration:
      return "an acceleration";
    case Dimension::kTorqueConstant:
      return "a torque constant";
  }
  return "a quantity";
}

std::string UnitList(Dimension d) {
  std::string list;
  for (const Unit& u : kUnits) {
    if (u.dimension != d) continue;
    if (!list.empty()) list += ", ";
    list += u.symbol;
  }
  return list;
}

std::string SiUnit(Dimension d) {
  for (const Unit& u : kUnits) {
    if (u.dimension == d) return std::string(u.symbol);
  }
  return "";
}

std::string FormatSi(double value, Dimension d) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  const std::string unit = SiUnit(d);
  return unit.empty() ? std::string(buffer) : std::string(buffer) + " " + unit;
}

double ParseNumber(std::string_view text) {
  const std::string_view t = Trim(text);
  double value = 0.0;
  const std::size_t n = NumberPrefix(t, value);
  if (n == 0 || n != t.size() || !std::isfinite(value)) {
    throw UnitError("a number", Quoted(text));
  }
  return value;
}

double ParseQuantity(std::string_view text, Dimension expected) {
  const std::string_view t = Trim(text);
  double value = 0.0;
  const std::size_t n = NumberPrefix(t, value);
  if (expected == Dimension::kDimensionless) {
    if (n == 0 || n != t.size() || !std::isfinite(value)) {
      throw UnitError("a plain number without a unit", Quoted(text));
    }
    return value;
  }
  const std::string what = DimensionName(expected) + " (" + UnitList(expected) + ")";
  if (n == 0 || !std::isfinite(value)) {
    throw UnitError(what, Quoted(text));
  }
  const std::string symbol = NormaliseUnit(t.substr(n));
  if (symbol.empty()) {
    throw UnitError(what + " with its unit", "the bare number " + Quoted(text));
  }
  const Unit* unit = FindUnit(symbol);
  if (unit == nullptr) {
    throw UnitError(what, "unknown unit " + Quoted(symbol) + " in " + Quoted(text));
  }
  if (unit->dimension != expected) {
    throw UnitError(what, DimensionName(unit->dimension) + " " + Quoted(text));
  }
  return value * unit->scale + unit->offset;
}

std::optional<std::uint64_t> ParseWholeNumber(std::string_view text) {
  if (text.empty() || text.size() > 20) return std::nullopt;  // 2^64 - 1 has 20 digits
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace cosim
