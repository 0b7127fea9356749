#include "cosim/scenario_loader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>

#include "cosim/counter_check.h"
#include "cosim/elf_symbols.h"
#include "cosim/firmware_image.h"
#include "cosim/math_constants.h"
#include "cosim/mega_pins.h"
#include "cosim/report_text.h"
#include "cosim/rig_file.h"
#include "cosim/scenario_parameters.h"
#include "cosim/utf8.h"
#include "loader_sections.h"

namespace cosim {

ScenarioError::ScenarioError(const std::string& file, int line, int column, const std::string& detail)
    : InputError(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + detail),
      file_(file),
      line_(line),
      column_(column),
      detail_(detail) {}

namespace {

using detail::Backticked;
using detail::MapReader;
using detail::YamlContext;

// ${NAME} -> variables[NAME] or the environment; the first undefined is an error.
std::string ExpandVariables(const YamlContext& ctx, const YAML::Node& node, const std::string& text,
                            const LoadOptions& options) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t start = text.find("${", i);
    if (start == std::string::npos) {
      out += text.substr(i);
      break;
    }
    const std::size_t end = text.find('}', start);
    if (end == std::string::npos) ctx.Expected(node, "a path with `}` closing each `${`");
    out += text.substr(i, start - i);
    const std::string name = text.substr(start + 2, end - start - 2);
    if (auto it = options.variables.find(name); it != options.variables.end()) {
      out += it->second;
    } else if (const char* env = std::getenv(name.c_str()); env != nullptr) {
      out += env;
    } else {
      ctx.Fail(node, "expected a defined variable in the firmware path, got " + Backticked("${" + name + "}") +
                         " (not set by `cosim run` nor in the environment)");
    }
    i = end + 1;
  }
  return out;
}

// `written` as `firmware:` takes it: ${NAME} expanded, relative to the scenario.
std::filesystem::path ResolveFirmwarePath(const YamlContext& ctx, const YAML::Node& node, const std::string& written,
                                          const std::filesystem::path& source_file, const LoadOptions& options) {
  std::filesystem::path path = ExpandVariables(ctx, node, written, options);
  if (path.is_relative()) path = source_file.parent_path() / path;
  return path.lexically_normal();
}

// A firmware file the scenario names (`field`: "" for `firmware:`, or e.g.
// " for `sweep.values[1]`") must be an ATmega2560 ELF or HEX, found where
// it says; the error names the text written and the file looked for.
void CheckFirmwareAt(const YamlContext& ctx, const YAML::Node& node, const std::string& field,
                     const std::string& written, const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    ctx.Fail(node, "expected an existing firmware file (ELF or HEX) relative to the scenario" + field + ", got " +
                       Backticked(written) + " (no file " + path.string() + ")");
  }
  try {
    CheckFirmwareFile(path, "atmega2560");
  } catch (const std::exception& e) {
    ctx.Fail(node, "expected an ATmega2560 ELF or Intel HEX file" + field + ", got " + Backticked(written) + " (" +
                       e.what() + ")");
  }
}

std::filesystem::path ReadFirmware(const YamlContext& ctx, const YAML::Node& node,
                                   const std::filesystem::path& source_file, const LoadOptions& options) {
  const std::string written = detail::ReadString(ctx, node, "firmware");
  const std::filesystem::path path = ResolveFirmwarePath(ctx, node, written, source_file, options);
  if (!options.firmware_override.empty()) {
    // The command line's file: its problems are its own, not the scenario line's.
    const std::filesystem::path given = options.firmware_override.lexically_normal();
    std::error_code ec;
    if (options.check_firmware_file && !std::filesystem::is_regular_file(given, ec)) {
      throw InputError("--firmware: expected an existing firmware file (ELF or HEX), got `" + given.string() + "`");
    }
    try {
      if (options.check_firmware_file) CheckFirmwareFile(given, "atmega2560");
    } catch (const std::exception& e) {
      throw InputError("--firmware: expected an ATmega2560 ELF or Intel HEX file, got `" + given.string() + "` (" +
                       e.what() + ")");
    }
    return given;
  }
  if (options.check_firmware_file) CheckFirmwareAt(ctx, node, "", written, path);
  return path;
}

constexpr std::string_view kWiringSignals[] = {"encoder_a", "encoder_b",  "motor_ena", "motor_in1",
                                               "motor_in2", "sonar_trig", "sonar_echo"};

std::string JoinedSignals(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : ", ") + std::string(names[i]);
  return out;
}

// Every firmware scenario says where its rig is wired: a firmware with other
// pins must not run silently against the paper's.
// A rig signal's key in `wiring` and where its pin goes.
struct WiringSlot {
  std::string_view key;
  PinRef* pin;
};

// One `wiring` entry: an Arduino Mega pin other than UART0's, or `high` for ENA.
void ReadWiringPin(const YamlContext& ctx, const MapReader& map, const WiringSlot& slot, Wiring& wiring) {
  const YAML::Node value = map.Get(slot.key);
  // The L298N module's ENA jumper: ENA tied to +5 V, speed by PWM on IN1/IN2.
  if (slot.pin == &wiring.motor_ena && value.IsScalar() && value.Scalar() == "high") {
    wiring.ena_jumpered = true;
    return;
  }
  const auto pin = value.IsScalar() ? MegaPinByName(value.Scalar()) : std::nullopt;
  if (!pin) {
    ctx.Expected(value, std::string("an Arduino Mega pin (0-53 or A0-A15)") +
                            (slot.pin == &wiring.motor_ena ? " or `high` (the ENA jumper)" : "") + " for " +
                            Backticked(map.Field(slot.key)));
  }
  if (pin->arduino_pin <= 1) {
    ctx.Expected(value,
                 "a pin other than 0 and 1 (UART0 RX/TX, the serial port) for " + Backticked(map.Field(slot.key)));
  }
  *slot.pin = *pin;
}

// Two signals on one pin cannot both be driven/observed.
void CheckPinsDistinct(const YamlContext& ctx, const MapReader& map, const YAML::Node& node,
                       const std::vector<WiringSlot>& slots, const Wiring& wiring) {
  for (std::size_t i = 0; i < slots.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const bool jumper =
          wiring.ena_jumpered && (slots[i].pin == &wiring.motor_ena || slots[j].pin == &wiring.motor_ena);
      if (jumper || slots[i].pin->arduino_pin != slots[j].pin->arduino_pin) continue;
      const std::string_view key = map.Has(slots[i].key) ? slots[i].key : slots[j].key;
      const std::string_view other = key == slots[i].key ? slots[j].key : slots[i].key;
      const YAML::Node at = map.Has(key) ? map.Get(key) : node;
      ctx.Fail(at, "expected a pin no other signal uses for " + Backticked(map.Field(key)) + ", got pin " +
                       std::to_string(slots[i].pin->arduino_pin) + " (also " + std::string(other) + ")");
    }
  }
}

