#pragma once
// ATmega2560 data-space addresses (datasheet section 33, Register Summary)
// and vector numbers (section 14, Table 14-1) the probes' users need, and
// the Arduino Mega's clock.
#include <cstdint>

namespace simavr_probes::atmega2560 {

inline constexpr std::uint16_t kEifr = 0x3C;
inline constexpr std::uint16_t kGpior1 = 0x4A;
inline constexpr std::uint16_t kGpior2 = 0x4B;
inline constexpr std::uint16_t kTccr0b = 0x45;
inline constexpr std::uint16_t kTcnt0 = 0x46;
inline constexpr std::uint8_t kInt4Vector = 5;
inline constexpr std::uint8_t kInt5Vector = 6;
inline constexpr std::uint8_t kTimer0OverflowVector = 23;
inline constexpr std::uint64_t kFcpuHz = 16'000'000;

}  // namespace simavr_probes::atmega2560
