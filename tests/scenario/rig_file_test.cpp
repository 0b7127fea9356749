// Rig files: the shipped presets equal the compiled ones parameter by
// parameter; a scenario's `plant: {file: ...}` takes every value from the
// file with its own keys on top; a bad rig file is an error at its own line.
#include "cosim/rig_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "cosim/plant_config.h"
#include "cosim/scenario_loader.h"
#include "cosim/scenario_parameters.h"
#include "fixture_path.h"
#include "scenario_text.h"

namespace cosim {
namespace {

namespace fs = std::filesystem;

fs::path ShippedRig(const std::string& preset) {
  return fs::path(COSIM_SOURCE_DIR) / "scenarios" / "rigs" / (preset + ".yaml");
}

TEST(ShippedRigFiles, EqualTheCompiledPresetsParameterByParameter) {
  for (const std::string& preset : PlantPresetNames()) {
    SCOPED_TRACE(preset);
    const RigFile rig = LoadRigFile(ShippedRig(preset));
    EXPECT_EQ(rig.name, preset);
    const plant::PlantParams compiled = MakePlantParams(preset, {});
    const plant::PlantParams from_file = MakePlantParams("table1", rig.plant);
    // Every field the engine knows, not only those the file names: a preset
    // field a rig file cannot state would show up here.
    for (const std::string& name : PlantParameterNames()) {
      EXPECT_EQ(PlantParameter(from_file, name), PlantParameter(compiled, name)) << name;
    }
    const SensorParams defaults;
    const SensorParams sensors = MakeSensorParams(rig.sensors);
    for (const std::string& name : SensorParameterNames()) {
      EXPECT_EQ(SensorParameter(sensors, name), SensorParameter(defaults, name)) << name;
    }
  }
}

TEST(ShippedRigFiles, StateEveryParameterTheTableHas) {
  for (const std::string& preset : PlantPresetNames()) {
    const RigFile rig = LoadRigFile(ShippedRig(preset));
    for (const ParameterSpec& p : PlantParameters()) {
      EXPECT_EQ(rig.plant.count(std::string(p.stored_name)), 1u) << preset << ": " << p.yaml_name;
    }
  }
}

// The one table (parameter_table.h): every name a scenario or rig file may
// write sets a member, and every plant field it knows has a scenario name
// but the integrator's.
TEST(ParameterTable, CoversThePlantFieldsOneToOne) {
  const plant::PlantParams params;
  const SensorParams sensors;
  for (const ParameterSpec& p : PlantParameters()) {
    EXPECT_NO_THROW(PlantParameter(params, std::string(p.stored_name))) << p.yaml_name;
  }
  for (auto table : {EncoderParameters(), SonarParameters(), HandParameters()}) {
    for (const ParameterSpec& p : table) {
      EXPECT_NO_THROW(SensorParameter(sensors, std::string(p.stored_name))) << p.yaml_name;
    }
  }
  for (const std::string& field : PlantParameterNames()) {
    if (field.starts_with("integrator.")) continue;  // numerics, not the rig
    bool named = false;
    for (const ParameterSpec& p : PlantParameters()) named = named || p.stored_name == field;
    EXPECT_TRUE(named) << field << " has no name in a scenario's plant section";
  }
}

class RigFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rig_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "fw");
    fs::create_directories(dir_ / "rigs");
    fs::copy_file(test::FixtureElf("hello"), dir_ / "fw" / "hello.elf");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    std::ofstream(file) << test::WithDefaultWiring(text);
    return file;
  }
  // The shipped rig.yaml with `from` replaced by `to` (one occurrence).
  std::string ShippedRigWith(const std::string& from, const std::string& to) {
    std::ifstream in(ShippedRig("rig"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }
  // The message with the temporary directory cut off.
  std::string ErrorOf(const fs::path& scenario) {
    try {
      LoadScenario(scenario);
    } catch (const ScenarioError& e) {
      std::string m = e.what();
      const std::string prefix = dir_.string() + "/";
      if (m.rfind(prefix, 0) == 0) m = m.substr(prefix.size());
      return m;
    }
    return "no error";
  }

  fs::path dir_;
};

constexpr const char* kRigFileHead = "name: t\nfirmware: fw/hello.elf\nduration: 1 s\n";

TEST_F(RigFileTest, ScenarioTakesTheFileWithItsOwnKeysOnTop) {
  std::string rig = ShippedRigWith("  gear_ratio: 10\n", "  gear_ratio: 19.2\n");
  rig.replace(rig.find("  ppr: 600\n"), 11, "  ppr: 1024\n");
  Write("rigs/mine.yaml", rig);
  const fs::path scenario = Write("s.yaml", std::string(kRigFileHead) +
                                                "plant: {file: rigs/mine.yaml, cart_mass: 800 g}\n"
                                                "sensors: {encoder: {power_on_count: -2048}}\n");
  const Scenario s = LoadScenario(scenario);
  EXPECT_EQ(s.plant_file, dir_ / "rigs" / "mine.yaml");
  const plant::PlantParams p = MakePlantParams(s.plant_preset, s.plant_overrides);
  EXPECT_DOUBLE_EQ(p.cart_pendulum.cart_mass_kg, 0.8);  // the scenario's
  EXPECT_DOUBLE_EQ(p.motor.gear_ratio, 19.2);           // the file's
  EXPECT_DOUBLE_EQ(p.friction.cart_coulomb_n, 0.4);     // the file's (the rig's friction)
  const SensorParams sensors = MakeSensorParams(s.sensor_overrides);
  EXPECT_EQ(sensors.encoder.pulses_per_rev, 1024);
  EXPECT_EQ(sensors.encoder_power_on_count, -2048);
  EXPECT_EQ(s.override_files.at("plant.cart_pendulum.cart_mass_kg"), scenario);
  EXPECT_EQ(s.override_files.at("plant.motor.gear_ratio"), dir_ / "rigs" / "mine.yaml");
  EXPECT_EQ(s.override_files.at("sensors.encoder.pulses_per_rev"), dir_ / "rigs" / "mine.yaml");
  EXPECT_EQ(s.override_files.at("sensors.encoder.power_on_count"), scenario);
}

TEST_F(RigFileTest, AMissingPhysicalParameterIsAnErrorInTheRigFile) {
  Write("rigs/mine.yaml", ShippedRigWith("  motor_inductance: 0.002 H\n", ""));
  const fs::path scenario = Write("s.yaml", std::string(kRigFileHead) + "plant: {file: rigs/mine.yaml}\n");
  EXPECT_EQ(ErrorOf(scenario),
            "rigs/mine.yaml:5:3: expected `motor_inductance` (an inductance, which every rig file states) in "
            "`plant`, got none");
}

TEST_F(RigFileTest, ABadUnitInTheRigFileNamesItsLineAndColumn) {
  Write("rigs/mine.yaml", ShippedRigWith("  pulley_radius: 0.006366197723675814 m\n", "  pulley_radius: 6.4 ms\n"));
  const fs::path scenario = Write("s.yaml", std::string(kRigFileHead) + "plant: {file: rigs/mine.yaml}\n");
  EXPECT_EQ(ErrorOf(scenario),
            "rigs/mine.yaml:26:18: expected a length (m, cm, mm, um) for `plant.pulley_radius`, got a time `6.4 ms`");
}

TEST_F(RigFileTest, AMissingRigFileIsAnErrorInTheScenario) {
  const fs::path scenario = Write("s.yaml", std::string(kRigFileHead) + "plant: {file: rigs/none.yaml}\n");
  EXPECT_EQ(ErrorOf(scenario),
            "s.yaml:4:15: expected an existing rig file relative to the scenario for "
            "`plant.file`, got `rigs/none.yaml` (no file " +
                (dir_ / "rigs" / "none.yaml").string() + ")");
}

TEST_F(RigFileTest, PresetAndFileTogetherAreAnError) {
  fs::copy_file(ShippedRig("rig"), dir_ / "rigs" / "rig.yaml");
  const fs::path scenario = Write("s.yaml", std::string(kRigFileHead) + "plant: {preset: rig, file: rigs/rig.yaml}\n");
  EXPECT_EQ(ErrorOf(scenario), "s.yaml:4:22: expected one of `plant.preset` and `plant.file`, got both");
}

TEST_F(RigFileTest, ATrackOverrideIsCheckedAgainstTheFilesOtherEnd) {
  fs::copy_file(ShippedRig("rig"), dir_ / "rigs" / "rig.yaml");
  const fs::path scenario =
      Write("s.yaml", std::string(kRigFileHead) + "plant: {file: rigs/rig.yaml, track_min: 50 cm}\n");
  EXPECT_EQ(ErrorOf(scenario),
            "s.yaml:4:41: expected a `plant.track_max` beyond `plant.track_min` (0.5 m), got `50 cm`");
}

TEST_F(RigFileTest, IsRigFileTellsARigFromAScenario) {
  EXPECT_TRUE(IsRigFile(ShippedRig("table1")));
  EXPECT_FALSE(IsRigFile(Write("s.yaml", kRigFileHead)));
  EXPECT_FALSE(IsRigFile(dir_ / "none.yaml"));
}

}  // namespace
}  // namespace cosim
