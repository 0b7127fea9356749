// The loader: a good file fills Scenario in SI; every class of bad input is
// one ScenarioError "file:line:column: expected ..., got ..." (exact text).
#include "cosim/scenario_loader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <numbers>
#include <variant>

#include "cosim/scenario_parameters.h"
#include "fixture_path.h"
#include "scenario_dir_test.h"
#include "scenario_text.h"

namespace cosim {
namespace {

namespace fs = std::filesystem;

using LoaderTest = test::ScenarioDirTest;

constexpr const char* kLoaderHead = "name: t\nfirmware: fw/hello.elf\nduration: 10 s\n";

TEST_F(LoaderTest, MinimalFirmwareScenarioTakesDefaults) {
  const Scenario s = Load(kLoaderHead);
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.controller, Scenario::Controller::kFirmware);
  EXPECT_EQ(s.firmware, (dir_ / "fw" / "hello.elf").lexically_normal());
  EXPECT_DOUBLE_EQ(s.duration_s, 10.0);
  EXPECT_EQ(s.quantum_cycles, 160u);
  EXPECT_EQ(s.wiring.encoder_a.arduino_pin, 2);
  EXPECT_DOUBLE_EQ(s.initial.theta_rad, std::numbers::pi);
}

TEST_F(LoaderTest, FullScenarioInSi) {
  const Scenario s = Load(std::string(kLoaderHead) + R"(
description: everything at once
quantum: 5 us
seed: 42
wiring: {encoder_a: 18, encoder_b: 19, motor_ena: 44, motor_in1: 22, motor_in2: 23, sonar_echo: A0, sonar_trig: A15}
plant: {preset: fig12_heavy, cart_viscous_friction: 0.5 N s/m, track_max: 80 cm}
sensors: {sonar: {temperature: 25 degC, jitter: 20 us}, encoder: {ppr: 600}}
initial: {theta: 3 deg, cart_position: 7 cm}
recording: {sample_period: 2 ms, vcd: true, encoder_counter_symbol: timer0_millis}
steps:
  - at: 0 s
    hold: 3 deg
  - at: 2.0 s
    release:
  - after: 500 ms
    disturb: {force: 1 N, duration: 1 s, point: tip}
  - serial_write: "s 10\n"
  - wait_serial: {pattern: "^OK", timeout: 2 s}
  - wait_until: {signal: theta, abs_below: 1 deg, timeout: 3 s}
  - set: {parameter: plant.cart_mass, value: 600 g}
  - fault: {kind: supply_sag, voltage: 9 V, duration: 100 ms}
expect:
  - {signal: theta, abs_below: 12 deg, during: [2 s, 10 s]}
  - {name: overshoot, metric: overshoot, below: 10 %, reference: 10 cm}
  - {serial_seen: "BAL"}
  - {no_encoder_loss: true}
  - {outcome: completed}
)");
  EXPECT_EQ(s.quantum_cycles, 80u);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.wiring.encoder_a.port, 'D');
  EXPECT_EQ(s.wiring.encoder_a.bit, 3);
  EXPECT_EQ(s.wiring.motor_ena.port, 'L');
  EXPECT_EQ(s.wiring.motor_ena.bit, 5);
  EXPECT_EQ(s.wiring.sonar_echo.port, 'F');
  EXPECT_EQ(s.wiring.sonar_echo.bit, 0);
  EXPECT_EQ(s.wiring.sonar_trig.port, 'K');
  EXPECT_EQ(s.wiring.sonar_trig.bit, 7);
  EXPECT_EQ(s.plant_preset, "fig12_heavy");
  EXPECT_DOUBLE_EQ(s.plant_overrides.at("friction.cart_viscous_n_s_per_m"), 0.5);
  EXPECT_DOUBLE_EQ(s.plant_overrides.at("track.max_cart_pos_m"), 0.8);
  EXPECT_DOUBLE_EQ(s.sensor_overrides.at("sonar.air_temperature_c"), 25.0);
  EXPECT_DOUBLE_EQ(s.sensor_overrides.at("sonar.jitter_sigma_s"), 20e-6);
  EXPECT_DOUBLE_EQ(s.initial.cart_position_m, 0.07);
  EXPECT_DOUBLE_EQ(s.recording.sample_period_s, 2e-3);
  ASSERT_EQ(s.steps.size(), 8u);
  EXPECT_NEAR(std::get<HoldStep>(s.steps[0].action).angle_rad, 3.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(s.steps[1].anchor, TimedStep::Anchor::kAt);
  EXPECT_DOUBLE_EQ(s.steps[1].time_s, 2.0);
  EXPECT_EQ(s.steps[2].anchor, TimedStep::Anchor::kAfter);
  EXPECT_DOUBLE_EQ(s.steps[2].time_s, 0.5);
  EXPECT_EQ(std::get<DisturbStep>(s.steps[2].action).point, ForcePoint::kPendulumTip);
  EXPECT_EQ(std::get<SerialWriteStep>(s.steps[3].action).text, "s 10\n");
  EXPECT_DOUBLE_EQ(std::get<WaitSerialStep>(s.steps[4].action).timeout_s, 2.0);
  const auto& until = std::get<WaitUntilStep>(s.steps[5].action);
  EXPECT_EQ(until.condition.signal, "theta_deg");
  EXPECT_DOUBLE_EQ(until.condition.value, 1.0);
  EXPECT_EQ(until.condition.op, CompareOp::kAbsBelow);
  EXPECT_EQ(std::get<SetStep>(s.steps[6].action).parameter, "plant.cart_pendulum.cart_mass_kg");
  EXPECT_DOUBLE_EQ(std::get<SetStep>(s.steps[6].action).value, 0.6);
  EXPECT_DOUBLE_EQ(std::get<FaultStep>(s.steps[7].action).supply_v, 9.0);
  ASSERT_EQ(s.expectations.size(), 5u);
  EXPECT_EQ(s.expectations[0].name, "theta abs_below 12 deg during [2 s, 10 s]");
  EXPECT_DOUBLE_EQ(*s.expectations[0].to_s, 10.0);
  EXPECT_EQ(s.expectations[1].kind, Expectation::Kind::kMetric);
  EXPECT_DOUBLE_EQ(s.expectations[1].condition.value, 10.0);
  EXPECT_DOUBLE_EQ(*s.expectations[1].reference_m, 0.1);
}

TEST_F(LoaderTest, ModelControllerScenario) {
  const Scenario s = Load(R"(name: m
controller: model
duration: 20 s
model:
  layout: series
  inner: lqr
  gains: {kp_angle: 204.26, kd_angle: 3.70, n_angle: 75.30, kp_pos: -0.03, kd_pos: -0.24, n_pos: 9.48}
  setpoint: 10 cm
  position_unit: m
  lqr: {q_theta: 2, q_x: 1, r: 0.001}
sweep: {parameter: model.setpoint, values: [10 cm, 20 cm, 25 cm, 30 cm]}
)");
  EXPECT_EQ(s.controller, Scenario::Controller::kModel);
  EXPECT_EQ(s.model.layout, "series");
  EXPECT_DOUBLE_EQ(s.model.gains.at("kp_pos"), -0.03);
  EXPECT_DOUBLE_EQ(s.model.setpoint_m, 0.1);
  EXPECT_DOUBLE_EQ(s.model.position_units_per_m, 1.0);
  ASSERT_TRUE(s.sweep);
  EXPECT_EQ(s.sweep->parameter, "model.setpoint_m");
  EXPECT_DOUBLE_EQ(*s.sweep->values[3].number, 0.3);
  EXPECT_EQ(s.sweep->values[3].text, "30 cm");
}

// --- one test per class of bad input, exact messages ---------------------

TEST_F(LoaderTest, InvalidYaml) {
  EXPECT_EQ(ErrorOf("name: t\nduration: [1 s\n"),
            "s.yaml:3:1: expected valid YAML, got end of sequence flow not found");
}

TEST_F(LoaderTest, UnknownKey) {
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "plant:\n  preset: table1\n  pole_mas: 1 kg\n"),
            "s.yaml:6:3: expected one of the keys preset, file, cart_mass, pole_mass, pole_length, pivot_to_com, "
            "pole_inertia, gravity, cart_viscous_friction, cart_coulomb_friction, pivot_viscous_friction, "
            "pivot_coulomb_friction, cart_coulomb_speed, pivot_coulomb_rate, track_min, track_max, "
            "track_restitution, track_rest_speed, supply_voltage, bridge_drop_knee, bridge_drop_knee_current, "
            "bridge_drop_resistance, bridge_diode_forward, pulley_radius, gear_ratio, gear_efficiency, "
            "motor_resistance, motor_inductance, motor_torque_constant, motor_viscous_friction, rotor_inertia, "
            "ideal_force_limit, sonar_position, cart_face_offset, hand_frequency, hand_damping in `plant`, "
            "got `pole_mas`");
}

