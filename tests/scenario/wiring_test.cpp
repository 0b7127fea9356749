// Explicit wiring: a firmware scenario names the pin of every rig signal, or
// says `wiring: default` (the paper firmware's pins) or `wiring: none` (no
// rig parts: the MCU alone); anything less is an input error naming what is
// missing. After a run, a wired signal the firmware did not use is a warning
// (wiring_usage.h), never a failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "cosim/engine.h"
#include "cosim/run_notes.h"
#include "cosim/scenario_loader.h"
#include "fixture_path.h"
#include "scenario_dir_test.h"

namespace cosim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kAllSignals = "encoder_a, encoder_b, motor_ena, motor_in1, motor_in2, sonar_trig, sonar_echo";

class WiringTest : public test::ScenarioDirTest {
 protected:
  // A firmware scenario for the fixture, its lines after the head.
  fs::path Write(const std::string& fixture, const std::string& rest, const std::string& duration = "300 ms") {
    const fs::path file = dir_ / "s.yaml";
    std::ofstream(file) << "name: t\nfirmware: " << test::FixtureElf(fixture).string() << "\nduration: " << duration
                        << "\n"
                        << rest;
    return file;
  }
  std::string ErrorOf(const std::string& rest) { return LoadError(Write("hello", rest)); }
  static RunResult Run(const Scenario& s) {
    EngineOptions options;
    options.keep_samples = false;
    Engine engine(s, options);
    return engine.Run();
  }
};

// --- the loader -----------------------------------------------------------

TEST_F(WiringTest, AMissingSectionIsAnErrorNamingEverySignal) {
  EXPECT_EQ(ErrorOf(""), std::string("s.yaml:1:1: expected a `wiring` section naming the pin of every rig signal (") +
                             kAllSignals +
                             "), or `wiring: default` (the paper firmware's pins) or `wiring: none` (no rig parts), "
                             "got none");
}

TEST_F(WiringTest, AMissingSignalIsAnErrorNamingEachMissingOne) {
  EXPECT_EQ(ErrorOf("wiring: {encoder_a: 2, encoder_b: 3, motor_ena: 5}\n"),
            "s.yaml:4:9: expected every rig signal in `wiring`, missing motor_in1, motor_in2, sonar_trig, sonar_echo "
            "(name each pin, `motor_ena: high` for the ENA jumper; or `wiring: default` for the paper firmware's "
            "pins)");
  EXPECT_EQ(ErrorOf("wiring:\n  encoder_a: 2\n  encoder_b: 3\n  motor_in1: 22\n  motor_in2: 23\n  sonar_trig: 24\n"
                    "  sonar_echo: 25\n"),
            "s.yaml:5:3: expected every rig signal in `wiring`, missing motor_ena (name each pin, `motor_ena: high` "
            "for the ENA jumper; or `wiring: default` for the paper firmware's pins)");
}

TEST_F(WiringTest, AnUnknownSignalIsAnError) {
  EXPECT_EQ(ErrorOf("wiring: {encoder_a: 2, encoder_c: 4}\n"),
            "s.yaml:4:24: expected one of the keys encoder_a, encoder_b, motor_ena, motor_in1, motor_in2, sonar_trig, "
            "sonar_echo, ena_connected in `wiring`, got `encoder_c`");
  EXPECT_EQ(ErrorOf("wiring: paper\n"),
            std::string("s.yaml:4:9: expected a map naming the pin of every rig signal (") + kAllSignals +
                "), `default` (the paper firmware's pins) or `none` (no rig parts) for `wiring`, got `paper`");
}

TEST_F(WiringTest, ACompleteWiringTakesEveryPinAndTheEnaJumperNeedsNone) {
  const Scenario s = LoadScenario(Write("hello",
                                        "wiring: {encoder_a: 18, encoder_b: 19, motor_ena: high, motor_in1: 8, "
                                        "motor_in2: 9, sonar_trig: 30, sonar_echo: 31}\n"));
  EXPECT_EQ(s.wiring.encoder_a.arduino_pin, 18);
  EXPECT_EQ(s.wiring.encoder_b.arduino_pin, 19);
  EXPECT_TRUE(s.wiring.ena_jumpered);
  EXPECT_EQ(s.wiring.motor_in1.arduino_pin, 8);
  EXPECT_EQ(s.wiring.motor_in2.arduino_pin, 9);
  EXPECT_EQ(s.wiring.sonar_trig.arduino_pin, 30);
  EXPECT_EQ(s.wiring.sonar_echo.arduino_pin, 31);
  EXPECT_TRUE(s.wiring.rig_attached);
}

