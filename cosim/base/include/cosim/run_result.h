#pragma once
// How a run ended, as a value: the verdict and the command read it; nothing
// about a firmware fault is an exception.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/execution_core.h"
#include "cosim/cycles.h"
#include "cosim/end_stop_hit.h"
#include "cosim/sample.h"
#include "cosim/saturation.h"
#include "cosim/serial_bytes.h"

namespace cosim {

class RecordingSink;

enum class Outcome {
  kCompleted,       // reached the end time
  kFell,            // the pendulum fell (see EngineOptions::fall_angle_rad)
  kCrashed,         // invalid opcode, PC outside the code, SP outside SRAM, bad data access
  kHung,            // nothing observable for hang_timeout_s, stuck in an ISR, or asleep for good (fault_monitor.h)
  kWatchdogReset,   // the watchdog reset the MCU (and the run stops on it): a fault unless expected
  kWallClockLimit,  // the run took longer than wall_clock_limit_s
  kEmulatorError,   // simavr reported something it does not model (the result would be wrong)
  kInterrupted,     // SIGINT/SIGTERM stopped it (EngineOptions::stop_requested)
};

// "completed", "fell", "crashed", "hung", "watchdog_reset", "wall_clock_limit", "emulator_error",
// "interrupted".
std::string_view OutcomeName(Outcome outcome) noexcept;

// Where something happened in the firmware.
struct FirmwareSite {
  Cycles cycle;
  std::uint32_t pc_byte_address = 0;
  std::string symbol;  // "loop+0x1a", from the ELF
};

// The firmware's encoder counter against the count the encoder part sent,
// in the firmware's convention (counter_check.h fills it in).
struct EncoderCheck {
  bool available = false;             // the firmware has a usable counter symbol
  std::string unavailable_reason;     // set when it has one that cannot be used (e.g. 2 bytes, undeclared)
  std::uint64_t samples_checked = 0;  // settled samples (no edge in flight) since the check started
  std::uint64_t mismatches = 0;       // ... at which the counter left the decoder's tolerance: lost edges
  std::optional<Cycles> first_mismatch;
  std::int64_t first_mismatch_sent = 0;  // the plant's x4 count, our frame
  std::int64_t first_mismatch_firmware = 0;
  std::int64_t first_mismatch_expected_min = 0;  // what a correct decoder could hold then
  std::int64_t first_mismatch_expected_max = 0;
  // No check before the firmware first wrote the counter: the first sample at
  // which it differs from its value at reset (SRAM before the C runtime ran).
  std::int64_t value_at_reset = 0;
  std::optional<Cycles> first_written;
  std::uint64_t changes_after_written = 0;  // samples at which it differed from the sample before
  // How far the count sent ranged (x4 counts) since the counter was first
  // written: under 8 (two quadrature cycles) an x1 or x2 decoder need not
  // have counted again.
  std::int64_t count_range_after_written_x4 = 0;
  // The check starts at the first settled sample once the counter is written.
  std::optional<Cycles> synchronised;
  std::uint64_t samples_before_sync = 0;  // settled samples before that
  // The convention: declared, or fitted (scale 0: not determined yet).
  int scale = 0;                                // 1, 2, 4
  int sign = 0;                                 // +1, -1
  std::int64_t offset_min = 0, offset_max = 0;  // the counter's value at power-on (a range for x1/x2)
  bool scale_declared = false, sign_declared = false, offset_declared = false;
  int candidates_left = 0;  // conventions still consistent when not determined
  // No x1/x2/x4, +/- convention (or not the declared one) fits the counter:
  // reported as a scale/sign mismatch, never as lost edges.
  bool convention_mismatch = false;
  std::optional<Cycles> convention_mismatch_at;
  std::int64_t fit_first_sent = 0, fit_first_firmware = 0;  // the first checked sample
  std::int64_t fit_last_sent = 0, fit_last_firmware = 0;    // the one no convention fitted
};

struct RunResult {
  Outcome outcome = Outcome::kCompleted;
  std::string detail;                // one line: what happened
  std::optional<FirmwareSite> site;  // where, for firmware faults
  int stop_signal = 0;               // kInterrupted: the signal's number
  Cycles simulated{0};
  double simulated_s = 0.0;
  double wall_s = 0.0;
  double realtime_factor = 0.0;  // simulated s per wall s
  // What executed the firmware (the summary's line; no report carries it:
  // both cores give the same files). core_note says why it is not the
  // scenario's choice.
  ExecutionCore core = ExecutionCore::kFast;
  std::string core_note;

  // The plant.
  double max_abs_theta_deg = 0.0;  // the free pendulum once up, since the last release (a hold keeps it)
  double final_cart_position_m = 0.0;
  double final_theta_deg = 0.0;
  std::optional<double> fell_at_s;
  // Every hit is counted; the first few are kept with their times. A model
  // controller run has no stops: there a hit is the cart reaching a stop's
  // position from inside the track (mil_runner.h).
  EndStopLog end_stops;
  // The actuator flat out (saturation.h), kept with the samples (keep_samples);
  // the live verdict sees them as they end.
  std::vector<SaturationSpan> saturation_spans;
  // How often the engine woke up, and how many of those cut a plan short
  // because the bridge pins changed (see engine.h).
  std::uint64_t engine_wakes = 0;
  std::uint64_t plan_cuts = 0;
  std::uint64_t simavr_runs = 0;  // avr_run calls: batches of instructions (instruction_batch.h)

  // A HEX firmware (no ELF): what this run could not do, each once, for the
  // summary and the JSON (empty with an ELF).
  std::vector<std::string> needs_elf;

  // The parts.
  std::uint64_t encoder_edges_sent = 0;
  std::int64_t encoder_count_sent = 0;
  std::optional<std::int64_t> encoder_count_firmware;  // its counter at the end
  std::uint64_t encoder_changes_dropped = 0;
  EncoderCheck encoder_check;
  std::uint64_t sonar_measurements = 0;
  std::uint64_t sonar_ignored_triggers = 0;          // while the module was busy (ECHO high)
  std::uint64_t sonar_early_triggers = 0;            // sooner than its echo cycle after an answered one (hcsr04.h)
  std::uint64_t sonar_lockout_ignored_triggers = 0;  // idle, but inside its lockout: not answered
  double sonar_min_cycle_s = 0.0;                    // that cycle
  std::optional<double> sonar_shortest_trigger_interval_s;  // from an answered trigger to the next one
  std::uint64_t watchdog_resets = 0;
  std::vector<FirmwareSite> watchdog_reset_sites;

  // Scenario steps: wait steps that timed out (by source line) and the like.
  std::vector<std::string> step_notes;
  // Rig signals the firmware did not use as wired (wiring_usage.h): warnings only.
  std::vector<std::string> wiring_warnings;
  std::vector<std::string> emulator_messages;  // simavr warnings/errors seen

  // Recorded data, kept in memory only if asked (EngineOptions::keep_samples:
  // tests); a run of `cosim run` hands it to live_sink as it is made instead.
  std::vector<std::string> firmware_columns;
  std::vector<Sample> samples;
  std::vector<SerialByte> serial_from_firmware;
  std::vector<SerialByte> serial_to_firmware;
  std::shared_ptr<RecordingSink> live_sink;  // saw the samples and serial bytes as they were made

  // Files written (empty when not recording to disk).
  std::filesystem::path csv_path, vcd_path, serial_log_path;
};

// What a run with a HEX firmware lacks, as RunResult::needs_elf lists it.
std::vector<std::string> HexModeLimits();

}  // namespace cosim