TEST_F(LoaderTest, UnknownTopLevelKey) {
  EXPECT_EQ(
      ErrorOf("name: t\nduraton: 1 s\n"),
      "s.yaml:2:1: expected one of the keys name, description, controller, firmware, model, wiring, plant, "
      "sensors, initial, eeprom, duration, quantum, seed, wall_clock_limit, hang_timeout, core, recording, steps, "
      "expect, sweep, compare, monte_carlo in the scenario, got `duraton`");
}

TEST_F(LoaderTest, DuplicateKey) {
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "duration: 2 s\n"),
            "s.yaml:4:1: expected each key once in the scenario, got a second `duration`");
}

TEST_F(LoaderTest, WrongType) {
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "plant: [table1]\n"),
            "s.yaml:4:8: expected a map for `plant`, got a list");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps: {at: 1 s}\n"),
            "s.yaml:4:8: expected a list for `steps`, got a map");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "seed: -3\n"),
            "s.yaml:4:7: expected a whole number from 0 to 18446744073709551615 for `seed`, got `-3`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "recording: {vcd: yes}\n"),
            "s.yaml:4:18: expected true or false for `recording.vcd`, got `yes`");
}

// recording.animation: what `cosim run --animate` does, off unless asked for.
TEST_F(LoaderTest, RecordingAnimation) {
  EXPECT_FALSE(Load(kLoaderHead).recording.animation);
  EXPECT_TRUE(Load(std::string(kLoaderHead) + "recording: {animation: true}\n").recording.animation);
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "recording: {animation: 25 fps}\n"),
            "s.yaml:4:24: expected true or false for `recording.animation`, got `25 fps`");
}

