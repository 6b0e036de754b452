// Helpers shared by the control tests.
#pragma once

#include <string>

#include "quadrotor_sim/control/controller_params.hpp"

namespace quadrotor_sim::test {

/// The shipped gains and limits, config/controller.yaml.
inline ControllerParams shipped_params() {
  return load_controller_params(std::string(QS_CONFIG_DIR) + "/controller.yaml");
}

}  // namespace quadrotor_sim::test