void ReadWiring(const YamlContext& ctx, const YAML::Node& node, Wiring& wiring) {
  if (node.IsScalar() && (node.Scalar() == "default" || node.Scalar() == "none")) {
    wiring = Wiring{};
    wiring.rig_attached = node.Scalar() == "default";
    return;
  }
  if (!node.IsMap()) {
    ctx.Expected(node, "a map naming the pin of every rig signal (" +
                           JoinedSignals({std::begin(kWiringSignals), std::end(kWiringSignals)}) +
                           "), `default` (the paper firmware's pins) or `none` (no rig parts) for `wiring`");
  }
  const MapReader map(
      ctx, node, "wiring",
      {"encoder_a", "encoder_b", "motor_ena", "motor_in1", "motor_in2", "sonar_trig", "sonar_echo", "ena_connected"});
  const std::vector<WiringSlot> slots = {{"encoder_a", &wiring.encoder_a},  {"encoder_b", &wiring.encoder_b},
                                         {"motor_ena", &wiring.motor_ena},  {"motor_in1", &wiring.motor_in1},
                                         {"motor_in2", &wiring.motor_in2},  {"sonar_trig", &wiring.sonar_trig},
                                         {"sonar_echo", &wiring.sonar_echo}};
  for (const WiringSlot& slot : slots) {
    if (!map.Has(slot.key)) continue;
    ReadWiringPin(ctx, map, slot, wiring);
  }
  if (map.Has("ena_connected"))
    wiring.ena_connected = detail::ReadBool(ctx, map.Get("ena_connected"), "wiring.ena_connected");
  if (wiring.ena_jumpered && map.Has("ena_connected")) {
    ctx.Fail(map.Get("ena_connected"), "expected no `ena_connected` with `motor_ena: high` (the jumper ties ENA high)");
  }
  std::vector<std::string_view> missing;
  for (std::string_view signal : kWiringSignals) {
    if (!map.Has(signal)) missing.push_back(signal);
  }
  if (!missing.empty()) {
    ctx.Fail(node, "expected every rig signal in `wiring`, missing " + JoinedSignals(missing) +
                       " (name each pin, `motor_ena: high` for the ENA jumper; or `wiring: default` for the paper "
                       "firmware's pins)");
  }
  CheckPinsDistinct(ctx, map, node, slots, wiring);
}

// A `pin` step presses an input no rig part uses: a wired signal is driven
// or read by the rig already.
void CheckPinStepsUnwired(const YamlContext& ctx, const YAML::Node& steps, const Scenario& s) {
  const Wiring& w = s.wiring;
  if (!w.rig_attached) return;  // `wiring: none`: every pin is the scenario's
  const std::pair<const char*, const PinRef*> wired[] = {{"encoder_a", &w.encoder_a},  {"encoder_b", &w.encoder_b},
                                                         {"motor_ena", &w.motor_ena},  {"motor_in1", &w.motor_in1},
                                                         {"motor_in2", &w.motor_in2},  {"sonar_trig", &w.sonar_trig},
                                                         {"sonar_echo", &w.sonar_echo}};
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    const auto* press = std::get_if<PinStep>(&s.steps[i].action);
    if (press == nullptr) continue;
    for (const auto& [name, pin] : wired) {
      if (pin->arduino_pin != press->pin.arduino_pin) continue;
      if (pin == &w.motor_ena && w.ena_jumpered) continue;
      ctx.Fail(steps[i]["pin"]["pin"], "expected a pin no rig signal uses for `steps[" + std::to_string(i) +
                                           "].pin.pin`, got pin " + std::to_string(press->pin.arduino_pin) +
                                           " (wiring." + name + ")");
    }
  }
}

// Entries of `values` -> `out`, each noted as read from `file`.
void Merge(const std::map<std::string, double>& values, std::string_view source_prefix,
           const std::filesystem::path& file, std::map<std::string, double>& out, Scenario& s) {
  for (const auto& [name, value] : values) {
    out[name] = value;
    s.override_files[std::string(source_prefix) + name] = file;
  }
}

RigFile ReadRigFileField(const YamlContext& ctx, const YAML::Node& node, const std::filesystem::path& scenario_file) {
  const std::string written = detail::ReadString(ctx, node, "plant.file");
  std::filesystem::path path = written;
  if (path.is_relative()) path = scenario_file.parent_path() / path;
  path = path.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    ctx.Fail(node, "expected an existing rig file relative to the scenario for `plant.file`, got " +
                       Backticked(written) + " (no file " + path.string() + ")");
  }
  return LoadRigFile(path);  // its own errors name its own lines
}

void ReadPlant(const YamlContext& ctx, const YAML::Node& node, const std::filesystem::path& file, Scenario& s) {
  std::vector<std::string_view> keys{"preset", "file"};
  for (const ParameterSpec& p : PlantParameters()) keys.push_back(p.yaml_name);
  const MapReader map(ctx, node, "plant", keys);
  if (map.Has("preset") && map.Has("file")) {
    ctx.Fail(map.KeyMark("file"), "expected one of `plant.preset` and `plant.file`, got both");
  }
  if (map.Has("preset")) {
    s.plant_preset = detail::ReadChoice(ctx, map.Get("preset"), "plant.preset", {"table1", "rig", "fig12_heavy"});
  }
  if (map.Has("file")) {
    const RigFile rig = ReadRigFileField(ctx, map.Get("file"), file);
    s.plant_file = rig.path;
    Merge(rig.plant, "plant.", rig.path, s.plant_overrides, s);
    Merge(rig.sensors, "sensors.", rig.path, s.sensor_overrides, s);
  }
  std::map<std::string, double> own;
  detail::ReadParameters(ctx, map, PlantParameters(), "", own);
  Merge(own, "plant.", file, s.plant_overrides, s);
  const auto min = s.plant_overrides.find("track.min_cart_pos_m");
  const auto max = s.plant_overrides.find("track.max_cart_pos_m");
  if (min != s.plant_overrides.end() && max != s.plant_overrides.end() && !(min->second < max->second)) {
    ctx.Expected(map.Has("track_max") ? map.Get("track_max") : map.Get("track_min"),
                 "a `plant.track_max` beyond `plant.track_min` (" + FormatSi(min->second, Dimension::kLength) + ")");
  }
}