TEST_F(LoaderTest, MissingField) {
  EXPECT_EQ(ErrorOf("name: t\nfirmware: fw/hello.elf\n"),
            "s.yaml:1:1: expected `duration` (a time, e.g. `10 s`) in the scenario, got none");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - at: 1 s\n    disturb: {force: 1 N}\n"),
            "s.yaml:6:14: expected `duration` (a time, e.g. `1 s`) in `steps[0].disturb`, got none");
}

TEST_F(LoaderTest, BadUnit) {
  EXPECT_EQ(ErrorOf("name: t\nfirmware: fw/hello.elf\nduration: 10 cm\n"),
            "s.yaml:3:11: expected a time (s, ms, us, ns, min) for `duration`, got a length `10 cm`");
  EXPECT_EQ(ErrorOf("name: t\nfirmware: fw/hello.elf\nduration: 10\n"),
            "s.yaml:3:11: expected a time (s, ms, us, ns, min) with its unit for `duration`, got the bare number `10`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "initial: {theta: 3 degrees}\n"),
            "s.yaml:4:18: expected an angle (rad, mrad, deg, rev) for `initial.theta`, got unknown unit `degrees` in "
            "`3 degrees`");
}

TEST_F(LoaderTest, ImpossibleValue) {
  EXPECT_EQ(ErrorOf("name: t\nfirmware: fw/hello.elf\nduration: -1 s\n"),
            "s.yaml:3:11: expected a time in (0, 86400] s for `duration`, got `-1 s`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "sensors: {encoder: {ppr: 600.5}}\n"),
            "s.yaml:4:26: expected a whole number for `sensors.encoder.ppr`, got `600.5`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "plant: {pole_mass: -0.6 kg}\n"),
            "s.yaml:4:20: expected a mass > 0 kg for `plant.pole_mass`, got `-0.6 kg`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "quantum: 1.03 us\n"),
            "s.yaml:4:10: expected a whole number of 62.5 ns CPU cycles from 62.5 ns to 10 ms for `quantum`, got "
            "`1.03 us`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "recording: {sample_period: 1.00001 ms}\n"),
            "s.yaml:4:28: expected a whole number of 62.5 ns CPU cycles for `recording.sample_period`, got "
            "`1.00001 ms`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - at: 11 s\n    release:\n"),
            "s.yaml:5:9: expected a time in [0, 10] s for `steps[0].at`, got `11 s`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "plant: {track_min: 10 cm, track_max: 5 cm}\n"),
            "s.yaml:4:38: expected a `plant.track_max` beyond `plant.track_min` (0.1 m), got `5 cm`");
}

TEST_F(LoaderTest, FirmwareMissingRelativeToTheYaml) {
  const std::string missing = (dir_ / "fw" / "nope.elf").string();
  EXPECT_EQ(ErrorOf("name: t\nfirmware: fw/nope.elf\nduration: 1 s\n"),
            "s.yaml:2:11: expected an existing firmware file (ELF or HEX) relative to the scenario, got "
            "`fw/nope.elf` (no file " +
                missing + ")");
}

TEST_F(LoaderTest, FirmwareForAnotherMcu) {
  fs::copy_file(test::FixtureElf("hello").parent_path() / "fixture_hello_atmega328p.elf", dir_ / "fw" / "uno.elf");
  const std::string message = ErrorOf("name: t\nfirmware: fw/uno.elf\nduration: 1 s\n");
  EXPECT_EQ(message.rfind("s.yaml:2:11: expected an ATmega2560 ELF or Intel HEX file, got `fw/uno.elf` (", 0), 0u)
      << message;
}