TEST_F(WiringTest, DefaultIsThePaperFirmwaresPins) {
  const Scenario s = LoadScenario(Write("hello", "wiring: default\n"));
  const Wiring paper;
  const std::pair<PinRef, PinRef> pins[] = {
      {s.wiring.encoder_a, paper.encoder_a},  {s.wiring.encoder_b, paper.encoder_b},
      {s.wiring.motor_ena, paper.motor_ena},  {s.wiring.motor_in1, paper.motor_in1},
      {s.wiring.motor_in2, paper.motor_in2},  {s.wiring.sonar_trig, paper.sonar_trig},
      {s.wiring.sonar_echo, paper.sonar_echo}};
  for (const auto& [loaded, expected] : pins) EXPECT_EQ(loaded.arduino_pin, expected.arduino_pin);
  EXPECT_EQ(s.wiring.encoder_a.arduino_pin, 2);
  EXPECT_EQ(s.wiring.sonar_echo.arduino_pin, 25);
  EXPECT_TRUE(s.wiring.rig_attached);
  EXPECT_TRUE(s.wiring.ena_connected);
  EXPECT_FALSE(s.wiring.ena_jumpered);
}

TEST_F(WiringTest, NoneAttachesNoRig) {
  EXPECT_FALSE(LoadScenario(Write("hello", "wiring: none\n")).wiring.rig_attached);
  EXPECT_EQ(ErrorOf("wiring: none\nsteps:\n  - {at: 0 s, fault: {kind: encoder_stuck, channel: A}}\n"),
            "s.yaml:6:5: expected no encoder fault with `wiring: none` (no encoder is attached), got one");
}

TEST_F(WiringTest, AModelControllerHasNoWiring) {
  const fs::path file = dir_ / "m.yaml";
  std::ofstream(file) << "name: m\ncontroller: model\nduration: 1 s\nmodel: {gains: {kp_angle: 1}}\nwiring: default\n";
  try {
    LoadScenario(file);
    FAIL() << "loaded";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.detail(), "expected no `wiring` with `controller: model` (it has no pins), got one");
    EXPECT_EQ(e.line(), 5);
  }
}

// --- runs -----------------------------------------------------------------

TEST_F(WiringTest, NoneRunsAnMcuOnlyFixtureWithNoPartsWhileThePlantCoasts) {
  // The pendulum swings from 90 deg: with the rig attached the encoder
  // sends its edges; with none, nothing touches a pin.
  const std::string rest = "initial: {theta: 90 deg}\n";
  const RunResult wired = Run(LoadScenario(Write("millis_loop", "wiring: default\n" + rest, "500 ms")));
  ASSERT_EQ(wired.outcome, Outcome::kCompleted) << wired.detail;
  EXPECT_GT(wired.encoder_edges_sent, 100u);

  const Scenario alone = LoadScenario(Write("millis_loop", "wiring: none\n" + rest, "500 ms"));
  const RunResult r = Run(alone);
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  EXPECT_EQ(r.encoder_edges_sent, 0u);
  EXPECT_EQ(r.sonar_measurements, 0u);
  EXPECT_TRUE(r.wiring_warnings.empty()) << r.wiring_warnings.front();
  // The plant ran: the pendulum fell from 90 deg (hanging is +-180).
  EXPECT_GT(std::abs(r.final_theta_deg), 100.0);
  EXPECT_NEAR(r.final_theta_deg, wired.final_theta_deg, 1e-9) << "the firmware drives nothing in either run";
}

