// /clock of a simulator that owns sim time: a tick at ~clock_rate of sim
// time, at most ~clock_wall_rate a wall second when faster than real time
// (core/runtime/pacing.hpp's ClockThrottle says which ticks go and when a held one
// is sent). Sent only when someone listens: roscpp's publish() looks the
// topic up among every publication of the process (a swarm's thousands).
//
// Where the only listener is this process's own sim-time subscriber (roscpp
// subscribes to /clock itself when /use_sim_time is true: a nodelet manager
// holding the simulator and its controllers, with nothing outside it on
// sim time), a tick sets this process's time directly, as that subscriber's
// callback would (ros::Time::setNow), and nothing is sent: each /clock
// message would wake roscpp's internal thread in this process, and on two
// cores those wake-ups were a tail of the loop's latency
// (docs/benchmarks.md). From the first listener in another process on,
// ticks are sent, and stay so: a message still queued for the own
// subscriber must never set the time back after a direct set.
#pragma once

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "quadrotor_sim/core/runtime/pacing.hpp"

namespace quadrotor_sim {

/// Who listens to /clock, from the publisher's connect and disconnect
/// callbacks, and so where a tick goes.
class ClockListeners {
 public:
  enum class Route { kNone, kOwnTime, kPublish };

  /// `own_name`: this process's node name, the name its own sim-time
  /// subscriber connects under.
  explicit ClockListeners(std::string own_name) : own_name_(std::move(own_name)) {}

  void connected(const std::string& subscriber) {
    if (subscriber == own_name_) {
      own_.fetch_add(1);
    } else {
      others_.fetch_add(1);
      others_seen_.store(true);
    }
  }
  void disconnected(const std::string& subscriber) { (subscriber == own_name_ ? own_ : others_).fetch_sub(1); }

  /// `sim_time`: this process runs on sim time, so one own subscriber is
  /// roscpp's (a second one would be a nodelet's, which gets the messages).
  Route route(bool sim_time) const {
    const int own = own_.load(std::memory_order_relaxed), others = others_.load(std::memory_order_relaxed);
    if (!others_seen_.load(std::memory_order_relaxed) && sim_time && own == 1) return Route::kOwnTime;
    return own + others > 0 ? Route::kPublish : Route::kNone;
  }

 private:
  std::string own_name_;
  std::atomic<int> own_{0}, others_{0};
  std::atomic<bool> others_seen_{false};
};

class ClockPublisher {
 public:
  void advertise(ros::NodeHandle& nh, double wall_rate) {
    const auto listeners = std::make_shared<ClockListeners>(ros::this_node::getName());
    listeners_ = listeners;
    pub_ = nh.advertise<rosgraph_msgs::Clock>(
        "/clock", 10,
        [listeners](const ros::SingleSubscriberPublisher& s) { listeners->connected(s.getSubscriberName()); },
        [listeners](const ros::SingleSubscriberPublisher& s) { listeners->disconnected(s.getSubscriberName()); });
    throttle_ = ClockThrottle(wall_rate);
  }
  /// A tick fell due at sim time `stamp`.
  void tick(const ros::Time& stamp) {
    if (!listeners_) return;
    switch (listeners_->route(ros::Time::isSimTime())) {
      case ClockListeners::Route::kOwnTime:
        ros::Time::setNow(stamp);  // what roscpp's own /clock callback does
        break;
      case ClockListeners::Route::kPublish:
        if (throttle_.tick(static_cast<std::int64_t>(stamp.toNSec()), ros::WallTime::now().toSec())) send(stamp);
        break;
      case ClockListeners::Route::kNone:
        break;
    }
  }
  /// Where sim time holds: the held tick, once its interval has passed.
  void flush() {
    if (!listeners_ || listeners_->route(ros::Time::isSimTime()) != ClockListeners::Route::kPublish) return;
    if (throttle_.flush(ros::WallTime::now().toSec())) {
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

  ros::Publisher pub_;
  std::shared_ptr<ClockListeners> listeners_;
  ClockThrottle throttle_;
};

}  // namespace quadrotor_sim
