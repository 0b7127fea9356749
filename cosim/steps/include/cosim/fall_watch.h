#pragma once
// The free pendulum's peak angle and its fall, from the angles a run sees.
// Only a free pendulum that has been up (|theta| below the fall angle since
// the hand last let go) can fall; a hold makes it ineligible again. The peak
// is max |theta| of the free pendulum once up, counted from the last release
// (as the metrics' default window, "from the last release"): a hold never
// clears it, so a run that ends held still reports its free swing.
#include <optional>

namespace cosim {

class FallWatch {
 public:
  explicit FallWatch(double fall_angle_rad) : fall_angle_rad_(fall_angle_rad) {}

  void OnHold() noexcept { was_up_ = false; }
  void OnRelease() noexcept { peak_deg_ = 0.0; }
  // One look at the pendulum at t_s (theta as the run has it, any number of
  // turns); true the first time it falls.
  bool Observe(double t_s, double theta_rad, bool held) noexcept;

  double peak_deg() const noexcept { return peak_deg_; }
  std::optional<double> fell_at_s() const noexcept { return fell_at_s_; }

 private:
  double fall_angle_rad_;
  bool was_up_ = false;
  double peak_deg_ = 0.0;
  std::optional<double> fell_at_s_;
};

}  // namespace cosim