TEST_F(WiringTest, AWiredOutputTheFirmwareNeverDrivesIsAWarningNotAFailure) {
  const RunResult r = Run(LoadScenario(Write("one_way_drive", "wiring: default\n")));
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  ASSERT_EQ(r.wiring_warnings.size(), 1u) << ::testing::PrintToString(r.wiring_warnings);
  EXPECT_EQ(r.wiring_warnings[0],
            "wiring: motor_in2 (pin 23, PA1) is never driven: the firmware never set DDRA bit 1, so the pin floated "
            "the whole run");
  const auto notes = RunNotes(r);
  EXPECT_NE(std::find(notes.begin(), notes.end(), r.wiring_warnings[0]), notes.end()) << "the summary and JSON notes";
}

TEST_F(WiringTest, AnOutputWrittenButNeverMadeAnOutputSaysItOnlySwitchedThePullUp) {
  const RunResult r = Run(LoadScenario(Write("no_pin_mode", "wiring: default\n")));
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  const auto in1 = std::find_if(r.wiring_warnings.begin(), r.wiring_warnings.end(),
                                [](const std::string& w) { return w.rfind("wiring: motor_in1 ", 0) == 0; });
  ASSERT_NE(in1, r.wiring_warnings.end()) << ::testing::PrintToString(r.wiring_warnings);
  EXPECT_EQ(*in1,
            "wiring: motor_in1 (pin 22, PA0) is never driven: the firmware never set DDRA bit 0 (it only switched the "
            "pin's pull-up: no pinMode OUTPUT?)");
  const auto in2 = std::find_if(r.wiring_warnings.begin(), r.wiring_warnings.end(),
                                [](const std::string& w) { return w.rfind("wiring: motor_in2 ", 0) == 0; });
  ASSERT_NE(in2, r.wiring_warnings.end());
  EXPECT_NE(in2->find("so the pin floated the whole run"), std::string::npos) << *in2;
}

TEST_F(WiringTest, AWiredInputTheFirmwareNeverReadsIsAWarning) {
  // The same sketch, its echo wire moved to pin 30 (PC7): nothing reads PINC.
  const RunResult r = Run(LoadScenario(Write("one_way_drive",
                                             "wiring: {encoder_a: 2, encoder_b: 3, motor_ena: 5, motor_in1: 22, "
                                             "motor_in2: 23, sonar_trig: 24, sonar_echo: 30}\n")));
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  ASSERT_EQ(r.wiring_warnings.size(), 2u) << ::testing::PrintToString(r.wiring_warnings);
  EXPECT_EQ(r.wiring_warnings[0].rfind("wiring: motor_in2 (pin 23, PA1) is never driven", 0), 0u);
  EXPECT_EQ(r.wiring_warnings[1],
            "wiring: sonar_echo (pin 30, PC7) is never read: the firmware never read PINC nor enabled an interrupt, "
            "input capture or timer clock on the pin");
}

TEST_F(WiringTest, AWiredInputTheFirmwareMakesAnOutputIsAWarning) {
  const RunResult r = Run(LoadScenario(Write("status_led_on_encoder", "wiring: default\n")));
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  ASSERT_EQ(r.wiring_warnings.size(), 1u) << ::testing::PrintToString(r.wiring_warnings);
  const std::string& w = r.wiring_warnings[0];
  EXPECT_EQ(
      w.rfind("wiring: encoder_b (pin 3, PE5) is an input the firmware made an output (DDRE bit 5 set at t = ", 0), 0u)
      << w;
  EXPECT_NE(w.find(" s, still at the end): it drives against the sensor"), std::string::npos) << w;
}

TEST_F(WiringTest, ThePaperFirmwareWithDefaultWiringHasNoWarning) {
  LoadOptions options;
  options.variables["COSIM_FIRMWARE_DIR"] = COSIM_FIRMWARE_BIN_DIR;
  Scenario s = LoadScenario(fs::path(COSIM_SOURCE_DIR) / "scenarios" / "paper" / "fig08_release.yaml", options);
  ASSERT_TRUE(s.wiring.rig_attached);
  s.recording.serial_log = false;
  const RunResult r = Run(s);
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  EXPECT_TRUE(r.wiring_warnings.empty()) << ::testing::PrintToString(r.wiring_warnings);
}

}  // namespace
}  // namespace cosim
