// The fast core against simavr's interpreter on whole firmware, in one
// process: the same scenario runs on the reference core, which records the
// machine at every engine sync point (each quantum boundary, where the
// engine wakes) and at every interrupt entry, then on the fast core, which
// is compared with that record point by point: cycle, PC, SREG, SP,
// r0-r31, and all of SRAM, the I/O space and EEPROM (hashed). Every
// fixture runs this way, and the paper's firmware under three scenarios.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cosim/engine.h"
#include "cosim/scenario_loader.h"
#include "fixture_path.h"
#include "foreign_rig.h"

extern "C" {
#include <simavr/avr_eeprom.h>
#include <simavr/sim_cycle_timers.h>
#include <simavr/sim_interrupts.h>
}

namespace cosim {
namespace {

std::uint64_t Hash(const std::uint8_t* bytes, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 8 bytes at a time
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes + i, 8);
    h = (h ^ w) * 1099511628211ull;
  }
  for (; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

struct MachinePoint {
  int vector = -1;  // -1: a sync point; else the interrupt entered
  std::uint64_t cycle = 0;
  std::uint32_t pc = 0;
  std::uint8_t sreg = 0;
  std::uint16_t sp = 0;
  std::array<std::uint8_t, 32> registers{};
  std::uint64_t io = 0, sram = 0, eeprom = 0;

  bool operator==(const MachinePoint&) const = default;
};

std::string Describe(const MachinePoint& p) {
  char line[200];
  std::snprintf(line, sizeof line, "%s cycle %" PRIu64 " PC 0x%05x SREG 0x%02x SP 0x%04x",
                p.vector < 0 ? "sync" : ("irq " + std::to_string(p.vector)).c_str(), p.cycle, p.pc, p.sreg, p.sp);
  return line;
}

// Records (reference) or checks (fast) the machine at each point.
class MachineRecorder final : public EngineHook {
 public:
  explicit MachineRecorder(const std::vector<MachinePoint>* expected) : expected_(expected) {}

  void OnAttach(Engine& engine) override {
    avr_ = engine.avr().raw();
    quantum_ = engine.quantum().count;
    Arm();
    for (int i = 0; i < avr_->interrupts.vector_count; ++i) {
      avr_irq_register_notify(avr_->interrupts.vector[i]->irq + AVR_INT_IRQ_RUNNING, &OnRunning, this);
    }
  }
  void OnMcuReset(Engine&, Cycles) override { Arm(); }  // a reset empties the timers

  const std::vector<MachinePoint>& points() const { return points_; }
  std::size_t checked() const { return checked_; }
  const std::string& first_mismatch() const { return first_mismatch_; }

 private:
  void Arm() {
    const std::uint64_t next = (avr_->cycle / quantum_ + 1) * quantum_;
    avr_cycle_timer_register(avr_, next - avr_->cycle, &OnSync, this);
  }
  static avr_cycle_count_t OnSync(avr_t*, avr_cycle_count_t when, void* param) {
    auto* self = static_cast<MachineRecorder*>(param);
    self->Take(-1);
    return when + self->quantum_;
  }
  static void OnRunning(avr_irq_t* irq, std::uint32_t value, void* param) {
    if (value == 0) return;
    auto* self = static_cast<MachineRecorder*>(param);
    int vector = 0;
    for (int i = 0; i < self->avr_->interrupts.vector_count; ++i) {
      if (self->avr_->interrupts.vector[i]->irq + AVR_INT_IRQ_RUNNING == irq)
        vector = self->avr_->interrupts.vector[i]->vector;
    }
    self->Take(vector);
  }
  void Take(int vector) {
    MachinePoint p;
    p.vector = vector;
    p.cycle = avr_->cycle;
    p.pc = avr_->pc;
    for (int i = 0; i < 8; ++i) p.sreg = std::uint8_t(p.sreg | (avr_->sreg[i] ? 1u << i : 0u));
    p.sp = std::uint16_t(avr_->data[R_SPL] | (avr_->data[R_SPH] << 8));
    std::memcpy(p.registers.data(), avr_->data, 32);
    p.io = Hash(avr_->data + 32, 0x200 - 32);
    p.sram = Hash(avr_->data + 0x200, std::size_t(avr_->ramend) + 1 - 0x200);
    avr_eeprom_desc_t desc{nullptr, 0, std::uint32_t(avr_->e2end) + 1};
    avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &desc);
    p.eeprom = desc.ee ? Hash(desc.ee, desc.size) : 0;
    if (expected_ == nullptr) {
      points_.push_back(p);
      return;
    }
    if (!first_mismatch_.empty()) return;
    const std::size_t i = checked_++;
    if (i >= expected_->size()) {
      first_mismatch_ = "point " + std::to_string(i) + " (" + Describe(p) + ") past the reference's last";
    } else if (!(p == (*expected_)[i])) {
      const MachinePoint& r = (*expected_)[i];
      std::string what = r.registers != p.registers ? "registers"
                         : r.io != p.io             ? "I/O space"
                         : r.sram != p.sram         ? "SRAM"
                         : r.eeprom != p.eeprom     ? "EEPROM"
                                                    : "cycle/PC/SREG/SP";
      first_mismatch_ =
          "point " + std::to_string(i) + ": " + what + " differ; reference " + Describe(r) + ", fast " + Describe(p);
    }
  }

  const std::vector<MachinePoint>* expected_;
  avr_t* avr_ = nullptr;
  std::uint64_t quantum_ = 160;
  std::vector<MachinePoint> points_;
  std::size_t checked_ = 0;
  std::string first_mismatch_;
};

struct Lockstep {
  std::size_t points = 0;
  std::size_t interrupts = 0;
  std::string mismatch;
  std::string reference_error, fast_error;  // an engine that would not build or run
  Outcome reference_outcome{}, fast_outcome{};
  std::string reference_site, fast_site;  // cycle and PC of the outcome
  std::vector<std::uint8_t> reference_final, fast_final;
};

// Runs `scenario` on the reference core, recording, then on the fast core, checking.
Lockstep RunLockstep(Scenario scenario) {
  Lockstep l;
  std::vector<MachinePoint> reference;
  for (ExecutionCore core : {ExecutionCore::kReference, ExecutionCore::kFast}) {
    scenario.core = core;
    const bool fast = core == ExecutionCore::kFast;
    try {
      EngineOptions options;
      options.keep_samples = false;
      options.keep_serial = false;
      Engine engine(scenario, options);
      MachineRecorder recorder(fast ? &reference : nullptr);
      engine.AddHook(&recorder);
      const RunResult result = engine.Run();
      const avr_t* avr = engine.avr().raw();
      (fast ? l.fast_outcome : l.reference_outcome) = result.outcome;
      if (result.site) {
        (fast ? l.fast_site : l.reference_site) =
            std::to_string(result.site->cycle.count) + " " + std::to_string(result.site->pc_byte_address);
      }
      (fast ? l.fast_final : l.reference_final).assign(avr->data, avr->data + avr->ramend + 1);
      if (fast) {
        l.mismatch = recorder.first_mismatch();
        if (l.mismatch.empty() && recorder.checked() != reference.size()) {
          l.mismatch = "the fast run has " + std::to_string(recorder.checked()) + " points, the reference " +
                       std::to_string(reference.size());
        }
      } else {
        reference = recorder.points();
        l.points = reference.size();
        for (const MachinePoint& p : reference) l.interrupts += p.vector >= 0;
      }
    } catch (const std::exception& e) {
      (fast ? l.fast_error : l.reference_error) = e.what();
    }
  }
  return l;
}

void ExpectIdentical(const Lockstep& l) {
  EXPECT_EQ(l.reference_error, l.fast_error);
  EXPECT_EQ(l.mismatch, "");
  EXPECT_EQ(l.reference_outcome, l.fast_outcome);
  EXPECT_EQ(l.reference_site, l.fast_site);
  EXPECT_TRUE(l.reference_final == l.fast_final) << "the final data space differs";
}

// --- every fixture ------------------------------------------------------------

std::vector<std::string> Fixtures() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(test::SourceFile("firmware/fixtures"))) {
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class EveryFixture : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFixture, RunsIdenticallyOnBothCores) {
  Scenario s = GetParam() == "foreign_rig" ? test::ForeignRigScenario(0.4) : Scenario{};
  if (GetParam() != "foreign_rig") {
    s.name = GetParam();
    s.firmware = test::FixtureElf(GetParam());
    s.duration_s = 0.4;
    s.recording.serial_log = false;
  }
  const Lockstep l = RunLockstep(s);
  ExpectIdentical(l);
  // A fixture that crashes in its first quantum has no point: its outcome,
  // crash site and final memory are what is compared.
  if (l.reference_error.empty() && l.reference_outcome != Outcome::kCrashed) {
    EXPECT_GT(l.points, 0u);
  }
  RecordProperty("points", int(l.points));
  RecordProperty("interrupt_entries", int(l.interrupts));
}

INSTANTIATE_TEST_SUITE_P(Fixtures, EveryFixture, ::testing::ValuesIn(Fixtures()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// --- the paper's firmware -------------------------------------------------------

class PaperFirmware : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperFirmware, RunsIdenticallyOnBothCores) {
  LoadOptions load;
  load.variables["COSIM_FIRMWARE_DIR"] = test::FirmwareFile("").string();
  Scenario s = LoadScenario(test::SourceFile(GetParam()), load);
  s.duration_s = std::min(s.duration_s, 4.0);
  const Lockstep l = RunLockstep(s);
  ExpectIdentical(l);
  EXPECT_GT(l.points, 20000u);
  EXPECT_GT(l.interrupts, 1000u) << "the paper's firmware runs timer and encoder interrupts";
  RecordProperty("points", int(l.points));
  RecordProperty("interrupt_entries", int(l.interrupts));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, PaperFirmware,
                         ::testing::Values("scenarios/paper/fig08_release.yaml", "scenarios/paper/fig11_firmware.yaml",
                                           "scenarios/firmware/release_damped_position_loop.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return std::filesystem::path(p.param).stem().string();
                         });

}  // namespace
}  // namespace cosim