void ReadSensors(const YamlContext& ctx, const YAML::Node& node, const std::filesystem::path& file, Scenario& s) {
  const MapReader map(ctx, node, "sensors", {"encoder", "sonar", "hand"});
  struct Section {
    std::string_view key;
    std::span<const ParameterSpec> table;
  };
  for (const Section& section : {Section{"encoder", EncoderParameters()}, Section{"sonar", SonarParameters()},
                                 Section{"hand", HandParameters()}}) {
    if (!map.Has(section.key)) continue;
    std::vector<std::string_view> keys;
    for (const ParameterSpec& p : section.table) keys.push_back(p.yaml_name);
    const MapReader sub(ctx, map.Get(section.key), map.Field(section.key), keys);
    std::map<std::string, double> own;
    detail::ReadParameters(ctx, sub, section.table, "", own);
    Merge(own, "sensors.", file, s.sensor_overrides, s);
  }
}

void ReadInitial(const YamlContext& ctx, const YAML::Node& node, InitialState& initial) {
  const MapReader map(ctx, node, "initial", {"cart_position", "cart_velocity", "theta", "theta_rate"});
  if (map.Has("cart_position")) {
    initial.cart_position_m =
        detail::ReadQuantity(ctx, map.Get("cart_position"), "initial.cart_position", Dimension::kLength);
  }
  if (map.Has("cart_velocity")) {
    initial.cart_velocity_m_per_s =
        detail::ReadQuantity(ctx, map.Get("cart_velocity"), "initial.cart_velocity", Dimension::kVelocity);
  }
  if (map.Has("theta")) {
    initial.theta_rad = detail::ReadQuantity(ctx, map.Get("theta"), "initial.theta", Dimension::kAngle,
                                             -std::numbers::pi, std::numbers::pi, false);
  }
  if (map.Has("theta_rate")) {
    initial.theta_rate_rad_per_s =
        detail::ReadQuantity(ctx, map.Get("theta_rate"), "initial.theta_rate", Dimension::kAngularVelocity);
  }
}

// `model.gains`: every gain in its range, each derivative with its filter.
void ReadModelGains(const YamlContext& ctx, const MapReader& map, ModelControllerConfig& model) {
  const YAML::Node gains = map.Require("gains", "the PID gains, e.g. {kp_angle: 204.26, ...}");
  const MapReader g(ctx, gains, "model.gains",
                    {"kp_angle", "ki_angle", "kd_angle", "n_angle", "kp_pos", "ki_pos", "kd_pos", "n_pos"});
  for (const std::string& key : g.keys()) {
    const auto spec = ResolveParameter("model.gains." + key);
    model.gains[key] = detail::ReadQuantity(ctx, g.Get(key), g.Field(key), Dimension::kDimensionless, spec->min,
                                            spec->max, spec->min_exclusive);
  }
  // Simulink's PID block with a filter: D N s / (s + N); a derivative gain
  // without its filter coefficient would be an ideal (unrealisable) derivative.
  for (const char* loop : {"angle", "pos"}) {
    const std::string kd = std::string("kd_") + loop;
    const std::string n = std::string("n_") + loop;
    if (model.gains.count(kd) != 0 && model.gains[kd] != 0.0 && model.gains.count(n) == 0) {
      ctx.Fail(g.KeyMark(kd), "expected " + Backticked("model.gains." + n) +
                                  " (the derivative filter coefficient, > 0) with " + Backticked("model.gains." + kd) +
                                  ", got none");
    }
  }
}

// `model.lqr`: the LQR weights and which states it feeds back.
void ReadModelLqr(const YamlContext& ctx, const YAML::Node& node, ModelControllerConfig& model) {
  const MapReader lqr(ctx, node, "model.lqr", {"q_theta", "q_x", "r", "feedback"});
  if (lqr.Has("feedback")) {
    model.lqr_angle_only = detail::ReadChoice(ctx, lqr.Get("feedback"), "model.lqr.feedback",
                                              {"all_states", "angle_only"}) == "angle_only";
  }
  if (lqr.Has("q_theta")) {
    model.lqr_q_theta =
        detail::ReadQuantity(ctx, lqr.Get("q_theta"), "model.lqr.q_theta", Dimension::kDimensionless, 0.0, kInf, false);
  }
  if (lqr.Has("q_x")) {
    model.lqr_q_x =
        detail::ReadQuantity(ctx, lqr.Get("q_x"), "model.lqr.q_x", Dimension::kDimensionless, 0.0, kInf, false);
  }
  if (lqr.Has("r")) {
    model.lqr_r = detail::ReadQuantity(ctx, lqr.Get("r"), "model.lqr.r", Dimension::kDimensionless, 0.0, kInf, true);
  }
}

void ReadModel(const YamlContext& ctx, const YAML::Node& node, ModelControllerConfig& model) {
  const MapReader map(ctx, node, "model",
                      {"layout", "inner", "gains", "force_limit", "sample_time", "setpoint", "position_unit",
                       "angle_unit", "lqr", "integration_step"});
  if (map.Has("layout"))
    model.layout = detail::ReadChoice(ctx, map.Get("layout"), "model.layout", {"parallel", "series"});
  if (map.Has("inner")) model.inner = detail::ReadChoice(ctx, map.Get("inner"), "model.inner", {"pid", "lqr"});
  ReadModelGains(ctx, map, model);
  if (map.Has("force_limit")) {
    model.force_limit_n =
        detail::ReadQuantity(ctx, map.Get("force_limit"), "model.force_limit", Dimension::kForce, 0.0, kInf, true);
  }
  if (map.Has("sample_time")) {
    model.sample_time_s =
        detail::ReadQuantity(ctx, map.Get("sample_time"), "model.sample_time", Dimension::kTime, 0.0, 1.0, false);
  }
  if (map.Has("setpoint")) {
    model.setpoint_m = detail::ReadQuantity(ctx, map.Get("setpoint"), "model.setpoint", Dimension::kLength);
  }
  if (map.Has("position_unit")) {
    const std::string unit =
        detail::ReadChoice(ctx, map.Get("position_unit"), "model.position_unit", {"m", "cm", "mm"});
    model.position_units_per_m = unit == "m" ? 1.0 : unit == "cm" ? 100.0 : 1000.0;
  }
  if (map.Has("angle_unit")) {
    const std::string unit = detail::ReadChoice(ctx, map.Get("angle_unit"), "model.angle_unit", {"rad", "deg"});
    model.angle_units_per_rad = unit == "rad" ? 1.0 : kRadToDeg;
  }
  if (map.Has("lqr")) {
    if (model.inner != "lqr") {
      ctx.Fail(map.KeyMark("lqr"),
               "expected `model.inner: lqr` with an `lqr` section, got `model.inner: " + model.inner + "`");
    }
    ReadModelLqr(ctx, map.Get("lqr"), model);
  }
  if (map.Has("integration_step")) {
    model.integration_step_s = detail::ReadQuantity(ctx, map.Get("integration_step"), "model.integration_step",
                                                    Dimension::kTime, 0.0, 1e-2, true);
  }
  if (model.sample_time_s > 0.0 && model.sample_time_s < model.integration_step_s) {
    ctx.Expected(map.Get("sample_time"), "a `model.sample_time` of at least the integration step (" +
                                             FormatSi(model.integration_step_s, Dimension::kTime) + ") or 0 s");
  }
}

