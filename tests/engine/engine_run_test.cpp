// Whole runs of the paper's firmware: the same scenario and seed give
// byte-identical CSV, VCD and serial log; another seed with sensor noise
// gives another CSV (so the comparison can fail); a firmware file that is
// missing, built for another MCU or not an ELF is a one-line error naming it.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"
#include "test_units.h"

namespace cosim {
namespace {

namespace fs = std::filesystem;

using test::kDeg;
// Short enough for a test, long enough for the hand to bring the pendulum up
// (about 1 s from hanging) and for the firmware to take over.
constexpr double kEngineRun_s = 2.5;
constexpr double kRelease_s = 1.5;

fs::path PendulumElf() { return test::FirmwareFile("pendulum/pendulum_firmware.elf"); }

class EngineRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("engine_run_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Held 3 degrees from upright, released; the sonar with beam noise, so the
  // seed reaches the firmware's position estimate and through it the motor.
  static Scenario NoisyPendulum(const fs::path& firmware, std::uint64_t seed) {
    Scenario s = test::FirmwareScenario(firmware, kEngineRun_s);
    s.seed = seed;
    s.recording.serial_log = true;
    s.sensor_overrides["sonar.jitter_sigma_s"] = 10e-6;
    s.steps.push_back(test::At(0.0, HoldStep{3.0 * kDeg}));
    s.steps.push_back(test::At(kRelease_s, ReleaseStep{}));
    return s;
  }

  RunResult RunInto(const std::string& out, std::uint64_t seed) {
    EngineOptions options;
    options.out_dir = dir_ / out;
    options.vcd = true;
    Engine engine(NoisyPendulum(PendulumElf(), seed), options);
    return engine.Run();
  }

  // The constructor's message for a bad firmware file, with no output left behind.
  std::string ConstructionError(const fs::path& firmware) {
    EngineOptions options;
    options.out_dir = dir_ / "bad";
    options.vcd = true;
    try {
      Engine engine(NoisyPendulum(firmware, 1), options);
    } catch (const std::exception& e) {
      EXPECT_FALSE(fs::exists(options.out_dir) && !fs::is_empty(options.out_dir)) << "files written for a failed run";
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
};

std::string Contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// FNV-1a, 64 bit: enough to tell two files apart in a message.
std::uint64_t Hash(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

void ExpectIdentical(const fs::path& a, const fs::path& b) {
  ASSERT_TRUE(fs::exists(a)) << a;
  ASSERT_TRUE(fs::exists(b)) << b;
  const std::string x = Contents(a), y = Contents(b);
  EXPECT_GT(x.size(), 100u) << a << " is nearly empty";
  EXPECT_EQ(Hash(x), Hash(y)) << a << " and " << b << " differ (" << x.size() << " vs " << y.size() << " bytes)";
  EXPECT_TRUE(x == y);
}

TEST_F(EngineRunTest, SameScenarioAndSeedGiveByteIdenticalFiles) {
  const RunResult first = RunInto("a", 7);
  const RunResult second = RunInto("b", 7);
  // Balancing is not the point here (engine tests of issue 6 judge that): the
  // run goes to its end whether or not the pendulum stays up.
  ASSERT_EQ(first.simulated_s, kEngineRun_s) << first.detail;
  EXPECT_EQ(first.outcome, second.outcome);
  EXPECT_EQ(first.detail, second.detail);
  EXPECT_GT(first.sonar_measurements, 10u) << "the noise source is not exercised";
  EXPECT_GT(first.encoder_edges_sent, 100u) << "the hand did not move the pendulum";
  ExpectIdentical(first.csv_path, second.csv_path);
  ExpectIdentical(first.vcd_path, second.vcd_path);
  ExpectIdentical(first.serial_log_path, second.serial_log_path);
  EXPECT_NE(first.csv_path, second.csv_path);
}

TEST_F(EngineRunTest, AnotherSeedWithSensorNoiseChangesTheCsv) {
  const RunResult seven = RunInto("seven", 7);
  const RunResult eight = RunInto("eight", 8);
  ASSERT_EQ(seven.simulated_s, kEngineRun_s) << seven.detail;
  ASSERT_EQ(eight.simulated_s, kEngineRun_s) << eight.detail;
  EXPECT_NE(Hash(Contents(seven.csv_path)), Hash(Contents(eight.csv_path)));
}

void ExpectOneLineNaming(const std::string& message, const fs::path& file) {
  ::testing::Test::RecordProperty("message", message);
  EXPECT_NE(message, "no error");
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST_F(EngineRunTest, MissingFirmwareIsAOneLineErrorNamingIt) {
  const fs::path missing = dir_ / "no_such_firmware.elf";
  ExpectOneLineNaming(ConstructionError(missing), missing);
}

TEST_F(EngineRunTest, FirmwareForAnotherMcuIsAOneLineErrorNamingIt) {
  const fs::path uno = test::FixtureElf("hello").parent_path() / "fixture_hello_atmega328p.elf";
  ASSERT_TRUE(fs::exists(uno)) << uno;
  const std::string message = ConstructionError(uno);
  ExpectOneLineNaming(message, uno);
  EXPECT_NE(message.find("atmega328p"), std::string::npos) << message;
}

TEST_F(EngineRunTest, NonElfFileIsAOneLineErrorNamingIt) {
  const fs::path text = dir_ / "notes.elf";
  std::ofstream(text) << "this is not firmware\n";
  ExpectOneLineNaming(ConstructionError(text), text);
}

}  // namespace
}  // namespace cosim