TEST_F(LoaderTest, FirmwarePathVariables) {
  LoadOptions options;
  options.variables["FW"] = (dir_ / "fw").string();
  const Scenario s = LoadScenario(Write("name: t\nfirmware: ${FW}/hello.elf\nduration: 1 s\n"), options);
  EXPECT_EQ(s.firmware, (dir_ / "fw" / "hello.elf").lexically_normal());
  EXPECT_EQ(ErrorOf("name: t\nfirmware: ${NO_SUCH_COSIM_VARIABLE}/hello.elf\nduration: 1 s\n"),
            "s.yaml:2:11: expected a defined variable in the firmware path, got `${NO_SUCH_COSIM_VARIABLE}` (not set "
            "by `cosim run` nor in the environment)");
}

TEST_F(LoaderTest, BadPins) {
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "wiring: {encoder_a: 54}\n"),
            "s.yaml:4:21: expected an Arduino Mega pin (0-53 or A0-A15) for `wiring.encoder_a`, got `54`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "wiring: {sonar_echo: A16}\n"),
            "s.yaml:4:22: expected an Arduino Mega pin (0-53 or A0-A15) for `wiring.sonar_echo`, got `A16`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "wiring: {motor_in1: 1}\n"),
            "s.yaml:4:21: expected a pin other than 0 and 1 (UART0 RX/TX, the serial port) for `wiring.motor_in1`, "
            "got `1`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) +
                    "wiring: {encoder_a: 2, encoder_b: 3, motor_ena: 5, motor_in1: 22, motor_in2: 23, sonar_trig: 3, "
                    "sonar_echo: 25}\n"),
            "s.yaml:4:94: expected a pin no other signal uses for `wiring.sonar_trig`, got pin 3 (also encoder_b)");
}

TEST_F(LoaderTest, BadSteps) {
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - at: 1 s\n"),
            "s.yaml:5:5: expected one action (hold, release, disturb, serial_write, wait_serial, wait_until, set, "
            "fault, pin) in `steps[0]`, got none");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - {at: 1 s, hold: 3 deg, release: }\n"),
            "s.yaml:5:28: expected one action in `steps[0]`, got both `hold` and `release`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - {at: 2 s, release: }\n  - {at: 1 s, hold: 0 deg}\n"),
            "s.yaml:6:10: expected steps in time order (`at` >= 2 s, the previous `at`) for `steps[1].at`, got `1 s`");
  // The tail is the C++ library's own regex message.
  const std::string regex_error = ErrorOf(std::string(kLoaderHead) + "steps:\n  - wait_serial: \"(\"\n");
  EXPECT_EQ(regex_error.rfind("s.yaml:5:18: expected an ECMAScript regular expression for `steps[0].wait_serial`, "
                              "got `(` (",
                              0),
            0u)
      << regex_error;
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - set: {parameter: plant.colour, value: 1}\n"),
            "s.yaml:5:22: expected a parameter name (plant.cart_mass, plant.pole_mass, plant.pole_length, "
            "plant.pivot_to_com, plant.pole_inertia, plant.gravity, plant.cart_viscous_friction, "
            "plant.cart_coulomb_friction, plant.pivot_viscous_friction, plant.pivot_coulomb_friction, "
            "plant.cart_coulomb_speed, plant.pivot_coulomb_rate, plant.track_min, plant.track_max, "
            "plant.track_restitution, plant.track_rest_speed, plant.supply_voltage, plant.bridge_drop_knee, "
            "plant.bridge_drop_knee_current, plant.bridge_drop_resistance, plant.bridge_diode_forward, "
            "plant.pulley_radius, plant.gear_ratio, plant.gear_efficiency, plant.motor_resistance, "
            "plant.motor_inductance, plant.motor_torque_constant, plant.motor_viscous_friction, "
            "plant.rotor_inertia, plant.ideal_force_limit, plant.sonar_position, plant.cart_face_offset, "
            "plant.hand_frequency, plant.hand_damping, sensors.encoder.ppr, "
            "sensors.encoder.jitter, sensors.encoder.phase_error, sensors.encoder.power_on_count, "
            "sensors.sonar.temperature, sensors.sonar.jitter, "
            "sensors.sonar.outlier_probability, sensors.sonar.dropout_probability, sensors.sonar.echo_cycle, "
            "sensors.sonar.lockout, sensors.hand.max_rate, "
            "model.setpoint, "
            "model.force_limit, model.gains.<kp|ki|kd|n>_<angle|pos>) for `steps[0].set.parameter`, "
            "got `plant.colour`");  // no initial.*: a step cannot set them
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - fault: {kind: sonar_dropout, voltage: 9 V}\n"),
            "s.yaml:5:34: expected no `voltage` for a sonar_dropout fault, got one");
}

