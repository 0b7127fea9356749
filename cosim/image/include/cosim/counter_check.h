#pragma once
// Does the firmware's encoder counter follow the count the encoder part
// sends? In the firmware's own convention: its decoder (x1, x2, x4), its
// sign and its zero, declared by the scenario or fitted from the run.
//
// The plant's count c is x4 in our sign (quadrature_encoder.h), from the
// power-on count p. Rather than a tolerance, every decoder a firmware can
// reasonably be is simulated exactly along the count's path (its turning
// points, Moved()), and the counter must equal offset + sign * decoder:
//  - x4: every edge;
//  - x2: both edges of A, or of B (a CHANGE interrupt on one channel);
//  - x1 at one edge: +1 on that edge going up, -1 on the same edge going
//    down (a function of position);
//  - x1 on one edge kind: a RISING (or FALLING) interrupt on one channel
//    that reads the other for the direction. It counts A rising going up and
//    A rising going down, two edges apart, so it is not a function of
//    position: every turn while A is high leaves it one count off. That is
//    what such a firmware holds, and no tolerance would follow it.
// Each, signed +/-, is a candidate; each settled sample removes those whose
// offset (counter - sign * decoder) changed. Once the survivors share scale
// and sign and the count has moved kConfirmCountsX4, that is the firmware's
// convention; a sample none of them fits is then lost edges. No survivor
// before that is a "scale/sign mismatch", never lost edges.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cosim/cycles.h"
#include "cosim/elf_symbols.h"
#include "cosim/firmware_variables.h"
#include "cosim/run_result.h"
#include "cosim/scenario.h"

namespace cosim {

class CounterCheck {
 public:
  enum class Reading {
    kNotChecked,          // not written yet, or an edge still in flight
    kConsistent,          // some candidate convention fits it exactly
    kLostEdges,           // none of the determined convention's candidates fits
    kConventionMismatch,  // no convention fits (this sample or an earlier one)
  };

  // value_at_reset: the counter before the firmware ran (the check starts
  // once it differs). wrap_bits: 8 or 16 for a declared 1- or 2-byte
  // counter (followed through its wrap-around), 0 for wider ones.
  // `out` is updated at every Observe.
  CounterCheck(const EncoderCounterConvention& declared, std::int64_t power_on_count_x4, std::int64_t value_at_reset,
               int wrap_bits, EncoderCheck& out);

  // The count sent went (monotonically, since the last call) to count_x4:
  // give it every turning point of the path between Observes.
  void Moved(std::int64_t count_x4) noexcept;
  // One reading of the counter with the count sent at that moment; settled:
  // no edge is in flight (the firmware has had time to count it).
  Reading Observe(Cycles now, std::int64_t firmware, std::int64_t count_sent_x4, bool settled) noexcept;

  // What the surviving candidates expect at the current count (min, max),
  // in the counter's unwrapped values, like last_value(); unset if none.
  std::optional<std::pair<std::int64_t, std::int64_t>> Expected() const noexcept;
  std::int64_t last_value() const noexcept { return unwrapped_; }

 private:
  struct Candidate {
    int scale = 4;
    int sign = +1;
    std::uint8_t up = 0;    // bit k: counts the step k -> k+1 (mod 4) going up
    std::uint8_t down = 0;  // bit k: counts the step k+1 -> k going down
    bool alive = true;
    std::int64_t decoded = 0;  // what it has counted since power-on
    bool have_offset = false;
    std::int64_t offset = 0;  // counter - sign * decoded
  };
  std::int64_t Unwrap(std::int64_t raw) noexcept;
  bool SameConvention() const noexcept;  // the survivors share scale and sign
  Reading Fit(Cycles now, std::int64_t value, std::int64_t count_sent_x4) noexcept;  // a settled sample
  void Publish() noexcept;

  int wrap_bits_;
  EncoderCheck& out_;
  std::vector<Candidate> candidates_;
  std::int64_t position_;  // how far the candidates have decoded
  bool determined_ = false;
  bool have_previous_ = false;
  std::int64_t previous_raw_ = 0;
  std::int64_t unwrapped_ = 0;
  bool have_first_count_ = false;
  std::int64_t first_count_ = 0;
  std::int64_t written_lo_x4_ = 0, written_hi_x4_ = 0;  // the count sent's range since the first write
  bool have_count_range_ = false;  // the counts of the checked samples (and p with a declared zero)
  std::int64_t min_count_ = 0, max_count_ = 0;
  std::optional<std::int64_t> declared_offset_;
};

// The count sent must have moved this far (two quadrature cycles) over the
// checked samples before the one convention left is taken as the firmware's.
inline constexpr std::int64_t kConfirmCountsX4 = 8;

// The counter variable named by `recording.encoder_counter_symbol` ("name"
// or "name:type"), checked against its ELF symbol: a 1- or 2-byte counter
// wraps within a minute of swinging, so it is only used when declared
// (`bytes:` or a type suffix), and then followed through its wrap-around.
struct EncoderCounterVariable {
  std::optional<FirmwareVariable> variable;  // unset: no such data symbol, or unusable
  int wrap_bits = 0;                         // 8 or 16 for a declared small counter
  std::string unusable;                      // why a symbol that exists cannot be used
};
EncoderCounterVariable ResolveEncoderCounter(const ElfSymbols& symbols, const std::string& spec,
                                             const EncoderCounterConvention& declared);

// "x4, sign +1, zero -1200 (fitted)" and the like, for messages.
std::string DescribeConvention(const EncoderCheck& check);

// The verdict's one-line account of the check and whether it passed.
struct CounterVerdict {
  bool passed = false;
  std::string message;
};
CounterVerdict JudgeCounter(const EncoderCheck& check, std::uint64_t edges_sent, const std::string& symbol,
                            double f_cpu_hz);

}  // namespace cosim
