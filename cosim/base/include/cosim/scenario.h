#pragma once
// A whole experiment, validated: what the engine runs and what the verdict
// checks. Loaded from YAML by cosim/scenario (scenario_loader.h); the engine
// (engine.h) only ever sees this aggregate. Every time is already converted
// to SI at load time; the engine converts seconds to cycles once, at start.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "cosim/execution_core.h"
#include "cosim/compare_config.h"
#include "cosim/compare_op_kind.h"
#include "cosim/monte_carlo_config.h"

namespace cosim {

// The longest run a scenario (`duration`) or the command line (`--duration`)
// may ask for: a run's memory does not grow with it (the verdict reads the
// recording as it is made), its files do.
inline constexpr double kMaxDuration_s = 24.0 * 3600.0;

// An MCU pin, as the scenario names it (Arduino Mega pin number) resolved
// to its port and bit.
struct PinRef {
  char port = 'E';
  int bit = 4;
  int arduino_pin = 2;
};

// Which pin carries which signal. Defaults are the paper firmware's. A YAML
// scenario must say which it wants (`wiring:` names every signal, or is
// `default` or `none`); a Scenario built in C++ starts from the defaults.
struct Wiring {
  PinRef encoder_a{'E', 4, 2};
  PinRef encoder_b{'E', 5, 3};
  PinRef motor_ena{'E', 3, 5};
  PinRef motor_in1{'A', 0, 22};
  PinRef motor_in2{'A', 1, 23};
  PinRef sonar_trig{'A', 2, 24};
  PinRef sonar_echo{'A', 3, 25};
  // false: the ENA wire is cut; the L298's enable input then settles low and
  // the bridge is off (a sensitivity check).
  bool ena_connected = true;
  // `motor_ena: high`: the module's ENA jumper ties ENA high; the firmware
  // sets speed and direction with IN1/IN2 alone (motor_ena is unused).
  bool ena_jumpered = false;
  // false (`wiring: none`): no encoder, sonar or motor driver is attached;
  // the MCU runs alone and the plant coasts (MCU-only tests).
  bool rig_attached = true;
};

// Where a disturbance force acts.
enum class ForcePoint { kCart, kPendulumTip, kPendulumCom };
inline constexpr ForcePoint kForcePoints[] = {ForcePoint::kCart, ForcePoint::kPendulumTip, ForcePoint::kPendulumCom};

// The name scenarios, push logs and animations give it: cart, tip, com.
constexpr std::string_view ForcePointName(ForcePoint point) noexcept {
  switch (point) {
    case ForcePoint::kCart:
      return "cart";
    case ForcePoint::kPendulumTip:
      return "tip";
    case ForcePoint::kPendulumCom:
      return "com";
  }
  return "cart";
}

constexpr std::optional<ForcePoint> ForcePointNamed(std::string_view name) noexcept {
  for (const ForcePoint point : kForcePoints) {
    if (ForcePointName(point) == name) return point;
  }
  return std::nullopt;
}

// --- timed steps --------------------------------------------------------
struct HoldStep {  // a hand holds the pendulum at an angle (0 = upright)
  double angle_rad = 0.0;
};
struct ReleaseStep {};
struct DisturbStep {
  double force_n = 0.0;
  double duration_s = 0.0;
  ForcePoint point = ForcePoint::kCart;
};
struct SerialWriteStep {
  std::string text;  // bytes sent to UART0 at its byte rate
};
// In a serial_write step's text: where a sweep over `steps[K].serial_write`
// puts each run's value (the loader refuses it anywhere nothing sweeps).
inline constexpr std::string_view kSweptValuePlaceholder = "${value}";
struct WaitSerialStep {
  std::string pattern;  // ECMAScript regex matched against each received line
  double timeout_s = 1.0;
};
// A condition on a recorded signal: `signal` is a column name of
// cosim/sample.h and `value` is in that column's unit, e.g. "theta_deg"
// kAbsBelow 3.0 (the loader converts the file's `3 deg`).
struct Condition {
  std::string signal;
  CompareOp op = CompareOp::kBelow;
  double value = 0.0;
  // A pin's level instead of a recorded signal (firmware runs only): holds
  // when the pin is at `value` (1 high, 0 low); `signal` and `op` unused.
  std::optional<PinRef> pin;
};
struct WaitUntilStep {
  Condition condition;
  double timeout_s = 1.0;
};
struct SetStep {  // change a plant or sensor parameter mid-run
  // "plant.<name>" or "sensors.<name>" with <name> as in plant_overrides /
  // sensor_overrides (e.g. "plant.friction.cart_viscous_n_s_per_m",
  // "sensors.sonar.jitter_sigma_s"), or "model.setpoint_m",
  // "model.force_limit_n", "model.gains.<gain>" for the model controller.
  std::string parameter;
  double value = 0.0;  // in the unit the name ends with
};
enum class FaultKind { kEncoderChannelStuck, kSonarDropout, kMotorSupplySag };
struct FaultStep {
  FaultKind kind = FaultKind::kSonarDropout;
  double duration_s = 0.0;   // 0 = for the rest of the run
  char channel = 'A';        // encoder channel for kEncoderChannelStuck
  bool stuck_level = false;  // level it sticks at
  double supply_v = 0.0;     // kMotorSupplySag: the sagged supply
};

// A person or a switch at an input pin (input_switch.h): from the start of
// the run the pin is held at the idle level (the opposite of `level`, what the
// switch's resistor gives); the step drives it to `level` for `duration_s`,
// then lets it go back. Every step on one pin presses at the same level.
struct PinStep {
  PinRef pin;
  bool level = false;       // while pressed
  double duration_s = 0.0;  // 0: pressed for the rest of the run
  double bounce_s = 0.0;    // contact bounce after each change (0: a clean edge)
};

using StepAction = std::variant<HoldStep, ReleaseStep, DisturbStep, SerialWriteStep, WaitSerialStep, WaitUntilStep,
                                SetStep, FaultStep, PinStep>;

// `at` is absolute; `after` is relative to the end of the previous step
// (wait_* steps end when their condition holds).
struct TimedStep {
  enum class Anchor { kAt, kAfter } anchor = Anchor::kAt;
  double time_s = 0.0;
  StepAction action;
  int source_line = 0;  // for messages
};

// --- expectations -------------------------------------------------------
struct Expectation {
  enum class Kind {
    kBound,       // condition holds over [from_s, to_s]
    kMetric,      // a metric (metrics.h) compared with a threshold
    kSerialSeen,  // a line matching pattern appeared
    kSerialNotSeen,
    kNoEncoderLoss,  // firmware's counter == edges sent at every sample
    kNoWatchdogReset,
    kOutcome,      // the run's outcome name equals `outcome`
    kEndStopHits,  // the cart hit the end stops at most max_end_stop_hits times in the window
  } kind = Kind::kOutcome;
  std::string name;  // shown in JUnit
  Condition condition;
  double from_s = 0.0;
  std::optional<double> to_s;  // unset: end of run
  std::string metric;
  std::string pattern;
  std::string outcome = "completed";
  std::uint64_t max_end_stop_hits = 0;
  // Metrics on the cart position: the reference it steps to (unset: the
  // model controller's setpoint, or the position at the window start).
  std::optional<double> reference_m;
  int source_line = 0;
};

// --- the rest -----------------------------------------------------------
// How the firmware's encoder counter relates to the plant's quadrature
// count; whatever is not declared is fitted from the run (counter_check.h).
struct EncoderCounterConvention {
  std::optional<int> scale;            // counts per quadrature cycle: 1 (x1), 2 (x2) or 4 (x4)
  std::optional<int> sign;             // +1: counts up with the plant's count (B leads A); -1 mirrored
  std::optional<std::int64_t> offset;  // the counter's value at power-on, before any edge
  std::optional<int> bytes;            // the counter's size: needed to accept 1 or 2 bytes (they wrap)
};

struct RecordingOptions {
  double sample_period_s = 1e-3;
  bool csv = true;
  bool vcd = false;
  bool serial_log = true;
  bool plot = false;       // also draw <out>/<stem>.png, as `cosim run --plot` does
  bool animation = false;  // also draw <out>/<stem>.mp4, as `cosim run --animate` does
  // SRAM variables of the firmware recorded as columns (read by ELF symbol).
  std::vector<std::string> firmware_symbols;
  // The firmware's encoder counter, compared with the edges sent
  // (`encoder_counter_symbol: X` or `encoder_counter: {symbol: X, ...}`).
  std::string encoder_counter_symbol = "encoder_count";
  EncoderCounterConvention encoder_counter;
};

// The MCU's EEPROM as a board keeps it (eeprom_image.h): erased (0xFF), the
// firmware file's EEPROM data (an ELF's .eeprom, a HEX's 0x810000 records:
// what `avrdude -U eeprom:w:` would write, never an IDE upload), or a file;
// `keep_file` receives the contents when the run ends.
struct EepromConfig {
  enum class Initial { kErased, kFirmware, kFile } initial = Initial::kErased;
  std::filesystem::path initial_file;  // kFile: a raw image (.bin, ...) or Intel HEX (.hex, .eep)
  std::filesystem::path keep_file;     // empty: not kept
};

struct InitialState {
  double cart_position_m = 0.0;
  double cart_velocity_m_per_s = 0.0;
  double theta_rad = 3.14159265358979323846;  // hanging down
  double theta_rate_rad_per_s = 0.0;
};

// Model-in-the-loop controller instead of firmware (scenarios issue): the
// paper's Simulink controller (model_controller.h).
struct ModelControllerConfig {
  std::string layout = "parallel";  // "parallel" (sum of both PIDs) or "series" (cascade)
  std::string inner = "pid";        // "pid" or "lqr"
  // kp_angle, ki_angle, kd_angle, n_angle, kp_pos, ki_pos, kd_pos, n_pos; a
  // missing gain is 0 (n_*: no derivative filter is not allowed, see loader).
  std::map<std::string, double> gains;
  double force_limit_n = 12.0;
  double sample_time_s = 0.0;  // 0: continuous (every integration step)
  double setpoint_m = 0.0;     // cart position reference from t = 0
  // Units the PIDs see their inputs in (the paper leaves them open; cm and
  // rad reproduce its simulation): controller input = SI value * scale.
  double position_units_per_m = 100.0;
  double angle_units_per_rad = 1.0;
  // LQR inner loop (Fig. 13): J = integral(q_theta theta^2 + q_x x^2 + r F^2).
  double lqr_q_theta = 2.0;
  double lqr_q_x = 1.0;
  double lqr_r = 0.001;
  // Which states the LQR feeds back: all four (it also regulates x - x_ref,
  // beside the position PID), or only theta and theta' (the LQR takes the
  // angle PID's place alone; the position loop stays the PID's).
  bool lqr_angle_only = false;
  // Fixed RK4 step of the model-in-the-loop runner.
  double integration_step_s = 2e-4;
};

// Across the runs of a sweep: a summary metric (verdict.h's SummaryMetrics,
// named as expectations name metrics) that must strictly grow, or shrink, with
// the swept value in the order the values are listed.
struct SweepTrend {
  std::string name;  // shown in JUnit
  std::string metric;
  bool increasing = true;
  int source_line = 0;
};

// A limit found by the sweep: `{outcome: completed, up_to: [a, b]}` holds when
// the runs have that outcome from the first value on and the last value
// before the first other outcome lies in [a, b] (the values increasing): "the
// largest push it recovers from is between a and b".
struct SweepLimit {
  std::string name;              // shown in JUnit
  std::string outcome;           // OutcomeName's text
  double low = 0.0, high = 0.0;  // in the unit the swept parameter's stored name ends with
  std::string unit;              // SI, for messages
  int source_line = 0;
};

// What a sweep varies: a number where a parameter lives, the text a
// serial_write step's `${value}` stands for (gains a firmware takes over
// UART), the run's seed, or its firmware file.
enum class SweepKind { kNumber, kSerialText, kSeed, kFirmware };

// One value of a sweep. `text` is what the run gets: the serial text
// verbatim, the seed's decimal digits, the firmware file's resolved path (for
// a number, the YAML as written). `number` is set for numbers (in the unit the
// stored name ends with) and for serial text that reads as a plain number:
// only those can have trends and limits. A seed names a noise sequence, not a
// magnitude, so it has none.
struct SweepValue {
  std::string text;
  std::optional<double> number;
};

struct Sweep {
  // The stored name of what varies (scenario_parameters.h's ResolvedParameter::stored),
  // e.g. "model.setpoint_m", "plant.cart_pendulum.pole_mass_kg", "steps[3].disturb.force_n";
  // "steps[3].serial_write", "seed" or "firmware" for the other kinds.
  std::string parameter;
  SweepKind kind = SweepKind::kNumber;
  std::vector<SweepValue> values;
  std::vector<SweepTrend> trends;
  std::vector<SweepLimit> limits;
};

struct Scenario {
  std::filesystem::path source_file;  // the YAML it came from
  std::string name;
  std::string description;