// A whole number, with its sign: "-1200", "+1".
std::int64_t ReadSignedWhole(const YamlContext& ctx, const YAML::Node& node, const std::string& field,
                             const std::string& expected) {
  if (node.IsScalar()) {
    std::string text = node.Scalar();
    if (!text.empty() && text[0] == '+') text.erase(0, 1);
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (!text.empty() && error == std::errc() && end == text.data() + text.size()) return value;
  }
  ctx.Expected(node, expected + " for `" + field + "`");
}

// encoder_counter: {symbol: ticks, scale: x1, sign: -1, offset: 0, bytes: 2}
// (encoder_counter_symbol: X is {symbol: X}); what is left out is fitted.
void ReadEncoderCounter(const YamlContext& ctx, const YAML::Node& node, RecordingOptions& rec) {
  const MapReader map(ctx, node, "recording.encoder_counter", {"symbol", "scale", "sign", "offset", "bytes"});
  rec.encoder_counter_symbol =
      detail::ReadString(ctx, map.Require("symbol", "the firmware's counter variable, e.g. encoder_count"),
                         "recording.encoder_counter.symbol");
  EncoderCounterConvention& c = rec.encoder_counter;
  if (map.Has("scale")) {
    const std::string scale =
        detail::ReadChoice(ctx, map.Get("scale"), "recording.encoder_counter.scale", {"x1", "x2", "x4", "1", "2", "4"});
    c.scale = scale.back() - '0';
  }
  if (map.Has("sign")) {
    const std::int64_t sign =
        ReadSignedWhole(ctx, map.Get("sign"), "recording.encoder_counter.sign", "+1 or -1 (-1: mirrored)");
    if (sign != 1 && sign != -1)
      ctx.Expected(map.Get("sign"), "+1 or -1 (-1: mirrored) for `recording.encoder_counter.sign`");
    c.sign = int(sign);
  }
  if (map.Has("offset")) {
    c.offset = ReadSignedWhole(ctx, map.Get("offset"), "recording.encoder_counter.offset",
                               "the counter's value at power-on, a whole number");
  }
  if (map.Has("bytes")) {
    const std::uint64_t bytes = detail::ReadUnsigned(ctx, map.Get("bytes"), "recording.encoder_counter.bytes");
    if (bytes != 1 && bytes != 2 && bytes != 4 && bytes != 8) {
      ctx.Expected(map.Get("bytes"), "1, 2, 4 or 8 for `recording.encoder_counter.bytes`");
    }
    c.bytes = int(bytes);
  }
}

void ReadRecording(const YamlContext& ctx, const YAML::Node& node, RecordingOptions& rec) {
  const MapReader map(ctx, node, "recording",
                      {"sample_period", "csv", "vcd", "serial_log", "plot", "animation", "firmware_symbols",
                       "encoder_counter_symbol", "encoder_counter"});
  if (map.Has("sample_period")) {
    const YAML::Node period = map.Get("sample_period");
    rec.sample_period_s =
        detail::ReadQuantity(ctx, period, "recording.sample_period", Dimension::kTime, 0.0, 10.0, true);
    // Samples are taken on the cycle clock: a period between cycles would be
    // rounded, and the rows' times would not be the ones asked for.
    const double cycles = rec.sample_period_s * kMegaCpuHz;
    if (std::abs(cycles - std::round(cycles)) > 1e-6 * cycles || std::round(cycles) < 1.0) {
      ctx.Expected(period, "a whole number of 62.5 ns CPU cycles for `recording.sample_period`");
    }
  }
  if (map.Has("csv")) rec.csv = detail::ReadBool(ctx, map.Get("csv"), "recording.csv");
  if (map.Has("vcd")) rec.vcd = detail::ReadBool(ctx, map.Get("vcd"), "recording.vcd");
  if (map.Has("serial_log")) rec.serial_log = detail::ReadBool(ctx, map.Get("serial_log"), "recording.serial_log");
  if (map.Has("plot")) rec.plot = detail::ReadBool(ctx, map.Get("plot"), "recording.plot");
  if (map.Has("animation")) rec.animation = detail::ReadBool(ctx, map.Get("animation"), "recording.animation");
  if (map.Has("firmware_symbols")) {
    const YAML::Node list = map.Get("firmware_symbols");
    detail::RequireList(ctx, list, "recording.firmware_symbols");
    for (std::size_t i = 0; i < list.size(); ++i) {
      rec.firmware_symbols.push_back(
          detail::ReadString(ctx, list[i], "recording.firmware_symbols[" + std::to_string(i) + "]"));
    }
  }
  if (map.Has("encoder_counter_symbol") && map.Has("encoder_counter")) {
    ctx.Fail(
        map.KeyMark("encoder_counter"),
        "expected one of `recording.encoder_counter_symbol` (its shorthand) and `recording.encoder_counter`, got both");
  }
  if (map.Has("encoder_counter_symbol")) {
    rec.encoder_counter_symbol =
        detail::ReadString(ctx, map.Get("encoder_counter_symbol"), "recording.encoder_counter_symbol");
  }
  if (map.Has("encoder_counter")) ReadEncoderCounter(ctx, map.Get("encoder_counter"), rec);
}

