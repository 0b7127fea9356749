#include "cosim/model_controller.h"

#include <algorithm>
#include <stdexcept>

#include "cosim/lqr.h"
#include "plant/linearize.h"

namespace cosim {
namespace {

double Gain(const ModelControllerConfig& c, const std::string& name, double fallback) {
  const auto it = c.gains.find(name);
  return it == c.gains.end() ? fallback : it->second;
}

}  // namespace

ModelController::ModelController(const ModelControllerConfig& config, const plant::PlantParams& plant)
    : config_(config) {
  if (config.layout != "parallel" && config.layout != "series") {
    throw std::invalid_argument("model controller: unknown layout '" + config.layout + "' (parallel, series)");
  }
  if (config.inner != "pid" && config.inner != "lqr") {
    throw std::invalid_argument("model controller: unknown inner loop '" + config.inner + "' (pid, lqr)");
  }
  series_ = config.layout == "series";
  lqr_ = config.inner == "lqr";
  BuildPids();
  if (lqr_) {
    const plant::LinearModel lin = plant::LinearizeUprightForce(plant);
    Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
    q(0, 0) = config.lqr_q_x;
    q(2, 2) = config.lqr_q_theta;
    const Eigen::MatrixXd r = Eigen::MatrixXd::Constant(1, 1, config.lqr_r);
    const LqrSolution sol = SolveLqr(lin.a, lin.b, q, r);
    k_ = sol.k.row(0);
  }
}

void ModelController::BuildPids() {
  angle_ = FilteredPid({Gain(config_, "kp_angle", 0.0), Gain(config_, "ki_angle", 0.0), Gain(config_, "kd_angle", 0.0),
                        Gain(config_, "n_angle", 100.0)});
  position_ = FilteredPid({Gain(config_, "kp_pos", 0.0), Gain(config_, "ki_pos", 0.0), Gain(config_, "kd_pos", 0.0),
                           Gain(config_, "n_pos", 100.0)});
}

void ModelController::SetGain(const std::string& name, double value) {
  config_.gains[name] = value;
  BuildPids();
}

double ModelController::PositionError(const MeasuredState& m, double setpoint_m) const {
  return (setpoint_m - m.x_m) * config_.position_units_per_m;
}

double ModelController::AngleReference(const ControllerState& c, const MeasuredState& m, double setpoint_m) const {
  return series_ ? position_.Output(c.position, PositionError(m, setpoint_m)) : 0.0;
}

double ModelController::AngleError(const ControllerState& c, const MeasuredState& m, double setpoint_m) const {
  return AngleReference(c, m, setpoint_m) - m.theta_rad * config_.angle_units_per_rad;
}

double ModelController::Force(const ControllerState& c, const MeasuredState& m, double setpoint_m) const {
  double force = 0.0;
  if (lqr_) {
    const double theta_ref_rad = AngleReference(c, m, setpoint_m) / config_.angle_units_per_rad;
    const Eigen::Vector4d error(m.x_m - setpoint_m, m.x_dot_m_per_s, m.theta_rad - theta_ref_rad,
                                m.theta_dot_rad_per_s);
    force = config_.lqr_angle_only ? -(k_[2] * error[2] + k_[3] * error[3]) : -k_.dot(error);
  } else {
    force = angle_.Output(c.angle, AngleError(c, m, setpoint_m));
  }
  if (!series_) force += position_.Output(c.position, PositionError(m, setpoint_m));
  return std::clamp(force, -config_.force_limit_n, config_.force_limit_n);
}

ControllerState ModelController::Derivatives(const ControllerState& c, const MeasuredState& m,
                                             double setpoint_m) const {
  return {angle_.Derivatives(c.angle, AngleError(c, m, setpoint_m)),
          position_.Derivatives(c.position, PositionError(m, setpoint_m))};
}

ControllerState ModelController::Advance(const ControllerState& c, const MeasuredState& m0, const MeasuredState& m1,
                                         double setpoint_m, double h_s) const {
  ControllerState next;
  next.position = position_.Advance(c.position, PositionError(m0, setpoint_m), PositionError(m1, setpoint_m), h_s);
  const double e0 = AngleError(c, m0, setpoint_m);
  const double e1 = AngleError(next, m1, setpoint_m);
  next.angle = angle_.Advance(c.angle, e0, e1, h_s);
  return next;
}

}  // namespace cosim
