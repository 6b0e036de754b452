// The command-to-odometry latency probe, as a node (closed_loop_probe
// latency) or a nodelet (quadrotor_sim/LatencyProbe) in the simulator's
// manager. It acts as the controller of a lone simulator in lockstep: it
// answers each odometry with the hover speeds, stamped like the odometry, and
// takes the wall time from publishing that command to receiving the odometry
// that reflects it (in lockstep, the next one).
#pragma once

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "quadrotor_sim/RotorSpeeds.h"

namespace quadrotor_sim::bench {

class LatencyProbe {
 public:
  using Clock = std::chrono::steady_clock;
  /// Periods dropped at the start (connections warming up).
  static constexpr int kWarmUp = 50;

  LatencyProbe(ros::NodeHandle& nh, int periods) : periods_(periods) {
    latencies_.reserve(periods + kWarmUp);
    command_ = nh.advertise<RotorSpeeds>("command/rotor_speeds", 10);
    rotors_ = nh.subscribe<RotorSpeeds>("rotor_speeds", 10, [this](const RotorSpeeds::ConstPtr& m) {
      if (speeds_.empty()) speeds_ = m->angular_velocities;  // start_at_hover: the hover speeds
    });
    odom_ = nh.subscribe<nav_msgs::Odometry>(
        "odom", 10, [this](const nav_msgs::Odometry::ConstPtr& o) { on_odom(*o); }, ros::VoidConstPtr(),
        ros::TransportHints().tcpNoDelay());
  }

  bool done() const { return static_cast<int>(latencies_.size()) >= periods_ + kWarmUp; }

  /// `latency_us_p50 X` and `latency_us_p99 Y` (and the largest), or false
  /// with too few answers.
  bool report(std::FILE* out) const {
    if (latencies_.size() < static_cast<std::size_t>(kWarmUp) + 50) {
      std::fprintf(stderr, "latency probe: too few answers (%zu)\n", latencies_.size());
      return false;
    }
    std::vector<double> l(latencies_.begin() + kWarmUp, latencies_.end());
    std::sort(l.begin(), l.end());
    std::fprintf(out, "latency_us_p50 %.1f\n", l[l.size() / 2]);
    std::fprintf(out, "latency_us_p99 %.1f\n", l[l.size() * 99 / 100]);
    std::fprintf(out, "latency_us_max %.1f\n", l.back());
    std::fflush(out);
    return true;
  }

  /// Every latency after the warm-up, one per line in order (us), to study
  /// the tail's pattern.
  bool write_samples(const std::string& path) const {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) return false;
    for (std::size_t i = kWarmUp; i < latencies_.size(); ++i) std::fprintf(f, "%.2f\n", latencies_[i]);
    return std::fclose(f) == 0;
  }

 private:
  void on_odom(const nav_msgs::Odometry& o) {
    const Clock::time_point now = Clock::now();
    if (waiting_ && !done()) {
      latencies_.push_back(std::chrono::duration<double, std::micro>(now - sent_).count());
    }
    waiting_ = false;
    if (speeds_.empty()) return;
    const RotorSpeeds::Ptr c = boost::make_shared<RotorSpeeds>();
    c->header.stamp = o.header.stamp;
    c->angular_velocities = speeds_;
    sent_ = Clock::now();
    waiting_ = true;
    command_.publish(c);
  }

  int periods_;
  ros::Publisher command_;
  ros::Subscriber rotors_, odom_;
  std::vector<double> speeds_;
  std::vector<double> latencies_;
  Clock::time_point sent_;
  bool waiting_ = false;
};

}  // namespace quadrotor_sim::bench
