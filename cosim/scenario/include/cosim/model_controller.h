#pragma once
// The paper's simulated controller (Fig. 4, Table III) in C++: two Simulink
// PID blocks (filtered_pid.h), or an LQR inner loop (Fig. 13), in one of two
// layouts (the paper's text and numbers disagree; reproduction-notes.md):
//   parallel: F = sat( C_angle(0 - theta) + C_pos(x_ref - x) )
//   series:   theta_ref = C_pos(x_ref - x);  F = sat( C_angle(theta_ref - theta) )
// with the PIDs seeing position and angle in the configured units (the
// interpretation that reproduces the paper: cm and rad), and
//   LQR inner: C_angle(...) replaced by -K [x - x_ref, x', theta - theta_ref, theta']
//   (SI, K from the plant's upright linearisation; theta_ref = 0 in parallel),
//   or with lqr_angle_only by -K[2] (theta - theta_ref) - K[3] theta'.
// Saturation at +-force_limit_n on the sum. Signs: the plant's (x to the
// right, theta anticlockwise, so accelerating toward +x raises theta).
#include <Eigen/Core>

#include "cosim/filtered_pid.h"
#include "cosim/scenario.h"
#include "plant/plant_params.h"

namespace cosim {

// What the controller measures (exact sensors): the plant's first four states.
struct MeasuredState {
  double x_m = 0.0;
  double x_dot_m_per_s = 0.0;
  double theta_rad = 0.0;
  double theta_dot_rad_per_s = 0.0;
};

struct ControllerState {
  PidState angle;
  PidState position;
};

class ModelController {
 public:
  // Throws std::invalid_argument for an unknown layout/inner loop, or if the
  // LQR cannot be solved for this plant.
  ModelController(const ModelControllerConfig& config, const plant::PlantParams& plant);

  // The saturated force [N] for the states and measurement.
  double Force(const ControllerState& c, const MeasuredState& m, double setpoint_m) const;
  // Continuous mode: d/dt of the controller states.
  ControllerState Derivatives(const ControllerState& c, const MeasuredState& m, double setpoint_m) const;
  // Sampled mode: the states after h with the measurement going linearly
  // from m0 to m1 (errors are linear in it, but for the series layout's
  // angle error, which takes the position PID's outputs at both ends).
  ControllerState Advance(const ControllerState& c, const MeasuredState& m0, const MeasuredState& m1, double setpoint_m,
                          double h_s) const;

  void SetGain(const std::string& name, double value);  // "kp_angle", ... (keeps the states)
  void SetForceLimit(double limit_n) { config_.force_limit_n = limit_n; }
  const Eigen::RowVector4d& lqr_gain() const { return k_; }
  const ModelControllerConfig& config() const { return config_; }

 private:
  double PositionError(const MeasuredState& m, double setpoint_m) const;
  // The angle reference the position loop asks for (series), in PID angle units.
  double AngleReference(const ControllerState& c, const MeasuredState& m, double setpoint_m) const;
  double AngleError(const ControllerState& c, const MeasuredState& m, double setpoint_m) const;
  void BuildPids();

  ModelControllerConfig config_;
  bool series_ = false;
  bool lqr_ = false;
  FilteredPid angle_{{}};
  FilteredPid position_{{}};
  Eigen::RowVector4d k_ = Eigen::RowVector4d::Zero();
};

}  // namespace cosim