TEST_F(LoaderTest, BadExpectations) {
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "expect:\n  - {metric: wobble, below: 1}\n"),
            "s.yaml:5:14: expected a metric (overshoot, undershoot, rise_time, settling_time, steady_state_error, "
            "peak_angle, peak_force, max_cart_travel, time_to_fall, control_effort, saturation_time) for "
            "`expect[0].metric`, got `wobble`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "expect:\n  - {metric: overshoot, below: 10 cm}\n"),
            "s.yaml:5:32: expected a percentage (%) for `expect[0].below`, got a length `10 cm`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "expect:\n  - {signal: theta}\n"),
            "s.yaml:5:5: expected a comparison (below, above, at_most, at_least, abs_below, abs_above) in "
            "`expect[0]`, got none");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "expect:\n  - {signal: theta, below: 1 deg, during: [5 s, 2 s]}\n"),
            "s.yaml:5:49: expected a window end at or after its start (5 s) for `expect[0].during[1]`, got `2 s`");
  EXPECT_EQ(
      ErrorOf(std::string(kLoaderHead) + "expect:\n  - {name: a, outcome: completed}\n  - {name: a, outcome: fell}\n"),
      "s.yaml:6:12: expected a name no other expectation has (JUnit shows each once), got a second `a`");
}

TEST_F(LoaderTest, ModelRunsRejectFirmwareOnlyThings) {
  const std::string head = "name: m\ncontroller: model\nduration: 5 s\nmodel: {gains: {kp_angle: 1}}\n";
  EXPECT_EQ(ErrorOf(head + "steps:\n  - serial_write: x\n"),
            "s.yaml:6:5: expected a step a model controller run can do (hold, release, disturb, wait_until, set), "
            "got `serial_write` (it needs firmware)");
  EXPECT_EQ(ErrorOf(head + "expect:\n  - no_encoder_loss: true\n"),
            "s.yaml:6:5: expected a check a model controller run can make, got `no_encoder_loss` (it needs firmware)");
  EXPECT_EQ(ErrorOf(head + "firmware: fw/hello.elf\n"),
            "s.yaml:5:1: expected no `firmware` with `controller: model`, got one");
  EXPECT_EQ(ErrorOf("name: m\ncontroller: model\nduration: 5 s\nmodel: {gains: {kd_angle: 3.7}}\n"),
            "s.yaml:4:17: expected `model.gains.n_angle` (the derivative filter coefficient, > 0) with "
            "`model.gains.kd_angle`, got none");
}

TEST_F(LoaderTest, EndStopExpectation) {
  const Scenario s = Load(std::string(kLoaderHead) +
                          "expect:\n  - {max_end_stop_hits: 0}\n"
                          "  - {name: few late, max_end_stop_hits: 3, from: 2 s}\n");
  ASSERT_EQ(s.expectations.size(), 2u);
  EXPECT_EQ(s.expectations[0].kind, Expectation::Kind::kEndStopHits);
  EXPECT_EQ(s.expectations[0].max_end_stop_hits, 0u);
  EXPECT_EQ(s.expectations[0].name, "at most 0 end-stop hits");
  EXPECT_EQ(s.expectations[1].max_end_stop_hits, 3u);
  EXPECT_EQ(s.expectations[1].from_s, 2.0);
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "expect:\n  - {max_end_stop_hits: -1}\n"),
            "s.yaml:5:25: expected a whole number from 0 to 18446744073709551615 for `expect[0].max_end_stop_hits`, "
            "got `-1`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "expect:\n  - {max_end_stop_hits: 2, below: 1}\n"),
            "s.yaml:5:28: expected no comparison for a `max_end_stop_hits` check, got `below`");
  // A model run counts crossings of the track ends (mil_runner.h): allowed there too.
  const Scenario m = Load(
      "name: m\ncontroller: model\nduration: 5 s\nmodel: {gains: {kp_angle: 1}}\n"
      "expect:\n  - {max_end_stop_hits: 0}\n");
  EXPECT_EQ(m.expectations.at(0).kind, Expectation::Kind::kEndStopHits);
}

TEST_F(LoaderTest, SonarEchoCycleAndLockout) {
  const Scenario s = Load(std::string(kLoaderHead) + "sensors: {sonar: {echo_cycle: 50 ms, lockout: 30 ms}}\n");
  EXPECT_DOUBLE_EQ(s.sensor_overrides.at("sonar.min_cycle_s"), 50e-3);
  EXPECT_DOUBLE_EQ(s.sensor_overrides.at("sonar.lockout_s"), 30e-3);
  EXPECT_EQ(
      ErrorOf(std::string(kLoaderHead) + "sensors: {sonar: {echo_cycle: 2 s}}\n").rfind("s.yaml:4:31: expected", 0),
      0u);
}

