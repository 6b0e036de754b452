// The answer to any input of the package's libraries (a rotor command, a
// wind, a wrench, a controller's setpoint, a takeoff): accepted, or refused
// and why, in a sentence a front end logs or returns as it is. No ROS.
#pragma once

#include <string>
#include <utility>

namespace quadrotor_sim {

struct Verdict {
  bool accepted = true;
  bool clamped = false;  ///< accepted, but limited to a range (rotor speeds, thrust); why says which
  bool resumed = false;  ///< rotor commands: the first after a timeout, rotors spinning up
  bool unfelt = false;   ///< wind: accepted, but the airframe does not feel it (why says so)
  /// Why it was refused or limited; for an accepted input, what it started
  /// ("taking off to 1.00 m"), or empty.
  std::string why;

  explicit operator bool() const { return accepted; }

  static Verdict refused(std::string why) {
    Verdict v;
    v.accepted = false;
    v.why = std::move(why);
    return v;
  }
  /// Accepted, with what it started.
  static Verdict noted(std::string what) {
    Verdict v;
    v.why = std::move(what);
    return v;
  }
};

}  // namespace quadrotor_sim