// Every named SRAM variable must exist in the ELF, or its column would be noise.
void CheckSymbols(const YamlContext& ctx, const MapReader& top, const Scenario& s) {
  if (s.controller != Scenario::Controller::kFirmware || s.firmware.extension() != ".elf") return;
  const bool needs_counter = std::any_of(s.expectations.begin(), s.expectations.end(), [](const Expectation& e) {
    return e.kind == Expectation::Kind::kNoEncoderLoss;
  });
  if (s.recording.firmware_symbols.empty() && !needs_counter) return;
  ElfSymbols symbols;
  try {
    symbols = ElfSymbols::Read(s.firmware);
  } catch (const std::runtime_error& e) {
    ctx.Fail(top.Get("firmware"), e.what());
  }
  const YAML::Node rec = top.Get("recording");
  for (std::size_t i = 0; i < s.recording.firmware_symbols.size(); ++i) {
    const auto sym = symbols.Find(s.recording.firmware_symbols[i]);
    if (!sym || sym->is_function) {
      ctx.Expected(rec["firmware_symbols"][i], "a variable of the firmware " + s.firmware.filename().string() +
                                                   " for `recording.firmware_symbols[" + std::to_string(i) + "]`");
    }
  }
  if (needs_counter) {
    const std::string& spec = s.recording.encoder_counter_symbol;
    const YAML::Node at =
        rec.IsDefined() && rec.IsMap() && rec["encoder_counter_symbol"].IsDefined() ? rec["encoder_counter_symbol"]
        : rec.IsDefined() && rec.IsMap() && rec["encoder_counter"].IsDefined()      ? rec["encoder_counter"]
                                                                                    : top.node();
    EncoderCounterVariable counter;
    try {
      counter = ResolveEncoderCounter(symbols, spec, s.recording.encoder_counter);
    } catch (const std::exception& e) {  // an ambiguous plain name, a bad type
      ctx.Fail(at, e.what());
    }
    if (!counter.unusable.empty()) ctx.Fail(at, counter.unusable + " (for no_encoder_loss)");
    if (!counter.variable) {
      ctx.Fail(at, "expected the firmware's encoder counter variable `" + spec + "` in " +
                       s.firmware.filename().string() +
                       " (for no_encoder_loss; name it with recording.encoder_counter), got no such variable");
    }
  }
}

// sweep.expect: [{metric: max_cart_travel, trend: increasing, name: ...}]
void ReadSweepTrend(const YamlContext& ctx, const MapReader& map, int source_line, Sweep& sweep) {
  SweepTrend t;
  t.source_line = source_line;
  const YAML::Node m = map.Require("metric", "a metric, e.g. max_cart_travel");
  t.metric = detail::ReadString(ctx, m, map.Field("metric"));
  if (FindMetric(t.metric) == nullptr) {
    std::string known;
    for (const MetricSpec& spec : Metrics()) known += (known.empty() ? "" : ", ") + std::string(spec.name);
    ctx.Expected(m, "a metric (" + known + ") for " + Backticked(map.Field("metric")));
  }
  t.increasing = detail::ReadChoice(ctx, map.Require("trend", "increasing or decreasing"), map.Field("trend"),
                                    {"increasing", "decreasing"}) == "increasing";
  t.name = map.Has("name") ? detail::ReadString(ctx, map.Get("name"), map.Field("name"))
                           : t.metric + (t.increasing ? " increases" : " decreases") + " with the swept value";
  sweep.trends.push_back(std::move(t));
}

// sweep.expect: [{outcome: completed, up_to: [40 mN, 60 mN], name: ...}]
void ReadSweepLimit(const YamlContext& ctx, const MapReader& map, int source_line, const ResolvedParameter& swept,
                    Sweep& sweep) {
  SweepLimit l;
  l.source_line = source_line;
  l.outcome = detail::ReadChoice(ctx, map.Get("outcome"), map.Field("outcome"), detail::OutcomeNames());
  const YAML::Node range = map.Require("up_to", "a range [low, high] of the swept parameter");
  if (!range.IsSequence() || range.size() != 2) {
    ctx.Expected(range, "a range [low, high] of the swept parameter for " + Backticked(map.Field("up_to")));
  }
  const auto bound = [&](std::size_t i) {
    return detail::ReadParameterValue(ctx, range[i], map.Field("up_to") + "[" + std::to_string(i) + "]",
                                      swept.dimension, -kInf, kInf, false, swept.integer, swept.store_scale);
  };
  l.low = bound(0);
  l.high = bound(1);
  if (!(l.low <= l.high))
    ctx.Fail(range, "expected low <= high in " + Backticked(map.Field("up_to")) + ", got " + range[0].Scalar() + " > " +
                        range[1].Scalar());
  for (std::size_t i = 1; i < sweep.values.size(); ++i) {
    if (!(*sweep.values[i].number > *sweep.values[i - 1].number)) {
      ctx.Fail(map.node(), "expected `sweep.values` in increasing order for a limit (" + Backticked("up_to") +
                               "), got `sweep.values[" + std::to_string(i) + "]` not above the one before");
    }
  }
  l.unit = SiUnit(swept.dimension);
  l.name = map.Has("name")
               ? detail::ReadString(ctx, map.Get("name"), map.Field("name"))
               : "outcome " + l.outcome + " up to a value in [" + range[0].Scalar() + ", " + range[1].Scalar() + "]";
  sweep.limits.push_back(std::move(l));
}

void ReadSweepExpectations(const YamlContext& ctx, const YAML::Node& node, const ResolvedParameter& swept,
                           Sweep& sweep) {
  detail::RequireList(ctx, node, "sweep.expect");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string path = "sweep.expect[" + std::to_string(i) + "]";
    const MapReader map(ctx, node[i], path, {"name", "metric", "trend", "outcome", "up_to"});
    const int line = node[i].Mark().line + 1;
    if (map.Has("outcome")) {
      ReadSweepLimit(ctx, map, line, swept, sweep);
      names.push_back(sweep.limits.back().name);
    } else {
      ReadSweepTrend(ctx, map, line, sweep);
      names.push_back(sweep.trends.back().name);
    }
    if (std::count(names.begin(), names.end(), names.back()) > 1) {
      ctx.Fail(map.Has("name") ? map.Get("name") : node[i],
               "expected a name no other sweep expectation has (JUnit shows each once), got a second " +
                   Backticked(names.back()));
    }
  }
}

// A swept step parameter names a disturb step of the scenario.
void CheckSweptStep(const YamlContext& ctx, const YAML::Node& param, const std::string& stored,
                    const std::vector<TimedStep>& steps) {
  const auto step = ParseStepParameter(stored);
  if (!step) return;
  if (step->step_index >= steps.size()) {
    ctx.Fail(param, "expected a step index below " + std::to_string(steps.size()) + " (the scenario's steps) in " +
                        Backticked("sweep.parameter") + ", got " + param.Scalar());
  }
  if (!std::holds_alternative<DisturbStep>(steps[step->step_index].action)) {
    ctx.Fail(param, "expected `steps[" + std::to_string(step->step_index) + "]` to be a disturb step for " +
                        Backticked("sweep.parameter") + ", got another action");
  }
}