TEST_F(LoaderTest, HandRateIsASensorParameter) {
  const Scenario s = Load(std::string(kLoaderHead) +
                          "sensors: {hand: {max_rate: 90 deg/s}}\n"
                          "steps:\n  - set: {parameter: sensors.hand.max_rate, value: 1 rad/s}\n");
  EXPECT_DOUBLE_EQ(s.sensor_overrides.at("hand.max_rate_rad_per_s"), std::numbers::pi / 2);
  EXPECT_EQ(std::get<SetStep>(s.steps[0].action).parameter, "sensors.hand.max_rate_rad_per_s");
  EXPECT_EQ(
      ErrorOf(std::string(kLoaderHead) + "sensors: {hand: {max_rate: 0 deg/s}}\n").rfind("s.yaml:4:28: expected", 0),
      0u);
}

TEST_F(LoaderTest, WaitUntilAPinLevel) {
  const Scenario s = Load(std::string(kLoaderHead) +
                          "steps:\n  - wait_until: {pin: 22, level: high, timeout: 2 s}\n"
                          "  - wait_until: {pin: A0, level: low}\n");
  ASSERT_EQ(s.steps.size(), 2u);
  const auto& high = std::get<WaitUntilStep>(s.steps[0].action);
  ASSERT_TRUE(high.condition.pin);
  EXPECT_EQ(high.condition.pin->port, 'A');
  EXPECT_EQ(high.condition.pin->bit, 0);
  EXPECT_EQ(high.condition.value, 1.0);
  EXPECT_DOUBLE_EQ(high.timeout_s, 2.0);
  const auto& low = std::get<WaitUntilStep>(s.steps[1].action);
  ASSERT_TRUE(low.condition.pin);
  EXPECT_EQ(low.condition.pin->port, 'F');
  EXPECT_EQ(low.condition.value, 0.0);

  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - wait_until: {pin: 99, level: high}\n"),
            "s.yaml:5:23: expected an Arduino Mega pin (0-53 or A0-A15) for `steps[0].wait_until.pin`, got `99`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - wait_until: {pin: 22, level: up}\n"),
            "s.yaml:5:34: expected one of high, low for `steps[0].wait_until.level`, got `up`");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "steps:\n  - wait_until: {pin: 22}\n"),
            "s.yaml:5:17: expected `level` (high or low) in `steps[0].wait_until`, got none");
  const std::string model = "name: m\ncontroller: model\nduration: 5 s\nmodel: {gains: {kp_angle: 1}}\n";
  EXPECT_EQ(ErrorOf(model + "steps:\n  - wait_until: {pin: 22, level: high}\n"),
            "s.yaml:6:23: expected a recorded signal for `steps[0].wait_until.pin` (a model controller run has no "
            "pins), got a pin");
}

TEST_F(LoaderTest, SweepWithTrends) {
  const Scenario s = Load(R"(name: m
controller: model
duration: 20 s
model: {gains: {kp_angle: 204.26}}
sweep:
  parameter: plant.pole_mass
  values: [30 g, 0.05 kg]
  expect:
    - {metric: max_cart_travel, trend: increasing}
    - {name: calmer, metric: peak_angle, trend: decreasing}
)");
  ASSERT_TRUE(s.sweep);
  EXPECT_EQ(s.sweep->parameter, "plant.cart_pendulum.pole_mass_kg");
  EXPECT_DOUBLE_EQ(*s.sweep->values[0].number, 0.03);
  ASSERT_EQ(s.sweep->trends.size(), 2u);
  EXPECT_EQ(s.sweep->trends[0].name, "max_cart_travel increases with the swept value");
  EXPECT_TRUE(s.sweep->trends[0].increasing);
  EXPECT_EQ(s.sweep->trends[1].name, "calmer");
  EXPECT_FALSE(s.sweep->trends[1].increasing);
  EXPECT_EQ(s.sweep->trends[1].source_line, 10);
}

