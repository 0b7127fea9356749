#pragma once
// What a `set` step's parameter names: "plant.<name>" the plant (a new plant
// continues from the same state, hand and pushes), "sensors.<name>" (or a bare
// sensor name) the sensor models, "model.<name>" the model controller.
#include <string>

namespace cosim {

struct ParameterPath {
  enum class Group { kPlant, kSensors, kModel };
  Group group = Group::kSensors;
  std::string name;  // without the group's prefix, e.g. "friction.cart_viscous_n_s_per_m"
};

ParameterPath SplitParameter(const std::string& parameter);

}  // namespace cosim