// sweep.values: a list of at least two.
YAML::Node RequireSweepValues(const YamlContext& ctx, const MapReader& map, const char* example) {
  const YAML::Node values = map.Require("values", example);
  detail::RequireList(ctx, values, "sweep.values");
  if (values.size() < 2)
    ctx.Fail(values, "expected at least 2 values for `sweep.values`, got " + std::to_string(values.size()));
  return values;
}

std::string ValueField(std::size_t i) { return "sweep.values[" + std::to_string(i) + "]"; }

void ReadNumberValues(const YamlContext& ctx, const YAML::Node& values, const ResolvedParameter& r, Sweep& sweep) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double number = detail::ReadParameterValue(ctx, values[i], ValueField(i), r.dimension, r.min, r.max,
                                                     r.min_exclusive, r.integer, r.store_scale);
    sweep.values.push_back(SweepValue{values[i].Scalar(), number});
  }
}

// Whole numbers, as `seed:` takes them; the text is the seed's digits.
void ReadSeedValues(const YamlContext& ctx, const YAML::Node& values, Sweep& sweep) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    sweep.values.push_back(SweepValue{std::to_string(detail::ReadUnsigned(ctx, values[i], ValueField(i))), {}});
  }
}

// Files found as `firmware:` finds its file; the text is the resolved path.
void ReadFirmwareValues(const YamlContext& ctx, const YAML::Node& values, const std::filesystem::path& file,
                        const LoadOptions& options, Sweep& sweep) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string written = detail::ReadString(ctx, values[i], ValueField(i));
    const std::filesystem::path path = ResolveFirmwarePath(ctx, values[i], written, file, options);
    if (options.check_firmware_file)
      CheckFirmwareAt(ctx, values[i], " for " + Backticked(ValueField(i)), written, path);
    sweep.values.push_back(SweepValue{path.string(), {}});
  }
}

// The text as written, verbatim; a plain number also counts as one, so that
// a gain sent over serial can have trends and limits.
void ReadSerialValues(const YamlContext& ctx, const YAML::Node& values, Sweep& sweep) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!values[i].IsScalar()) ctx.Expected(values[i], "a text for " + Backticked(ValueField(i)));
    const std::string& text = values[i].Scalar();
    double number = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
    const bool plain = !text.empty() && ec == std::errc{} && end == text.data() + text.size() && std::isfinite(number);
    sweep.values.push_back(SweepValue{text, plain ? std::optional<double>(number) : std::nullopt});
  }
}

// steps[K].serial_write names a serial_write step with a `${value}` to fill.
void CheckSweptSerialStep(const YamlContext& ctx, const YAML::Node& param, std::size_t index,
                          const std::vector<TimedStep>& steps) {
  const std::string step = "steps[" + std::to_string(index) + "]";
  if (index >= steps.size()) {
    ctx.Fail(param, "expected a step index below " + std::to_string(steps.size()) + " (the scenario's steps) in " +
                        Backticked("sweep.parameter") + ", got " + param.Scalar());
  }
  const auto* serial = std::get_if<SerialWriteStep>(&steps[index].action);
  if (serial == nullptr) {
    ctx.Fail(param, "expected " + Backticked(step) + " to be a serial_write step for " + Backticked("sweep.parameter") +
                        ", got another action");
  }
  if (serial->text.find(kSweptValuePlaceholder) == std::string::npos) {
    ctx.Fail(param, "expected a `${value}` in " + Backticked(step + ".serial_write") + " for the sweep to fill, got " +
                        JsonString(serial->text));
  }
}

// Trends and limits order the runs by their values: every value must be a number.
void RequireNumberValues(const YamlContext& ctx, const YAML::Node& expect, const YAML::Node& values,
                         const Sweep& sweep) {
  for (std::size_t i = 0; i < sweep.values.size(); ++i) {
    if (sweep.values[i].number) continue;
    ctx.Fail(expect, "expected numeric `sweep.values` for the sweep's trends and limits (`expect`), got " +
                         Backticked(ValueField(i)) + " " + Backticked(values[i].Scalar()) +
                         (sweep.kind == SweepKind::kSeed ? " (a seed is no magnitude)" : ""));
  }
}

void ReadSweep(const YamlContext& ctx, const YAML::Node& node, const Scenario& s, const LoadOptions& options,
               Sweep& sweep) {
  const MapReader map(ctx, node, "sweep", {"parameter", "values", "expect"});
  const YAML::Node param = map.Require("parameter", "the dotted name of what to vary, e.g. model.setpoint");
  const std::string name = detail::ReadString(ctx, param, "sweep.parameter");
  sweep.kind = SweepKindOf(name);
  // What trends and limits read their bounds as: serial text's numbers are plain.
  std::optional<ResolvedParameter> resolved = ResolvedParameter{name, Dimension::kDimensionless, -kInf, kInf, false};
  YAML::Node values;
  switch (sweep.kind) {
    case SweepKind::kNumber:
      resolved = ResolveSweepParameter(name);
      if (!resolved) {
        ctx.Expected(param, "a parameter name (" + KnownSweepParameterNames() + ", " + std::string(kSweptTextNames) +
                                ") for `sweep.parameter`");
      }
      sweep.parameter = resolved->stored;
      CheckSweptStep(ctx, param, sweep.parameter, s.steps);
      values = RequireSweepValues(ctx, map, "a list of values, e.g. [10 cm, 20 cm]");
      ReadNumberValues(ctx, values, *resolved, sweep);
      break;
    case SweepKind::kSerialText: {
      const std::size_t index = *ParseSerialStepParameter(name);
      sweep.parameter = "steps[" + std::to_string(index) + "].serial_write";
      CheckSweptSerialStep(ctx, param, index, s.steps);
      values = RequireSweepValues(ctx, map, "a list of texts, e.g. [20, 25, \"30.5\"]");
      ReadSerialValues(ctx, values, sweep);
      break;
    }
    case SweepKind::kSeed:
      sweep.parameter = name;
      values = RequireSweepValues(ctx, map, "a list of seeds, e.g. [1, 2, 3]");
      ReadSeedValues(ctx, values, sweep);
      break;
    case SweepKind::kFirmware:
      sweep.parameter = name;
      if (s.controller == Scenario::Controller::kModel) {
        ctx.Fail(param,
                 "expected a firmware scenario for `sweep.parameter: firmware`, got `controller: model` "
                 "(it runs no firmware)");
      }
      if (!options.firmware_override.empty()) {
        throw InputError(
            "--firmware: expected none with `sweep: {parameter: firmware}` (the sweep names each "
            "run's file), got `" +
            options.firmware_override.string() + "`");
      }
      values = RequireSweepValues(ctx, map, "a list of firmware files, e.g. [a.elf, b.hex]");
      ReadFirmwareValues(ctx, values, s.source_file, options, sweep);
      break;
  }
  if (!map.Has("expect")) return;
  RequireNumberValues(ctx, map.Get("expect"), values, sweep);
  ReadSweepExpectations(ctx, map.Get("expect"), *resolved, sweep);
}

