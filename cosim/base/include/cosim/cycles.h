#pragma once
// The co-simulation's only clock: integer CPU cycles of the emulated MCU.
// One cycle at 16 MHz is 62.5 ns, which no integer nanosecond count holds,
// so seconds appear only at the edges (input parsing, output formatting).
#include <compare>
#include <cstdint>

namespace cosim {

struct Cycles {
  std::uint64_t count = 0;
  friend constexpr auto operator<=>(Cycles, Cycles) = default;
  friend constexpr Cycles operator+(Cycles a, Cycles b) { return {a.count + b.count}; }
  friend constexpr Cycles operator-(Cycles a, Cycles b) { return {a.count - b.count}; }
  constexpr Cycles& operator+=(Cycles b) {
    count += b.count;
    return *this;
  }
};

// The Arduino Mega's crystal: the emulated MCU's clock, and the clock of a
// model-controller run and of scenario times checked before an MCU exists.
inline constexpr std::uint32_t kMegaCpuHz = 16'000'000;

constexpr double ToSeconds(Cycles c, double f_cpu_hz) { return double(c.count) / f_cpu_hz; }

// Rounds to the nearest cycle; for converting user-facing durations once.
constexpr Cycles FromSeconds(double seconds, double f_cpu_hz) {
  return {static_cast<std::uint64_t>(seconds * f_cpu_hz + 0.5)};
}

}  // namespace cosim