TEST_F(LoaderTest, BadSweeps) {
  const std::string head = "name: m\ncontroller: model\nduration: 5 s\nmodel: {gains: {kp_angle: 1}}\n";
  EXPECT_EQ(ErrorOf(head + "sweep: {parameter: plant.colour, values: [1, 2]}\n"),
            "s.yaml:5:20: expected a parameter name (" + KnownSweepParameterNames() + ", " +
                std::string(kSweptTextNames) + ") for `sweep.parameter`, got `plant.colour`");
  EXPECT_EQ(ErrorOf(head + "sweep: {parameter: model.setpoint, values: [10 cm]}\n"),
            "s.yaml:5:44: expected at least 2 values for `sweep.values`, got 1");
  EXPECT_EQ(ErrorOf(head + "sweep: {parameter: model.setpoint, values: [10 cm, 2 s]}\n"),
            "s.yaml:5:52: expected a length (m, cm, mm, um) for `sweep.values[1]`, got a time `2 s`");
  EXPECT_EQ(
      ErrorOf(
          head +
          "sweep: {parameter: model.setpoint, values: [1 cm, 2 cm], expect: [{metric: wobble, trend: increasing}]}\n"),
      "s.yaml:5:76: expected a metric (overshoot, undershoot, rise_time, settling_time, steady_state_error, "
      "peak_angle, peak_force, max_cart_travel, time_to_fall, control_effort, saturation_time) for "
      "`sweep.expect[0].metric`, got `wobble`");
  EXPECT_EQ(
      ErrorOf(head +
              "sweep: {parameter: model.setpoint, values: [1 cm, 2 cm], expect: [{metric: overshoot, trend: up}]}\n"),
      "s.yaml:5:94: expected one of increasing, decreasing for `sweep.expect[0].trend`, got `up`");
  EXPECT_EQ(ErrorOf(head + "sweep: {parameter: model.setpoint, values: [1 cm, 2 cm], expect: [{metric: overshoot}]}\n"),
            "s.yaml:5:67: expected `trend` (increasing or decreasing) in `sweep.expect[0]`, got none");
}

TEST_F(LoaderTest, BadLqrFeedback) {
  EXPECT_EQ(ErrorOf("name: m\ncontroller: model\nduration: 5 s\n"
                    "model: {inner: lqr, gains: {kp_pos: 1}, lqr: {feedback: some}}\n"),
            "s.yaml:4:57: expected one of all_states, angle_only for `model.lqr.feedback`, got `some`");
}

TEST_F(LoaderTest, NamedSymbolsMustExistInTheElf) {
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "recording: {firmware_symbols: [no_such_variable]}\n"),
            "s.yaml:4:32: expected a variable of the firmware hello.elf for `recording.firmware_symbols[0]`, got "
            "`no_such_variable`");
}

// Seeds are 64-bit: nothing outside 0..2^64-1 is wrapped or clamped into it.
TEST_F(LoaderTest, SeedsAreRangeChecked) {
  EXPECT_EQ(Load(std::string(kLoaderHead) + "seed: 18446744073709551615\n").seed, 18446744073709551615u);
  for (const char* seed : {"-1", "18446744073709551616", "12345678901234567890123", "1e3", "+5"}) {
    EXPECT_EQ(ErrorOf(std::string(kLoaderHead) + "seed: " + seed + "\n"),
              "s.yaml:4:7: expected a whole number from 0 to 18446744073709551615 for `seed`, got `" +
                  std::string(seed) + "`");
  }
}

// An empty file (or only comments) is reported at its first line, not 0:0.
TEST_F(LoaderTest, EmptyFileHasAPlace) {
  for (const char* text : {"", "\n\n", "# nothing yet\n"}) {
    EXPECT_EQ(ErrorOf(text), "s.yaml:1:1: expected a map of scenario fields (name, duration, ...), got an empty file")
        << "text: " << text;
  }
}

// Names go into the JSON and JUnit reports, which must be UTF-8.
TEST_F(LoaderTest, TextMustBeUtf8) {
  EXPECT_EQ(Load("name: caf\xC3\xA9 \xE2\x9C\x93\nfirmware: fw/hello.elf\nduration: 10 s\n").name,
            "caf\xC3\xA9 \xE2\x9C\x93");
  EXPECT_EQ(ErrorOf("name: caf\xE9\nfirmware: fw/hello.elf\nduration: 10 s\n"),
            "s.yaml:1:10: expected UTF-8 text, got the byte 0xE9");
  EXPECT_EQ(ErrorOf(std::string(kLoaderHead) +
                    "expect:\n  - {name: \"ok\", outcome: completed}\n  - {name: b\xFF\xFE, outcome: completed}\n"),
            "s.yaml:6:13: expected UTF-8 text, got the byte 0xFF");
  // Nor can an escape smuggle in what is no UTF-8: yaml-cpp refuses a lone surrogate.
  EXPECT_EQ(ErrorOf("name: \"a\\udc00\"\nfirmware: fw/hello.elf\nduration: 10 s\n"),
            "s.yaml:1:15: expected valid YAML, got invalid unicode: 56320");
}

// A runaway file is refused before YAML parsing: fast, and without the ~60x
// of its size that yaml-cpp's nodes would take.
TEST_F(LoaderTest, HugeFileIsRefusedBeforeParsing) {
  const fs::path file = dir_ / "s.yaml";
  {
    std::ofstream out(file);
    out << kLoaderHead << "expect:\n";
    const std::string line = "  - {name: a long list of expectations, outcome: completed}\n";
    for (std::size_t written = 0; written < 50u << 20; written += line.size()) out << line;
  }
  const auto start = std::chrono::steady_clock::now();
  try {
    LoadScenario(file);
    FAIL() << "a 50 MB scenario loaded";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":1:1: expected a scenario file of at most 1048576 bytes, got " +
                                         std::to_string(fs::file_size(file)) + " bytes");
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

}  // namespace
}  // namespace cosim

