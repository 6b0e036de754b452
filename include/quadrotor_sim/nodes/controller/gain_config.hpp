// The controller's gains and limits as dynamic_reconfigure values, and back.
// Both follow the table of controller.yaml's keys (controller_keys.def): one
// parameter per value, named after its key and axis.
#pragma once

#include "quadrotor_sim/ControllerConfig.h"
#include "quadrotor_sim/control/controller_params.hpp"

namespace quadrotor_sim {

/// `base` with every value the table lists taken from `c` (degrees become
/// radians as in the file).
ControllerParams params_from_config(const ControllerConfig& c, const ControllerParams& base);

/// The values of `p` in dynamic_reconfigure's names and units.
ControllerConfig config_from_params(const ControllerParams& p);

}  // namespace quadrotor_sim
