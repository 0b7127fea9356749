#include "cosim/parameter_path.h"

namespace cosim {

ParameterPath SplitParameter(const std::string& parameter) {
  if (parameter.starts_with("plant.")) return {ParameterPath::Group::kPlant, parameter.substr(6)};
  if (parameter.starts_with("model.")) return {ParameterPath::Group::kModel, parameter.substr(6)};
  if (parameter.starts_with("sensors.")) return {ParameterPath::Group::kSensors, parameter.substr(8)};
  return {ParameterPath::Group::kSensors, parameter};
}

}  // namespace cosim
