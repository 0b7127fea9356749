#pragma once
// pulseIn(pin, HIGH) on the ATmega2560, with Timer0's overflow interrupt
// (millis) as the only interrupt load: the value a real Mega returns,
// derived from the cycles of the core's code (datasheet section 34 and the
// interrupt response time of 7.8.1), and the pulses that measure it.
//
// countPulseASM (wiring_pulse.S) waits for the rising edge in an 11-cycle
// loop (ld 2, and 1, cpse 1, rjmp 2, subi 1, sbc 3, breq 1), samples the
// pin 11 cycles after the sample that saw it high (ld 2, and 1, cpse
// skipping 2, mov 4, rjmp 2), then counts one `width` per 16-cycle
// iteration (ld 2, and 1, cp 1, breq 2, ldi 1, sub 1, sbc 3, cp 1, cpc 3,
// breq 1) while the pin reads high; pulseIn returns width + 1 us
// (clockCyclesToMicroseconds(width * 16 + 16)). Each Timer0 overflow ISR
// during the pulse stops the loop for its whole length: 5 cycles of vector
// entry + 3 of the vector's JMP + 94 of the compiled ISR (89 of pushes,
// counting and pops, RETI 5; one more when millis' fraction wraps).
//
// So for a pulse of W us (16 W cycles) with N ISRs inside it, and the
// rising edge p = 0..10 cycles before the sample that sees it:
//   width = ceil((16 W - 11 - p - N * 102) / 16), result = width + 1.
// PulseSender places both edges at least 1500 cycles away from any
// overflow, so each ISR in the pulse costs its full length.
#include <cstdint>
#include <vector>

#include "simavr_probes/atmega2560.h"
#include "simavr_probes/irq_subscription.h"
#include "simavr_probes/pin_schedule.h"
#include "simavr_probes/vector_log.h"

extern "C" {
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
}

namespace simavr_probes::pulse_in {

inline constexpr std::int64_t kCyclesPerUs = 16;
inline constexpr std::int64_t kTimer0OverflowCycles = 64 * 256;  // prescaler 64, 8-bit fast PWM
inline constexpr std::int64_t kIsrCycles = 5 + 3 + 94;
inline constexpr std::int64_t kIsrCyclesWithFractionWrap = kIsrCycles + 1;
inline constexpr std::int64_t kFirstSampleCycles = 11;  // edge-detecting sample to the first counted one
inline constexpr std::int64_t kWaitLoopCycles = 11;
inline constexpr std::int64_t kCountLoopCycles = 16;
// The rising edge goes this far after an overflow ISR entry; with the
// widths below the falling edge then also lands >= 1500 cycles from one.
inline constexpr std::int64_t kRisePhaseCycles = 4000;
inline constexpr std::uint64_t kSettleCycles = 3 * atmega2560::kFcpuHz / 1000;  // after the previous result line

// The pulses sent, in this order, to fixture pulse_in.
inline const std::vector<std::int64_t> kWidthsUs = {100, 580, 1160, 5800, 23200};

inline std::int64_t CeilDiv(std::int64_t a, std::int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

// The range of results a real Mega gives for this pulse.
struct ResultRange {
  std::int64_t lo, hi;
};
inline ResultRange ExpectedResult(std::int64_t width_us, std::int64_t isrs) {
  const std::int64_t pulse = width_us * kCyclesPerUs;
  const std::int64_t wraps = (isrs + 40) / 41;  // millis' fraction wraps every 41 or 42 overflows
  const std::int64_t slowest =
      kFirstSampleCycles + (kWaitLoopCycles - 1) + (isrs - wraps) * kIsrCycles + wraps * kIsrCyclesWithFractionWrap;
  const std::int64_t fastest = kFirstSampleCycles + isrs * kIsrCycles;
  return {CeilDiv(pulse - slowest, kCountLoopCycles) + 1, CeilDiv(pulse - fastest, kCountLoopCycles) + 1};
}

// Sends kWidthsUs on one pin, each a while after the sketch's previous
// result line on UART0, phased to Timer0's overflows.
class PulseSender {
 public:
  PulseSender(avr_t* avr, const VectorLog& timer0, char port, int bit)
      : avr_(avr),
        timer0_(timer0),
        pin_(avr, port, bit),
        subscription_(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), &PulseSender::OnByte, this) {}

  struct Pulse {
    std::uint64_t rise_cycle, fall_cycle;
  };
  const std::vector<Pulse>& sent() const noexcept { return sent_; }

 private:
  static void OnByte(avr_irq_t*, std::uint32_t value, void* self) noexcept {
    auto* s = static_cast<PulseSender*>(self);
    if (value != '\n' || s->sent_.size() == kWidthsUs.size() || s->timer0_.entries().empty()) return;
    const std::uint64_t now = s->avr_->cycle;
    std::uint64_t rise = s->timer0_.entries().back() + kRisePhaseCycles;
    while (rise < now + kSettleCycles) rise += kTimer0OverflowCycles;
    const std::uint64_t fall = rise + std::uint64_t(kWidthsUs[s->sent_.size()] * kCyclesPerUs);
    try {
      s->pin_.At(rise, true);
      s->pin_.At(fall, false);
      s->sent_.push_back({rise, fall});
    } catch (...) {
      // a pulse not sent shows up as a missing result
    }
  }

  avr_t* avr_;
  const VectorLog& timer0_;
  PinSchedule pin_;
  std::vector<Pulse> sent_;
  IrqSubscription subscription_;
};

}  // namespace simavr_probes::pulse_in
