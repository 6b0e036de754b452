// closed_loop_probe: measures a running simulation from outside.
//
//   closed_loop_probe rtf SECONDS     with a simulator and a controller running
//       (lockstep, unpaced): from the first status it sees (at t0 >= 1 s),
//       commands a step to (2, 1, 3) at t0 + 4 s and prints
//       `sim_seconds_per_wall_second X` over the next SECONDS of sim time.
//   closed_loop_probe latency PERIODS with a simulator alone in lockstep: acts
//       as its controller (hover speeds, each answer stamped like the odometry)
//       and prints the wall time from publishing a command to receiving the
//       odometry that reflects it: `latency_us_p50 X`, `latency_us_p99 Y`
//       (and, given a third argument, every sample into that file).
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "latency_probe.hpp"
#include "quadrotor_sim/RotorSpeeds.h"
#include "quadrotor_sim/SimulatorStatus.h"

namespace {

using Clock = std::chrono::steady_clock;

int measure_rtf(ros::NodeHandle& nh, double seconds) {
  ros::Publisher pose = nh.advertise<geometry_msgs::PoseStamped>("command/pose", 1, true);
  bool stepped = false;
  double t_start = 1.0, t_end = 0.0;
  Clock::time_point wall_start, wall_end;
  bool started = false, done = false;
  ros::Subscriber status = nh.subscribe<quadrotor_sim::SimulatorStatus>(
      "status", 100, [&](const quadrotor_sim::SimulatorStatus::ConstPtr& s) {
        if (!started && s->sim_time >= t_start) {
          started = true;
          wall_start = Clock::now();
          t_start = s->sim_time;
          t_end = t_start + seconds;
        }
        if (started && !stepped && s->sim_time >= t_start + 4.0) {
          geometry_msgs::PoseStamped p;
          p.header.frame_id = "world";
          p.pose.position.x = 2.0;
          p.pose.position.y = 1.0;
          p.pose.position.z = 3.0;
          p.pose.orientation.w = 1.0;
          pose.publish(p);
          stepped = true;
        }
        if (started && !done && s->sim_time >= t_end) {
          wall_end = Clock::now();
          t_end = s->sim_time;
          done = true;
        }
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  const Clock::time_point give_up = Clock::now() + std::chrono::seconds(600);
  while (ros::ok() && !done && Clock::now() < give_up) ros::spinOnce(), ros::WallDuration(0.0005).sleep();
  if (!done) {
    std::fprintf(stderr, "closed_loop_probe: the simulation did not reach t = %.1f s\n", t_end);
    return 1;
  }
  const double wall = std::chrono::duration<double>(wall_end - wall_start).count();
  std::printf("sim_seconds_per_wall_second %.1f\n", (t_end - t_start) / wall);
  return 0;
}

int measure_latency(ros::NodeHandle& nh, int periods, const std::string& samples) {
  quadrotor_sim::bench::LatencyProbe probe(nh, periods);
  const Clock::time_point give_up = Clock::now() + std::chrono::seconds(300);
  while (ros::ok() && !probe.done() && Clock::now() < give_up) ros::spinOnce();
  if (!probe.report(stdout)) return 1;
  if (!samples.empty() && !probe.write_samples(samples)) {
    std::fprintf(stderr, "closed_loop_probe: cannot write %s\n", samples.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "closed_loop_probe", ros::init_options::AnonymousName);
  if (argc < 3) {
    std::fprintf(stderr, "usage: closed_loop_probe rtf SECONDS | latency PERIODS [SAMPLES.txt]\n");
    return 2;
  }
  ros::NodeHandle nh;
  const std::string mode = argv[1];
  if (mode == "rtf") return measure_rtf(nh, std::stod(argv[2]));
  if (mode == "latency") return measure_latency(nh, std::stoi(argv[2]), argc > 3 ? argv[3] : "");
  std::fprintf(stderr, "closed_loop_probe: unknown mode '%s'\n", mode.c_str());
  return 2;
}
