// The error every option check of the runtime throws. No ROS.
#pragma once

#include <stdexcept>

namespace quadrotor_sim {

/// A rate or option that cannot be used; what() names it and says why.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace quadrotor_sim
