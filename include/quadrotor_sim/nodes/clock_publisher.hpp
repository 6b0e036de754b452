// /clock of a simulator that owns sim time: a tick at ~clock_rate of sim
// time, at most ~clock_wall_rate a wall second when faster than real time
// (core/pacing.hpp's ClockThrottle says which ticks go and when a held one
// is sent). Sent only when someone listens: roscpp's publish() looks the
// topic up among every publication of the process (a swarm's thousands).
#pragma once

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <cstdint>

#include "quadrotor_sim/core/pacing.hpp"
#include "quadrotor_sim/nodes/listened_publisher.hpp"

namespace quadrotor_sim {

class ClockPublisher {
 public:
  void advertise(ros::NodeHandle& nh, double wall_rate) {
    pub_ = ListenedPublisher::advertise<rosgraph_msgs::Clock>(nh, "/clock", 10);
    throttle_ = ClockThrottle(wall_rate);
  }
  /// A tick fell due at sim time `stamp`.
  void tick(const ros::Time& stamp) {
    if (pub_ && throttle_.tick(static_cast<std::int64_t>(stamp.toNSec()), ros::WallTime::now().toSec())) send(stamp);
  }
  /// Where sim time holds: the held tick, once its interval has passed.
  void flush() {
    if (pub_ && throttle_.flush(ros::WallTime::now().toSec())) {
      ros::Time held;
      send(held.fromNSec(static_cast<std::uint64_t>(throttle_.held_stamp())));
    }
  }

 private:
  void send(const ros::Time& stamp) {
    rosgraph_msgs::Clock clock;
    clock.clock = stamp;
    pub_.publish(clock);
  }

  ListenedPublisher pub_;
  ClockThrottle throttle_;
};

}  // namespace quadrotor_sim
