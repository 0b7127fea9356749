// Batching instructions up to the next cycle timer (instruction_batch.h)
// changes nothing a run records: the paper's firmware, each fault of the
// faults fixture, a watchdog boot loop and the ISR profiler give exactly the
// same samples, serial bytes, sites, profile and final CPU state in batches
// as with one instruction per avr_run, in far fewer avr_run calls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cosim/engine.h"
#include "cosim/isr_profiler.h"
#include "cosim/isr_report.h"
#include "cosim/loop_timer.h"
#include "engine_test_util.h"
#include "fixture_path.h"
#include "foreign_rig.h"
#include "test_units.h"

namespace cosim {
namespace {

using test::kDeg;

// What a run leaves behind, down to the CPU's registers and SRAM.
struct Trace {
  RunResult result;
  std::uint64_t final_cycle = 0;
  std::uint32_t final_pc = 0;
  std::vector<std::uint8_t> data;  // registers, I/O space, SRAM
  std::string profile_json;
};

enum class Profile { kNone, kIsr, kIsrAndLoop };

Trace RunOnce(const Scenario& scenario, bool batch, EngineOptions options = {}, Profile profile = Profile::kNone) {
  options.batch_instructions = batch;
  Engine engine(scenario, options);
  std::optional<IsrProfiler> profiler;
  std::optional<FunctionEntryTimer> loop;
  if (profile != Profile::kNone) profiler.emplace(engine.avr(), &engine.symbols());
  if (profile == Profile::kIsrAndLoop) {
    const auto serial_event_run = engine.symbols().Find("_Z14serialEventRunv");  // once per pass of loop()
    if (!serial_event_run) throw std::runtime_error("the firmware has no serialEventRun");
    loop.emplace(engine.avr(), serial_event_run->address, "serialEventRun");
  }
  Trace t;
  t.result = engine.Run();
  const avr_t* avr = engine.avr().raw();
  t.final_cycle = avr->cycle;
  t.final_pc = avr->pc;
  t.data.assign(avr->data, avr->data + avr->ramend + 1);
  if (profiler) {
    IsrReport report;
    report.profile = profiler->Snapshot();
    if (loop) report.loop = loop->Summary();
    t.profile_json = IsrReportJson(report, &engine.symbols());
  }
  return t;
}

bool SameSample(const Sample& a, const Sample& b) {
  return a.cycle == b.cycle && a.firmware_count == b.firmware_count &&
         std::memcmp(a.values.data(), b.values.data(), sizeof a.values) == 0 &&
         std::memcmp(a.firmware.data(), b.firmware.data(), sizeof a.firmware) == 0;
}

bool SameBytes(const std::vector<SerialByte>& a, const std::vector<SerialByte>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].cycle != b[i].cycle || a[i].value != b[i].value) return false;
  }
  return true;
}

void ExpectSameRun(const Trace& single, const Trace& batched) {
  const RunResult& a = single.result;
  const RunResult& b = batched.result;
  EXPECT_EQ(OutcomeName(a.outcome), OutcomeName(b.outcome));
  EXPECT_EQ(a.detail, b.detail);
  ASSERT_EQ(a.site.has_value(), b.site.has_value());
  if (a.site) {
    EXPECT_EQ(a.site->cycle, b.site->cycle);
    EXPECT_EQ(a.site->pc_byte_address, b.site->pc_byte_address);
    EXPECT_EQ(a.site->symbol, b.site->symbol);
  }
  EXPECT_EQ(a.simulated, b.simulated);
  EXPECT_EQ(single.final_cycle, batched.final_cycle) << "the CPU ran on after the end";
  EXPECT_EQ(single.final_pc, batched.final_pc);
  EXPECT_TRUE(single.data == batched.data) << "registers, I/O or SRAM differ at the end";
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_TRUE(SameSample(a.samples[i], b.samples[i])) << "sample " << i << " at cycle " << a.samples[i].cycle.count;
  }
  EXPECT_TRUE(SameBytes(a.serial_from_firmware, b.serial_from_firmware));
  EXPECT_TRUE(SameBytes(a.serial_to_firmware, b.serial_to_firmware));
  EXPECT_EQ(a.engine_wakes, b.engine_wakes);
  EXPECT_EQ(a.plan_cuts, b.plan_cuts);
  EXPECT_EQ(a.encoder_edges_sent, b.encoder_edges_sent);
  EXPECT_EQ(a.encoder_count_firmware, b.encoder_count_firmware);
  EXPECT_EQ(a.sonar_measurements, b.sonar_measurements);
  EXPECT_EQ(a.watchdog_resets, b.watchdog_resets);
  ASSERT_EQ(a.watchdog_reset_sites.size(), b.watchdog_reset_sites.size());
  for (std::size_t i = 0; i < a.watchdog_reset_sites.size(); ++i) {
    EXPECT_EQ(a.watchdog_reset_sites[i].cycle, b.watchdog_reset_sites[i].cycle) << "reset " << i;
  }
  EXPECT_EQ(single.profile_json, batched.profile_json);
}

// Held, sent a serial command, released: the sonar with beam noise, so every
// part and the firmware's serial parser are in the run.
Scenario PaperRun(double duration_s) {
  Scenario s = test::FirmwareScenario(test::FirmwareFile("pendulum/pendulum_firmware.elf"), duration_s);
  s.sensor_overrides["sonar.jitter_sigma_s"] = 10e-6;
  s.steps.push_back(test::At(0.0, HoldStep{-10.0 * kDeg}));
  s.steps.push_back(test::At(0.3, SerialWriteStep{"gp 0.1945 0 0.3\n"}));
  s.steps.push_back(test::At(0.8, HoldStep{3.0 * kDeg}));
  s.steps.push_back(test::At(1.0, ReleaseStep{}));
  return s;
}