// A `${value}` in a serial_write step is a sweep's to fill: elsewhere the
// firmware would get those eight characters as they are. (The step's text is
// quoted as JSON quotes it, so that its newline keeps the message one line.)
void CheckSerialPlaceholders(const YamlContext& ctx, const YAML::Node& steps, const Scenario& s) {
  const bool serial_sweep = s.sweep && s.sweep->kind == SweepKind::kSerialText;
  const auto swept = serial_sweep ? ParseSerialStepParameter(s.sweep->parameter) : std::nullopt;
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    const auto* serial = std::get_if<SerialWriteStep>(&s.steps[i].action);
    if (serial == nullptr || serial->text.find(kSweptValuePlaceholder) == std::string::npos || swept == i) continue;
    const std::string field = "steps[" + std::to_string(i) + "].serial_write";
    ctx.Fail(steps[i]["serial_write"], "expected no `${value}` in " + Backticked(field) +
                                           " (only a sweep fills it in: `sweep: {parameter: \"" + field +
                                           "\", values: [...]}`), got " + JsonString(serial->text));
  }
}

// The firmware a sweep names has the symbols the recording and the encoder
// check read, as `firmware:` must.
void CheckSweptFirmwareSymbols(const YamlContext& ctx, const MapReader& top, const Scenario& s) {
  if (!s.sweep || s.sweep->kind != SweepKind::kFirmware) return;
  for (const SweepValue& value : s.sweep->values) {
    Scenario run = s;
    run.firmware = value.text;
    CheckSymbols(ctx, top, run);
  }
}

// `controller` with its `firmware` or `model`, and the `wiring` a firmware needs.
void ReadControllerAndWiring(const YamlContext& ctx, const MapReader& top, const YAML::Node& root,
                             const std::filesystem::path& file, const LoadOptions& options, detail::LoadFacts& facts,
                             Scenario& s) {
  const std::string controller =
      top.Has("controller") ? detail::ReadChoice(ctx, top.Get("controller"), "controller", {"firmware", "model"})
                            : std::string("firmware");
  if (controller == "model") {
    s.controller = Scenario::Controller::kModel;
    facts.model_controller = true;
    if (top.Has("firmware")) {
      ctx.Fail(top.KeyMark("firmware"), "expected no `firmware` with `controller: model`, got one");
    }
    ReadModel(ctx, top.Require("model", "the model controller's layout and gains"), s.model);
  } else {
    s.controller = Scenario::Controller::kFirmware;
    if (top.Has("model")) {
      ctx.Fail(top.KeyMark("model"), "expected `controller: model` with a `model` section, got `controller: firmware`");
    }
    s.firmware =
        ReadFirmware(ctx, top.Require("firmware", "the ELF or HEX file, relative to this file"), file, options);
  }

  if (s.controller == Scenario::Controller::kModel) {
    if (top.Has("wiring"))
      ctx.Fail(top.KeyMark("wiring"), "expected no `wiring` with `controller: model` (it has no pins), got one");
  } else if (top.Has("wiring")) {
    ReadWiring(ctx, top.Get("wiring"), s.wiring);
  } else {
    ctx.Fail(root,
             "expected a `wiring` section naming the pin of every rig signal (" +
                 JoinedSignals({std::begin(kWiringSignals), std::end(kWiringSignals)}) +
                 "), or `wiring: default` (the paper firmware's pins) or `wiring: none` (no rig parts), got none");
  }
}

// `quantum`, `seed`, `wall_clock_limit`, `hang_timeout` and `core`.
void ReadTiming(const YamlContext& ctx, const MapReader& top, Scenario& s) {
  if (top.Has("core")) {
    const std::string core = detail::ReadChoice(ctx, top.Get("core"), "core", {"fast", "reference"});
    s.core = *ParseExecutionCore(core);
  }
  if (top.Has("quantum")) {
    const YAML::Node q = top.Get("quantum");
    const double quantum_s = detail::ReadQuantity(ctx, q, "quantum", Dimension::kTime);
    const double cycles = quantum_s * kMegaCpuHz;
    const double whole = std::round(cycles);
    if (!(whole >= 1.0 && whole <= 160000.0) || std::abs(cycles - whole) > 1e-6 * whole) {
      ctx.Expected(q, "a whole number of 62.5 ns CPU cycles from 62.5 ns to 10 ms for `quantum`");
    }
    s.quantum_cycles = static_cast<std::uint32_t>(whole);
  }
  if (top.Has("seed")) s.seed = detail::ReadUnsigned(ctx, top.Get("seed"), "seed");
  if (top.Has("wall_clock_limit")) {
    s.wall_clock_limit_s =
        detail::ReadQuantity(ctx, top.Get("wall_clock_limit"), "wall_clock_limit", Dimension::kTime, 0.0, kInf, true);
  }
  if (top.Has("hang_timeout")) {
    s.hang_timeout_s =
        detail::ReadQuantity(ctx, top.Get("hang_timeout"), "hang_timeout", Dimension::kTime, 0.0, kInf, true);
  }
}

// An encoder fault needs an encoder attached.
void CheckFaultsHaveTheirParts(const YamlContext& ctx, const MapReader& top, const Scenario& s) {
  if (!s.wiring.rig_attached) {
    const YAML::Node nodes = top.Get("steps");
    for (std::size_t i = 0; i < s.steps.size() && i < nodes.size(); ++i) {
      const auto* fault = std::get_if<FaultStep>(&s.steps[i].action);
      if (fault == nullptr || fault->kind != FaultKind::kEncoderChannelStuck) continue;
      ctx.Fail(nodes[i], "expected no encoder fault with `wiring: none` (no encoder is attached), got one");
    }
  }
}

