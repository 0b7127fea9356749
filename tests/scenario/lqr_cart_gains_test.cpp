// The package test's firmware (tests/package/project/firmware/lqr_cart) holds
// an LQR gain designed offline for the rig its scenario describes. Recomputed
// here from that scenario's plant overrides, so a change to the plant model or
// the scenario that invalidates the design shows up as a failing test, not as
// a firmware that silently stops balancing.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "cosim/lqr.h"
#include "cosim/plant_config.h"
#include "cosim/scenario_loader.h"
#include "plant/linearize.h"

namespace cosim {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(LqrCartGains, TheFirmwareHoldsTheLqrOfItsScenariosRig) {
  LoadOptions load;
  load.variables["COSIM_FIRMWARE_DIR"] = "unused";
  load.check_firmware_file = false;
  const Scenario scenario = LoadScenario(COSIM_TEST_LQR_CART_SCENARIO, load);
  const plant::PlantParams params = MakePlantParams(scenario.plant_preset, scenario.plant_overrides);
  const plant::LinearModel model = plant::LinearizeUprightVoltage(params);

  // The weights the firmware's comment names.
  const Eigen::MatrixXd q = Eigen::Vector4d(100.0, 1.0, 1000.0, 10.0).asDiagonal();
  const Eigen::MatrixXd r = Eigen::MatrixXd::Identity(1, 1);
  const LqrSolution lqr = SolveLqr(model.a, model.b, q, r);

  const std::string source = ReadText(COSIM_TEST_LQR_CART_SOURCE);
  std::smatch m;
  const std::regex gain(R"(kGain\[4\] = \{([-0-9.]+)f, ([-0-9.]+)f, ([-0-9.]+)f, ([-0-9.]+)f\})");
  ASSERT_TRUE(std::regex_search(source, m, gain)) << "no kGain[4] in " << COSIM_TEST_LQR_CART_SOURCE;
  for (int i = 0; i < 4; ++i) {
    const double firmware = std::stod(m[i + 1].str());
    EXPECT_NEAR(firmware, lqr.k(0, i), 0.01 * std::abs(lqr.k(0, i)) + 0.01) << "gain " << i;
  }
  // The observer's cart row is the model's.
  const std::regex row(R"(kCartDamping = ([-0-9.]+)f, kCartTheta = ([-0-9.]+)f, kCartInput = ([-0-9.]+)f)");
  ASSERT_TRUE(std::regex_search(source, m, row));
  EXPECT_NEAR(std::stod(m[1].str()), model.a(1, 1), 1e-3);
  EXPECT_NEAR(std::stod(m[2].str()), model.a(1, 2), 1e-3);
  EXPECT_NEAR(std::stod(m[3].str()), model.b(1), 1e-3);
  // The closed loop the comment promises is stable.
  const Eigen::Matrix4d closed = model.a - model.b * lqr.k;
  EXPECT_LT(plant::UnstablePole_per_s(closed), -0.4);
}

}  // namespace
}  // namespace cosim
