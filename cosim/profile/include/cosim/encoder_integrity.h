#pragma once
// Does the firmware count every encoder edge it is sent? Compares the edges
// an encoder part drives with the firmware's own counter (read from SRAM by
// its ELF symbol) at moments when the firmware has caught up: when none of
// its counting ISRs is pending or running, every edge sent so far has been
// either counted or lost, so any difference is final. The counter is taken
// in the firmware's own convention (scale, sign, zero: declared or fitted,
// counter_check.h), and not checked before the firmware first wrote it.
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/avr.h"
#include "cosim/counter_check.h"
#include "cosim/firmware_variables.h"
#include "cosim/isr_profiler.h"

namespace cosim {

struct EncoderIntegrityReport {
  std::uint64_t edges_sent = 0;
  std::int64_t expected_count = 0;      // what the firmware should hold after the last edge
  std::int64_t expected_count_max = 0;  // ... up to this, for an x1/x2 decoder (its quantisation)
  bool counter_written = false;         // the firmware has written its counter (checks start then)
  bool convention_mismatch = false;     // no x1/x2/x4 +/- convention fits: not lost edges
  std::string convention;               // "x4, sign +1, zero -1200 (fitted)"
  std::int64_t firmware_count = 0;      // its counter at the last check
  bool last_check_settled = true;       // false: read while a counting ISR was pending or running
  std::int64_t count_error = 0;         // firmware - expected at the last settled check
  std::uint64_t settled_checks = 0;     // checks made with the counting ISRs idle
  bool miscounted = false;
  // The earliest edge that can be the first one lost: the first sent after
  // the last check at which the counts agreed.
  Cycles first_lost_edge;
  std::uint64_t first_lost_edge_index = 0;  // 0-based
  // Edge rate at that moment: 1 / (interval to the edge before it).
  std::uint64_t interval_at_loss_cycles = 0;
  double edge_rate_at_loss_hz = 0.0;
  Cycles detected_at;  // the check that saw the difference
};

class EncoderIntegrity {
 public:
  // counting_vectors: the ISRs that update the counter (avr-gcc numbers,
  // e.g. {5, 6} for INT4/INT5). initial_expected_count: what the counter
  // should hold before the first edge; BeforeEdge is then given counts in
  // the firmware's own frame, one per edge (x4, its sign and zero).
  EncoderIntegrity(const Avr& avr, FirmwareVariable counter, const IsrProfiler& profiler,
                   std::vector<int> counting_vectors, std::int64_t initial_expected_count = 0);
  // In the firmware's convention: BeforeEdge is given the plant's x4 count
  // (power_on_count_x4 before the first edge). value_at_reset: the counter
  // before the firmware ran; wrap_bits as for CounterCheck.
  EncoderIntegrity(const Avr& avr, FirmwareVariable counter, const IsrProfiler& profiler,
                   std::vector<int> counting_vectors, const EncoderCounterConvention& declared,
                   std::int64_t power_on_count_x4, std::int64_t value_at_reset, int wrap_bits);
  EncoderIntegrity(const EncoderIntegrity&) = delete;
  EncoderIntegrity& operator=(const EncoderIntegrity&) = delete;

  // The encoder part calls this just before it drives an edge, with the
  // count it sends with that edge.
  void BeforeEdge(Cycles now, std::int64_t count_after) noexcept;
  // A check at any other moment (e.g. the end of the run); it counts only
  // if the counting ISRs are idle.
  void Check(Cycles now) noexcept;

  const EncoderIntegrityReport& report() const noexcept { return report_; }

 private:
  bool Settled() const noexcept;

  const Avr& avr_;
  FirmwareVariable counter_;
  const IsrProfiler& profiler_;
  std::vector<int> vectors_;
  EncoderIntegrityReport report_;
  EncoderCheck check_state_;
  CounterCheck check_;       // writes check_state_
  std::int64_t count_ = 0;   // the count sent with the last edge
  bool unverified_ = false;  // edges sent since the last agreeing check
  Cycles first_unverified_;
  std::uint64_t first_unverified_index_ = 0;
  std::uint64_t first_unverified_interval_ = 0;
  Cycles last_edge_;
  bool have_last_edge_ = false;
};

}  // namespace cosim