namespace cosim {
namespace {

// recording.encoder_counter: the firmware's counter and its convention;
// encoder_counter_symbol stays its shorthand.
TEST_F(LoaderTest, EncoderCounterConvention) {
  const Scenario s = Load(std::string(kLoaderHead) +
                          "recording: {encoder_counter: {symbol: ticks, scale: x1, sign: -1, offset: 0, bytes: 2}}\n");
  EXPECT_EQ(s.recording.encoder_counter_symbol, "ticks");
  EXPECT_EQ(s.recording.encoder_counter.scale, 1);
  EXPECT_EQ(s.recording.encoder_counter.sign, -1);
  EXPECT_EQ(s.recording.encoder_counter.offset, 0);
  EXPECT_EQ(s.recording.encoder_counter.bytes, 2);
  const Scenario partial =
      Load(std::string(kLoaderHead) + "recording: {encoder_counter: {symbol: n, offset: +1200}}\n");
  EXPECT_FALSE(partial.recording.encoder_counter.scale);
  EXPECT_FALSE(partial.recording.encoder_counter.sign);
  EXPECT_EQ(partial.recording.encoder_counter.offset, 1200);
  const Scenario shorthand = Load(std::string(kLoaderHead) + "recording: {encoder_counter_symbol: pulses}\n");
  EXPECT_EQ(shorthand.recording.encoder_counter_symbol, "pulses");
  EXPECT_FALSE(shorthand.recording.encoder_counter.scale);
}

TEST_F(LoaderTest, EncoderCounterConventionErrors) {
  const std::string head = std::string(kLoaderHead) + "recording:\n  encoder_counter: ";
  EXPECT_EQ(ErrorOf(head + "{symbol: t, scale: 3}\n"),
            "s.yaml:5:39: expected one of x1, x2, x4, 1, 2, 4 for `recording.encoder_counter.scale`, got `3`");
  EXPECT_EQ(ErrorOf(head + "{symbol: t, sign: 2}\n"),
            "s.yaml:5:38: expected +1 or -1 (-1: mirrored) for `recording.encoder_counter.sign`, got `2`");
  EXPECT_EQ(ErrorOf(head + "{symbol: t, offset: 1.5}\n"),
            "s.yaml:5:40: expected the counter's value at power-on, a whole number for "
            "`recording.encoder_counter.offset`, got `1.5`");
  EXPECT_EQ(ErrorOf(head + "{symbol: t, bytes: 3}\n"),
            "s.yaml:5:39: expected 1, 2, 4 or 8 for `recording.encoder_counter.bytes`, got `3`");
  EXPECT_EQ(ErrorOf(head + "{scale: x4}\n"),
            "s.yaml:5:20: expected `symbol` (the firmware's counter variable, e.g. encoder_count) in "
            "`recording.encoder_counter`, got none");
  EXPECT_EQ(
      ErrorOf(std::string(kLoaderHead) + "recording: {encoder_counter_symbol: a, encoder_counter: {symbol: b}}\n"),
      "s.yaml:4:40: expected one of `recording.encoder_counter_symbol` (its shorthand) and "
      "`recording.encoder_counter`, got both");
}

// no_encoder_loss on a 2-byte counter: refused before the run unless declared.
TEST_F(LoaderTest, TwoByteEncoderCounterNeedsItsSizeDeclared) {
  fs::copy_file(test::FixtureElf("enc_u16_midscale"), dir_ / "fw" / "u16.elf");
  const std::string head = "name: t\nfirmware: fw/u16.elf\nduration: 1 s\nexpect: [{no_encoder_loss: true}]\n";
  EXPECT_EQ(ErrorOf(head + "recording: {encoder_counter_symbol: position}\n"),
            "s.yaml:5:37: encoder counter `position` is a 2-byte variable (it wraps at 32768 counts): declare it, "
            "e.g. encoder_counter: {symbol: position, bytes: 2} (for no_encoder_loss)");
  EXPECT_EQ(ErrorOf(head + "recording: {encoder_counter: {symbol: position, bytes: 2}}\n"), "no error");
  EXPECT_EQ(ErrorOf(head + "recording: {encoder_counter: {symbol: position, bytes: 4}}\n"),
            "s.yaml:5:30: encoder counter `position`: declared bytes: 4, but it is 2 bytes in the ELF (for "
            "no_encoder_loss)");
}

}  // namespace
}  // namespace cosim
