#pragma once
// What `cosim describe` prints: a rig's parameters with their units and where
// each came from, the figures a control designer derives from them by hand,
// and the linear model about upright for the drive a firmware uses.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/plant_config.h"
#include "cosim/rig_file.h"
#include "cosim/scenario.h"
#include "cosim/units.h"
#include "plant/linearize.h"

namespace cosim {

struct DescribedParameter {
  std::string name;  // as a scenario writes it: "plant.cart_mass", "encoder.ppr", "sonar.temperature"
  Dimension dimension;
  double value_si;
  std::string source;  // "preset rig", "default", "file <path>", "override <path>"
};

// Each figure in SI; the formulas are the README's ("cosim describe").
struct DerivedFigures {
  double reflected_rotor_mass_kg;        // J_rotor (N / r)^2
  double effective_cart_mass_kg;         // cart + reflected rotor
  double stall_force_n;                  // N eta K_t (V / R) / r, at the supply voltage, bridge drop left out
  double no_load_speed_m_per_s;          // (r / N) V K_t / (R b + K_t^2)
  double electrical_time_constant_s;     // L / R
  double pendulum_natural_frequency_hz;  // hanging, pivot held: sqrt(m g d / J_pivot) / 2 pi
  double pendulum_unstable_pole_per_s;   // upright, pivot held: sqrt(m g d / J_pivot)
  double voltage_unstable_pole_per_s;    // of the voltage model's A (cart free, motor shorted)
  double duty_unstable_pole_per_s;       // of the duty model's A (cart free, bridge braking)
  double encoder_counts_per_rad;         // 4 ppr / 2 pi (x4 decoding)
  double encoder_power_on_count;         // the firmware's count at the starting angle
  double sonar_echo_us_per_cm;           // round trip: 2e-2 / c(T) * 1e6
  double track_min_m;
  double track_max_m;
  double sonar_distance_at_track_min_m;  // from the sonar face to the cart's face
  double sonar_distance_at_track_max_m;
};

struct RigDescription {
  std::string subject;  // "preset rig", "rig file <path>", "scenario <path>"
  plant::PlantParams plant;
  SensorParams sensors;
  std::vector<DescribedParameter> parameters;
  DerivedFigures derived;
  // State [x, x', theta, theta'], theta 0 upright; inputs: terminal volts, signed duty.
  plant::LinearModel voltage_model;
  plant::LinearModel duty_model;
};

RigDescription DescribePreset(const std::string& preset);
RigDescription DescribeRigFile(const RigFile& rig);
RigDescription DescribeScenario(const Scenario& scenario);

DerivedFigures Derive(const plant::PlantParams& plant, const SensorParams& sensors);

// The description as text for a terminal, and as one JSON object.
std::string DescriptionText(const RigDescription& d);
std::string DescriptionJson(const RigDescription& d);
// The parameters as a rig file (cosim/rig_file.h) a user can start from; the
// numbers round-trip exactly.
std::string DescriptionRigFile(const RigDescription& d, const std::string& rig_name);

}  // namespace cosim