// `sweep` or `monte_carlo`: many runs of the scenario.
void ReadSweepOrMonteCarlo(const YamlContext& ctx, const MapReader& top, const LoadOptions& options, Scenario& s) {
  if (top.Has("sweep")) {
    s.sweep.emplace();
    ReadSweep(ctx, top.Get("sweep"), s, options, *s.sweep);
    // The runs of a sweep run side by side: one file cannot keep them all.
    if (!s.eeprom.keep_file.empty()) {
      ctx.Fail(top.Get("eeprom")["keep"],
               "expected no `eeprom.keep` in a scenario with `sweep` (its runs would "
               "write one file at once), got one");
    }
  }
  if (top.Has("monte_carlo")) {
    if (s.sweep) ctx.Fail(top.KeyMark("monte_carlo"), "expected `sweep` or `monte_carlo`, got both");
    s.monte_carlo.emplace();
    detail::ReadMonteCarlo(ctx, top.Get("monte_carlo"), s.steps, *s.monte_carlo);
    if (!s.eeprom.keep_file.empty()) {  // as for a sweep: one file cannot keep every run
      ctx.Fail(top.Get("eeprom")["keep"], "expected no `eeprom.keep` in a scenario with `monte_carlo`, got one");
    }
  }
}

Scenario ReadScenario(const YAML::Node& root, const std::filesystem::path& file, const LoadOptions& options) {
  const YamlContext ctx(file.string());
  if (!root.IsDefined() || root.IsNull()) {
    ctx.Fail(YAML::Mark(), "expected a map of scenario fields (name, duration, ...), got an empty file");
  }
  if (!root.IsMap()) ctx.Expected(root, "a map of scenario fields (name, duration, ...)");
  const MapReader top(
      ctx, root, "",
      {"name",      "description", "controller", "firmware", "model",   "wiring",           "plant",        "sensors",
       "initial",   "eeprom",      "duration",   "quantum",  "seed",    "wall_clock_limit", "hang_timeout", "core",
       "recording", "steps",       "expect",     "sweep",    "compare", "monte_carlo"});
  Scenario s;
  s.source_file = file;
  s.name = detail::ReadString(ctx, top.Require("name", "a short name for reports"), "name");
  if (top.Has("description")) s.description = detail::ReadString(ctx, top.Get("description"), "description");

  detail::LoadFacts facts;
  facts.duration_s = detail::ReadQuantity(ctx, top.Require("duration", "a time, e.g. `10 s`"), "duration",
                                          Dimension::kTime, 0.0, kMaxDuration_s, true);
  s.duration_s = facts.duration_s;

  ReadControllerAndWiring(ctx, top, root, file, options, facts, s);
  if (top.Has("plant")) ReadPlant(ctx, top.Get("plant"), file, s);
  if (top.Has("sensors")) ReadSensors(ctx, top.Get("sensors"), file, s);
  if (top.Has("initial")) ReadInitial(ctx, top.Get("initial"), s.initial);
  if (top.Has("eeprom")) {
    if (s.controller == Scenario::Controller::kModel) {
      ctx.Fail(top.KeyMark("eeprom"), "expected no `eeprom` with `controller: model` (there is no MCU), got one");
    }
    detail::ReadEeprom(ctx, top.Get("eeprom"), file, s.firmware, options.check_firmware_file, s.eeprom);
  }

  ReadTiming(ctx, top, s);
  if (top.Has("recording")) ReadRecording(ctx, top.Get("recording"), s.recording);
  if (top.Has("compare")) detail::ReadCompare(ctx, top.Get("compare"), s, s.compare);
  if (top.Has("steps")) {
    detail::ReadSteps(ctx, top.Get("steps"), facts, s.steps);
    CheckPinStepsUnwired(ctx, top.Get("steps"), s);
  }
  CheckFaultsHaveTheirParts(ctx, top, s);
  if (top.Has("expect")) detail::ReadExpectations(ctx, top.Get("expect"), facts, s.expectations);
  ReadSweepOrMonteCarlo(ctx, top, options, s);
  CheckSerialPlaceholders(ctx, top.Get("steps"), s);
  if (options.check_firmware_file) {
    CheckSymbols(ctx, top, s);
    CheckSweptFirmwareSymbols(ctx, top, s);
  }
  return s;
}

// JSON and JUnit reports must be UTF-8, and the names in them come from here.
void RequireUtf8(const std::string& text, const std::filesystem::path& file) {
  const auto bad = FirstInvalidUtf8(text);
  if (!bad) return;
  const std::size_t line_start = text.rfind('\n', *bad);  // text[*bad] is no '\n'
  const std::size_t column = line_start == std::string::npos ? *bad + 1 : *bad - line_start;
  const int line = 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(*bad), '\n'));
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[*bad]));
  throw ScenarioError(file.string(), line, int(column), std::string("expected UTF-8 text, got the byte ") + byte);
}

ScenarioError TooLarge(const std::filesystem::path& file, const std::string& size) {
  return ScenarioError(
      file.string(), 1, 1,
      "expected a scenario file of at most " + std::to_string(kMaxScenarioBytes) + " bytes, got " + size);
}

YAML::Node Parse(const std::string& text, const std::filesystem::path& file) {
  // UTF-8 only: yaml-cpp would also take UTF-16/32, but its conversion is
  // not checked, and scenario files are UTF-8 text.
  RequireUtf8(text, file);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file.string(), e.mark.line + 1, e.mark.column + 1, "expected valid YAML, got " + e.msg);
  }
}

}  // namespace

Scenario LoadScenarioFromString(const std::string& yaml_text, const std::filesystem::path& file,
                                const LoadOptions& options) {
  if (yaml_text.size() > kMaxScenarioBytes) throw TooLarge(file, std::to_string(yaml_text.size()) + " bytes");
  return ReadScenario(Parse(yaml_text, file), file, options);
}

namespace detail {

std::string ReadCappedFile(const std::filesystem::path& file, std::string_view what) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw ScenarioError(file.string(), 1, 1, "expected a readable " + std::string(what) + ", got none at this path");
  // Read at most one byte past the cap: a FIFO or /dev/zero has no size to ask.
  std::string text(kMaxScenarioBytes + 1, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(std::size_t(in.gcount()));
  if (text.size() > kMaxScenarioBytes) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    throw TooLarge(file, ec ? std::string("more") : std::to_string(size) + " bytes");
  }
  return text;
}

YAML::Node ParseYamlFile(const std::filesystem::path& file, std::string_view what) {
  return Parse(ReadCappedFile(file, what), file);
}

}  // namespace detail

Scenario LoadScenario(const std::filesystem::path& file, const LoadOptions& options) {
  return LoadScenarioFromString(detail::ReadCappedFile(file, "scenario file"), file, options);
}

}  // namespace cosim