// Not our firmware: other pins, a 4 kHz Timer1 PWM, x4 decoding from PIND with
// its own zero, the control law in a 200 Hz timer handler and a main() that
// only sleeps; pushed at the tip so the encoder and the bridge both work.
TEST(InstructionBatch, ForeignTimerDrivenFirmwareIsTheSameInBatchesAndAlive) {
  const Scenario s = test::ForeignRigScenario(1.5);
  const Trace single = RunOnce(s, false);
  const Trace batched = RunOnce(s, true);
  ExpectSameRun(single, batched);
  EXPECT_EQ(OutcomeName(batched.result.outcome), "completed") << batched.result.detail;
  EXPECT_GT(batched.result.encoder_edges_sent, 20u);
  // The 4 kHz PWM drove the cart: in the recorded period means (an instant
  // sample 1 ms apart lands on one PWM phase) and in its travel.
  double travel_m = 0.0, peak_duty = 0.0;
  for (const Sample& sample : batched.result.samples) {
    travel_m = std::max(travel_m, std::abs(sample[kColCartPosition_m]));
    peak_duty = std::max(peak_duty, std::abs(sample[kColDuty]));
  }
  EXPECT_GT(travel_m, 1e-3) << "the 4 kHz PWM never moved the cart";
  EXPECT_GT(peak_duty, 0.05) << "the recorded duty missed the 4 kHz PWM";
  const auto ticks = ElfSymbols::Read(test::FixtureElf("foreign_rig")).Find("control_ticks");
  ASSERT_TRUE(ticks.has_value());
  const unsigned calls = batched.data[ticks->address] | (batched.data[ticks->address + 1] << 8);
  EXPECT_NEAR(calls, 300, 1) << "the 200 Hz control handler";
  EXPECT_LT(batched.result.simavr_runs * 3, single.result.simavr_runs);
}

TEST(InstructionBatch, PaperFirmwareRunIsTheSameInBatches) {
  const Scenario s = PaperRun(2.0);
  const Trace single = RunOnce(s, false);
  const Trace batched = RunOnce(s, true);
  ExpectSameRun(single, batched);
  std::string serial;
  for (const SerialByte& b : batched.result.serial_from_firmware) serial.push_back(char(b.value));
  EXPECT_NE(serial.find("OK gp"), std::string::npos) << serial;
  EXPECT_GT(batched.result.encoder_edges_sent, 0u);
  EXPECT_GT(batched.result.sonar_measurements, 0u);
  // One avr_run per instruction, against one per stretch up to the next timer.
  EXPECT_LT(batched.result.simavr_runs * 3, single.result.simavr_runs)
      << single.result.simavr_runs << " single, " << batched.result.simavr_runs << " batched";
}

TEST(InstructionBatch, IsrProfileIsTheSameInBatches) {
  const Scenario s = PaperRun(1.5);
  const Trace single = RunOnce(s, false, {}, Profile::kIsr);
  const Trace batched = RunOnce(s, true, {}, Profile::kIsr);
  ASSERT_NE(batched.profile_json.find("__vector_"), std::string::npos) << batched.profile_json;
  ExpectSameRun(single, batched);
}

TEST(InstructionBatch, LoopTimingAfterEveryInstructionIsTheSameInBatches) {
  const Scenario s = PaperRun(0.5);
  const Trace single = RunOnce(s, false, {}, Profile::kIsrAndLoop);
  const Trace batched = RunOnce(s, true, {}, Profile::kIsrAndLoop);
  ASSERT_NE(batched.profile_json.find("serialEventRun"), std::string::npos) << batched.profile_json;
  ExpectSameRun(single, batched);
}

// Each fault ends the run inside a batch: a stack overflow (the stack floor
// IRQ, from inside a PUSH/CALL), a refused EICALL, an invalid opcode, a hang,
// a sleep with interrupts off. The CPU must stop where single steps stop it.
TEST(InstructionBatch, FaultsEndTheRunAtTheSameInstruction) {
  for (const char* command : {"r", "j", "o", "h", "s"}) {
    SCOPED_TRACE(std::string("fail ") + command);
    Scenario s = test::FirmwareScenario(test::FixtureElf("faults"), 1.0);
    s.steps.push_back(test::At(0.2, SerialWriteStep{command}));
    const Trace single = RunOnce(s, false);
    const Trace batched = RunOnce(s, true);
    EXPECT_NE(OutcomeName(batched.result.outcome), "completed");
    ExpectSameRun(single, batched);
  }
}

// simavr's reset sets run_cycle_limit back to 1: every boot after a watchdog
// reset must still run in batches.
TEST(InstructionBatch, WatchdogBootLoopIsTheSameAndStaysBatchedAfterResets) {
  EngineOptions options;
  options.stop_on_watchdog_reset = false;
  const Scenario s = test::FirmwareScenario(test::FixtureElf("watchdog_loop"), 0.5);
  const Trace single = RunOnce(s, false, options);
  const Trace batched = RunOnce(s, true, options);
  ExpectSameRun(single, batched);
  ASSERT_GE(batched.result.watchdog_resets, 20u);
  EXPECT_LT(batched.result.simavr_runs * 3, single.result.simavr_runs)
      << single.result.simavr_runs << " single, " << batched.result.simavr_runs << " batched";
}

}  // namespace
}  // namespace cosim