  enum class Controller { kFirmware, kModel } controller = Controller::kFirmware;
  std::filesystem::path firmware;  // absolute, resolved against source_file
  ModelControllerConfig model;

  Wiring wiring;
  std::string plant_preset = "table1";  // "table1", "rig", "fig12_heavy" (plant_config.h)
  // `plant: {file: ...}` (cosim/rig_file.h): its values are in plant_overrides
  // and sensor_overrides below the scenario's own, over plant_preset "table1"
  // for the few a rig file may leave out. Empty without one.
  std::filesystem::path plant_file;
  // Names as cosim/plant_config.h takes them, values in the unit the name
  // ends with: "cart_pendulum.pole_mass_kg", "friction.cart_coulomb_n", ...
  std::map<std::string, double> plant_overrides;
  // "encoder.edge_jitter_s", "sonar.jitter_sigma_s", ...
  std::map<std::string, double> sensor_overrides;
  // The file each of those entries was read from (the rig file or this
  // scenario), by "plant.<name>" / "sensors.<name>": `cosim describe`'s sources.
  std::map<std::string, std::filesystem::path> override_files;
  InitialState initial;
  EepromConfig eeprom;
  CompareConfig compare;  // `compare:`: tolerances against a baseline run

  double duration_s = 10.0;
  std::uint32_t quantum_cycles = 160;
  // `core: fast | reference`: what executes the firmware (execution_core.h);
  // both give the same run, byte for byte.
  ExecutionCore core = ExecutionCore::kFast;
  std::uint64_t seed = 1;
  double wall_clock_limit_s = 600.0;
  double hang_timeout_s = 0.5;  // nothing observable this long: hung (fault_monitor.h)

  RecordingOptions recording;
  std::vector<TimedStep> steps;
  std::vector<Expectation> expectations;
  std::optional<Sweep> sweep;
  std::optional<MonteCarlo> monte_carlo;  // monte_carlo_config.h
};

}  // namespace cosim
