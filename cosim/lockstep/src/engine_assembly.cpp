// The engine's assembly: the scenario checked, the MCU loaded, the plant, its
// sensor models and the parts made, the firmware variables resolved.
#include "cosim/engine.h"

#include <algorithm>
#include <stdexcept>

#include "cosim/csv_recorder.h"
#include "cosim/eeprom_image.h"
#include "cosim/firmware_image.h"
#include "cosim/pin_probe.h"
#include "cosim/serial_log.h"
#include "cosim/vcd_writer.h"
#include "cosim/wiring_usage.h"
#include "engine_units.h"

extern "C" {
#include <simavr/sim_cycle_timers.h>
}

namespace cosim {

using engine_units::SecondsToCycles;
using engine_units::WrapAngle;

namespace {

// Where a static variable ends: no stack may grow below it.
std::uint16_t StaticDataEnd(const ElfSymbols& symbols, std::uint32_t ramend) {
  std::uint32_t end = 0;
  for (const ElfSymbol& s : symbols.all()) {
    if (s.is_function || s.address < 0x200 || s.address > ramend) continue;
    end = std::max(end, s.address + s.size_bytes);
  }
  return std::uint16_t(end);
}

}  // namespace

// The encoder's count at power-on, in the rig's x4 frame.
std::int64_t Engine::PowerOnCount() const { return std::int64_t(std::llround(sensor_params_.encoder_power_on_count)); }

// The plant and its sensor models, from the scenario's preset, overrides and seed.
void Engine::MakePlant() {
  plant_params_ = MakePlantParams(scenario_.plant_preset, scenario_.plant_overrides);
  sensor_params_ = MakeSensorParams(scenario_.sensor_overrides);
  plant_params_.integrator.input_hold_s = quantum_s_;
  applied_supply_v_ = plant_params_.bridge.supply_voltage_v;
  plant::State initial;
  initial.cart_pos_m = scenario_.initial.cart_position_m;
  initial.cart_vel_m_per_s = scenario_.initial.cart_velocity_m_per_s;
  initial.theta_rad = WrapAngle(scenario_.initial.theta_rad);  // hanging is -pi: the encoder reads -1200
  initial.theta_dot_rad_per_s = scenario_.initial.theta_rate_rad_per_s;
  schedule_ = std::make_unique<PlantSchedule>(std::make_unique<plant::Plant>(plant_params_, initial), quantum_,
                                              f_cpu_hz_, options_.plan_ahead_quanta);
  sampler_ = std::make_unique<PlantSampler>(*schedule_, f_cpu_hz_,
                                            [this](const SaturationSpan& span) { EmitSaturation(span); });
  encoder_model_ = std::make_unique<plant::Encoder>(sensor_params_.encoder, plant::Rng(scenario_.seed, kEncoderStream));
  sonar_model_ = std::make_unique<plant::Hcsr04Model>(sensor_params_.sonar, plant::Rng(scenario_.seed, kSonarStream));
  count_offset_ = PowerOnCount() - encoder_model_->Count(initial.theta_rad);
}

// The parts on the MCU's pins, as the scenario wires them.
void Engine::MakeParts() {
  const std::int64_t power_on_count = PowerOnCount();
  const Wiring& w = scenario_.wiring;
  pins_ = std::make_unique<InputPins>(*avr_);
  encoder_ = std::make_unique<QuadratureEncoder>(*avr_, *pins_,
                                                 QuadratureEncoderConfig{w.encoder_a, w.encoder_b, power_on_count});
  Hcsr04Config sonar_config{w.sonar_trig, w.sonar_echo, sensor_params_.sonar.min_trigger_high_s,
                            sensor_params_.sonar.min_cycle_s, sensor_params_.sonar.lockout_s};
  SonarEchoSource& echo_source = *this;
  sonar_ = std::make_unique<Hcsr04>(*avr_, *pins_, echo_source, sonar_config);
  motor_ = std::make_unique<MotorDriver>(
      *avr_, MotorDriverConfig{w.motor_ena, w.motor_in1, w.motor_in2, w.ena_connected, w.ena_jumpered}, quantum_);
  motor_->Listen(&Engine::OnBridgeChange, this);
  wiring_usage_ = std::make_unique<WiringUsage>(*avr_, w);
  serial_ = std::make_unique<SerialPort>(*avr_);
  switches_ = std::make_unique<InputSwitches>(*avr_, *pins_, w, scenario_.steps, scenario_.seed);
}

// Firmware variables: the listed ones, then the encoder counter if the ELF has it.
void Engine::ResolveFirmwareVariables() {
  const std::int64_t power_on_count = PowerOnCount();
  for (const std::string& spec : scenario_.recording.firmware_symbols) {
    firmware_vars_.push_back(ResolveFirmwareVariable(symbols_, spec));
  }
  const EncoderCounterVariable counter =
      ResolveEncoderCounter(symbols_, scenario_.recording.encoder_counter_symbol, scenario_.recording.encoder_counter);
  result_.encoder_check.unavailable_reason = counter.unusable;
  if (!result_.needs_elf.empty())
    result_.encoder_check.unavailable_reason = "a HEX has no symbols: the counter needs the ELF";
  if (counter.variable) {
    for (std::size_t i = 0; i < firmware_vars_.size(); ++i) {
      if (firmware_vars_[i].name == counter.variable->name) encoder_counter_index_ = int(i);
    }
    if (encoder_counter_index_ < 0) {
      encoder_counter_index_ = int(firmware_vars_.size());
      firmware_vars_.push_back(*counter.variable);
    }
    const FirmwareVariable& v = firmware_vars_[std::size_t(encoder_counter_index_)];
    const double at_reset = avr_->Read(v).value_or(0.0);
    counter_check_ = std::make_unique<CounterCheck>(scenario_.recording.encoder_counter, power_on_count,
                                                    std::int64_t(at_reset), counter.wrap_bits, result_.encoder_check);
    encoder_->RecordTurns();  // the check follows the count's path, turn by turn
  }
  if (firmware_vars_.size() > std::size_t(kMaxFirmwareColumns)) {
    throw std::invalid_argument("at most " + std::to_string(kMaxFirmwareColumns) +
                                " firmware variables can be recorded");
  }
  for (const FirmwareVariable& v : firmware_vars_) result_.firmware_columns.push_back("fw_" + v.name);
}

Engine::Engine(const Scenario& scenario, EngineOptions options) : scenario_(scenario), options_(std::move(options)) {
  if (scenario_.controller != Scenario::Controller::kFirmware) {
    throw std::invalid_argument(scenario_.source_file.string() +
                                ": the lockstep engine runs firmware; 'controller: model' is the model runner's");
  }
  if (scenario_.quantum_cycles == 0) throw std::invalid_argument("quantum_cycles must be > 0");
  if (!(scenario_.duration_s > 0.0)) throw std::invalid_argument("duration_s must be > 0");
  if (!(scenario_.recording.sample_period_s > 0.0)) throw std::invalid_argument("sample_period_s must be > 0");

  AvrOptions avr_options;
  avr_options.core = scenario_.core;
  avr_ = std::make_unique<Avr>(scenario_.firmware, avr_options);
  LoadInitialEeprom(scenario_.eeprom, *avr_, "atmega2560");
  if (CheckFirmwareFile(scenario_.firmware, "atmega2560") == FirmwareFormat::kElf) {
    symbols_ = ElfSymbols::Read(scenario_.firmware);
  } else {
    result_.needs_elf = HexModeLimits();
  }
  f_cpu_hz_ = avr_->f_cpu_hz();
  quantum_ = Cycles{scenario_.quantum_cycles};
  quantum_s_ = double(quantum_.count) / double(f_cpu_hz_);
  end_ = Cycles{SecondsToCycles(scenario_.duration_s, f_cpu_hz_)};
  sample_period_ = Cycles{std::max<std::uint64_t>(1, SecondsToCycles(scenario_.recording.sample_period_s, f_cpu_hz_))};

  MakePlant();
  MakeParts();
  FaultMonitorConfig monitor;
  monitor.hang_timeout_cycles = SecondsToCycles(scenario_.hang_timeout_s, f_cpu_hz_);
  monitor.code_end_byte = avr_->raw()->codeend;
  monitor.static_data_end = StaticDataEnd(symbols_, avr_->raw()->ramend);
  monitor_ = std::make_unique<FaultMonitor>(avr_->raw(), monitor);

  ResolveFirmwareVariables();
  PrepareSteps();
}

Engine::~Engine() {
  if (avr_) {
    avr_cycle_timer_cancel(avr_->raw(), &Engine::OnWakeTimer, this);
    avr_cycle_timer_cancel(avr_->raw(), &Engine::OnSampleTimer, this);
  }
}

}  // namespace cosim
