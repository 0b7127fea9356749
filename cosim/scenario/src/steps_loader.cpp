// The `steps:` list: timed actions, Wokwi-style (`at:` absolute, `after:`
// relative to the end of the previous step).
#include <numbers>
#include <regex>

#include "cosim/compare_op.h"
#include "cosim/math_constants.h"
#include "cosim/mega_pins.h"
#include "cosim/scenario_parameters.h"
#include "loader_sections.h"

namespace cosim::detail {
namespace {

const std::vector<std::string_view> kActions = {"hold",       "release", "disturb", "serial_write", "wait_serial",
                                                "wait_until", "set",     "fault",   "pin"};
// What a model-in-the-loop run can do: there is no UART and no sensor to fault.
const std::vector<std::string_view> kModelActions = {"hold", "release", "disturb", "wait_until", "set"};

void CheckRegex(const YamlContext& ctx, const YAML::Node& node, const std::string& pattern, std::string_view field) {
  try {
    std::regex re(pattern, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    ctx.Fail(node, "expected an ECMAScript regular expression for " + Backticked(field) + ", got " +
                       Backticked(pattern) + " (" + e.what() + ")");
  }
}

double ReadTimeout(const MapReader& map) {
  if (!map.Has("timeout")) return 1.0;
  return ReadQuantity(map.ctx(), map.Get("timeout"), map.Field("timeout"), Dimension::kTime, 0.0, kInf, true);
}

StepAction ReadHold(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  return HoldStep{ReadQuantity(ctx, node, field, Dimension::kAngle, -std::numbers::pi, std::numbers::pi, false)};
}

StepAction ReadRelease(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  const bool empty_map = node.IsMap() && node.size() == 0;
  if (!(node.IsNull() || empty_map || (node.IsScalar() && node.Scalar() == "true"))) {
    ctx.Expected(node, "nothing, `true` or `{}` for " + Backticked(field));
  }
  return ReleaseStep{};
}

StepAction ReadDisturb(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  const MapReader map(ctx, node, field, {"force", "duration", "point"});
  DisturbStep d;
  d.force_n = ReadQuantity(ctx, map.Require("force", "a force, e.g. `1 N`"), map.Field("force"), Dimension::kForce);
  d.duration_s = ReadQuantity(ctx, map.Require("duration", "a time, e.g. `1 s`"), map.Field("duration"),
                              Dimension::kTime, 0.0, kInf, true);
  if (map.Has("point")) {
    const std::string p = ReadChoice(ctx, map.Get("point"), map.Field("point"), {"cart", "tip", "com"});
    d.point = *ForcePointNamed(p);  // ReadChoice took one of the names
  }
  return d;
}

StepAction ReadWaitSerial(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  WaitSerialStep w;
  if (node.IsScalar()) {
    w.pattern = node.Scalar();
    CheckRegex(ctx, node, w.pattern, field);
    return w;
  }
  const MapReader map(ctx, node, field, {"pattern", "timeout"});
  const YAML::Node pattern = map.Require("pattern", "a regular expression matched against each line");
  w.pattern = ReadString(ctx, pattern, map.Field("pattern"));
  CheckRegex(ctx, pattern, w.pattern, map.Field("pattern"));
  w.timeout_s = ReadTimeout(map);
  return w;
}

StepAction ReadWaitUntil(const YamlContext& ctx, const YAML::Node& node, const std::string& field,
                         const LoadFacts& facts) {
  std::vector<std::string_view> keys{"signal", "pin", "level", "timeout"};
  keys.insert(keys.end(), kConditionKeys.begin(), kConditionKeys.end());
  const MapReader map(ctx, node, field, keys);
  WaitUntilStep w;
  if (map.Has("pin")) {
    // A pin as an oscilloscope sees it: `pin: 22, level: high`.
    const YAML::Node pin_node = map.Get("pin");
    if (facts.model_controller) {
      ctx.Fail(pin_node, "expected a recorded signal for " + Backticked(map.Field("pin")) +
                             " (a model controller run has no pins), got a pin");
    }
    if (map.Has("signal"))
      ctx.Fail(map.KeyMark("signal"), "expected either `pin` or `signal` in " + map.Where() + ", got both");
    const auto pin = pin_node.IsScalar() ? MegaPinByName(pin_node.Scalar()) : std::nullopt;
    if (!pin) ctx.Expected(pin_node, "an Arduino Mega pin (0-53 or A0-A15) for " + Backticked(map.Field("pin")));
    const std::string level = ReadChoice(ctx, map.Require("level", "high or low"), map.Field("level"), {"high", "low"});
    w.condition.pin = *pin;
    w.condition.value = level == "high" ? 1.0 : 0.0;
  } else {
    w.condition = ReadCondition(map);
  }
  w.timeout_s = ReadTimeout(map);
  return w;
}

StepAction ReadSet(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  const MapReader map(ctx, node, field, {"parameter", "value"});
  const YAML::Node param = map.Require("parameter", "the dotted name of a parameter, e.g. plant.cart_mass");
  const std::string name = ReadString(ctx, param, map.Field("parameter"));
  const auto resolved = ResolveParameter(name);
  if (!resolved)
    ctx.Expected(param, "a parameter name (" + KnownParameterNames(InitialNames::kLeftOut) + ") for " +
                            Backticked(map.Field("parameter")));
  if (resolved->stored.starts_with("initial.")) {
    ctx.Expected(
        param, "a parameter that can change during the run (not initial.*) for " + Backticked(map.Field("parameter")));
  }
  SetStep set;
  set.parameter = resolved->stored;
  set.value = ReadParameterValue(ctx, map.Require("value", "a quantity in the parameter's unit"), map.Field("value"),
                                 resolved->dimension, resolved->min, resolved->max, resolved->min_exclusive,
                                 resolved->integer, resolved->store_scale);
  return set;
}

StepAction ReadFault(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  const MapReader map(ctx, node, field, {"kind", "duration", "channel", "level", "voltage"});
  const std::string kind = ReadChoice(ctx, map.Require("kind", "encoder_stuck, sonar_dropout or supply_sag"),
                                      map.Field("kind"), {"encoder_stuck", "sonar_dropout", "supply_sag"});
  FaultStep f;
  if (map.Has("duration")) {
    f.duration_s = ReadQuantity(ctx, map.Get("duration"), map.Field("duration"), Dimension::kTime, 0.0, kInf, false);
  }
  // Each kind takes only its own fields: a `voltage` on an encoder fault is a mistake.
  auto only = [&](std::initializer_list<std::string_view> own) {
    for (std::string_view k : {"channel", "level", "voltage"}) {
      bool allowed = false;
      for (std::string_view o : own) allowed = allowed || o == k;
      if (map.Has(k) && !allowed) {
        ctx.Fail(map.KeyMark(k), "expected no `" + std::string(k) + "` for a " + kind + " fault, got one");
      }
    }
  };
  if (kind == "encoder_stuck") {
    only({"channel", "level"});
    f.kind = FaultKind::kEncoderChannelStuck;
    f.channel = ReadChoice(ctx, map.Require("channel", "A or B"), map.Field("channel"), {"A", "B"})[0];
    if (map.Has("level"))
      f.stuck_level = ReadChoice(ctx, map.Get("level"), map.Field("level"), {"low", "high"}) == "high";
  } else if (kind == "sonar_dropout") {
    only({});
    f.kind = FaultKind::kSonarDropout;
  } else {
    only({"voltage"});
    f.kind = FaultKind::kMotorSupplySag;
    f.supply_v = ReadQuantity(ctx, map.Require("voltage", "the sagged supply, e.g. `9 V`"), map.Field("voltage"),
                              Dimension::kVoltage, 0.0, 48.0, false);
  }
  return f;
}

// `pin: {pin: 30, level: low, for: 100 ms, bounce: 5 ms}`: a button or switch.
StepAction ReadPin(const YamlContext& ctx, const YAML::Node& node, const std::string& field) {
  const MapReader map(ctx, node, field, {"pin", "level", "for", "bounce"});
  const YAML::Node pin_node = map.Require("pin", "an Arduino Mega pin (0-53 or A0-A15)");
  const auto pin = pin_node.IsScalar() ? MegaPinByName(pin_node.Scalar()) : std::nullopt;
  if (!pin) ctx.Expected(pin_node, "an Arduino Mega pin (0-53 or A0-A15) for " + Backticked(map.Field("pin")));
  if (pin->arduino_pin <= 1) {
    ctx.Expected(pin_node,
                 "a pin other than 0 and 1 (UART0 RX/TX, the serial port) for " + Backticked(map.Field("pin")));
  }
  PinStep p;
  p.pin = *pin;
  p.level = ReadChoice(ctx, map.Require("level", "low or high, the level while pressed"), map.Field("level"),
                       {"low", "high"}) == "high";
  if (map.Has("for")) {
    p.duration_s = ReadQuantity(ctx, map.Get("for"), map.Field("for"), Dimension::kTime, 0.0, kInf, true);
  }
  if (map.Has("bounce")) {
    p.bounce_s = ReadQuantity(ctx, map.Get("bounce"), map.Field("bounce"), Dimension::kTime, 0.0, 0.1, false);
    if (p.duration_s > 0.0 && p.bounce_s >= p.duration_s) {
      ctx.Expected(map.Get("bounce"), "a bounce shorter than the press (`for`) for " + Backticked(map.Field("bounce")));
    }
  }
  return p;
}

}  // namespace

CompareOp ReadCompareOp(const MapReader& map, std::string_view key) {
  if (const std::optional<CompareOp> op = CompareOpFromKey(key)) return *op;
  map.ctx().Fail(map.KeyMark(key), "expected a comparison (below, above, at_most, at_least, abs_below, abs_above) in " +
                                       map.Where() + ", got `" + std::string(key) + "`");
}

std::string ReadOperatorKey(const MapReader& map, bool required) {
  std::string found;
  for (std::string_view key : kConditionKeys) {
    if (!map.Has(key)) continue;
    if (!found.empty()) {
      map.ctx().Fail(map.KeyMark(key), "expected one comparison in " + map.Where() + ", got both `" + found +
                                           "` and `" + std::string(key) + "`");
    }
    found = key;
  }
  if (found.empty() && required) {
    map.ctx().Fail(map.node(), "expected a comparison (below, above, at_most, at_least, abs_below, abs_above) in " +
                                   map.Where() + ", got none");
  }
  return found;
}

Condition ReadCondition(const MapReader& map) {
  const YamlContext& ctx = map.ctx();
  const YAML::Node signal = map.Require("signal", "a recorded signal, e.g. theta");
  const std::string name = ReadString(ctx, signal, map.Field("signal"));
  const SignalSpec* spec = FindSignal(name);
  if (spec == nullptr) {
    std::string names;
    for (const SignalSpec& s : Signals()) names += (names.empty() ? "" : ", ") + std::string(s.yaml_name);
    ctx.Expected(signal, "a signal (" + names + ") for " + Backticked(map.Field("signal")));
  }
  Condition c;
  c.signal = spec->column;
  const std::string op = ReadOperatorKey(map, true);
  c.op = ReadCompareOp(map, op);
  c.value = ReadQuantity(ctx, map.Get(op), map.Field(op), spec->dimension) * spec->column_scale;
  return c;
}

namespace {

// A step's `at` (in time order after `last_at_s`, which it moves on) or `after`.
void ReadStepTime(const YamlContext& ctx, const MapReader& map, const LoadFacts& facts, double& last_at_s,
                  TimedStep& step) {
  if (map.Has("at") && map.Has("after")) {
    ctx.Fail(map.KeyMark("after"), "expected either `at` or `after` in " + map.Where() + ", got both");
  }
  if (map.Has("at")) {
    step.anchor = TimedStep::Anchor::kAt;
    step.time_s = ReadQuantity(ctx, map.Get("at"), map.Field("at"), Dimension::kTime, 0.0, facts.duration_s, false);
    if (step.time_s < last_at_s) {
      ctx.Expected(map.Get("at"), "steps in time order (`at` >= " + FormatSi(last_at_s, Dimension::kTime) +
                                      ", the previous `at`) for " + Backticked(map.Field("at")));
    }
    last_at_s = step.time_s;
  } else {
    step.anchor = TimedStep::Anchor::kAfter;
    if (map.Has("after")) {
      step.time_s =
          ReadQuantity(ctx, map.Get("after"), map.Field("after"), Dimension::kTime, 0.0, facts.duration_s, false);
    }
  }
}

// The one action a step names, which the controller must be able to do.
std::string StepAction(const YamlContext& ctx, const YAML::Node& node, const MapReader& map, const LoadFacts& facts) {
  std::string action;
  for (std::string_view a : kActions) {
    if (!map.Has(a)) continue;
    if (!action.empty()) {
      ctx.Fail(map.KeyMark(a),
               "expected one action in " + map.Where() + ", got both `" + action + "` and `" + std::string(a) + "`");
    }
    action = a;
  }
  if (action.empty()) {
    ctx.Fail(node,
             "expected one action (hold, release, disturb, serial_write, wait_serial, wait_until, set, "
             "fault, pin) in " +
                 map.Where() + ", got none");
  }
  if (facts.model_controller &&
      std::none_of(kModelActions.begin(), kModelActions.end(), [&](std::string_view a) { return a == action; })) {
    ctx.Fail(map.KeyMark(action),
             "expected a step a model controller run can do (hold, release, disturb, "
             "wait_until, set), got `" +
                 action + "` (it needs firmware)");
  }
  return action;
}

}  // namespace

void ReadSteps(const YamlContext& ctx, const YAML::Node& node, const LoadFacts& facts, std::vector<TimedStep>& steps) {
  RequireList(ctx, node, "steps");
  std::vector<std::string_view> keys{"at", "after"};
  keys.insert(keys.end(), kActions.begin(), kActions.end());
  double last_at_s = 0.0;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string path = "steps[" + std::to_string(i) + "]";
    const MapReader map(ctx, node[i], path, keys);
    TimedStep step;
    step.source_line = node[i].Mark().line + 1;
    ReadStepTime(ctx, map, facts, last_at_s, step);
    const std::string action = StepAction(ctx, node[i], map, facts);
    const YAML::Node value = map.Get(action);
    const std::string field = map.Field(action);
    if (action == "hold") step.action = ReadHold(ctx, value, field);
    if (action == "release") step.action = ReadRelease(ctx, value, field);
    if (action == "disturb") step.action = ReadDisturb(ctx, value, field);
    if (action == "serial_write") step.action = SerialWriteStep{ReadString(ctx, value, field)};
    if (action == "wait_serial") step.action = ReadWaitSerial(ctx, value, field);
    if (action == "wait_until") step.action = ReadWaitUntil(ctx, value, field, facts);
    if (action == "set") step.action = ReadSet(ctx, value, field);
    if (action == "fault") step.action = ReadFault(ctx, value, field);
    if (action == "pin") step.action = ReadPin(ctx, value, field);
    steps.push_back(std::move(step));
  }
}

}  // namespace cosim::detail
