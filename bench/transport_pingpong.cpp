// transport_pingpong: a bare round trip of the closed loop's message types
// between two processes, the limit the transport sets on a lockstep loop.
//   transport_pingpong pong          answers each RotorSpeeds on `ping` with an Odometry on `pong`
//   transport_pingpong ping ROUNDS   sends, waits for the answer, prints `round_trip_us_p50 X`
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "quadrotor_sim/RotorSpeeds.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "transport_pingpong", ros::init_options::AnonymousName);
  if (argc < 2) {
    std::fprintf(stderr, "usage: transport_pingpong pong | ping ROUNDS\n");
    return 2;
  }
  ros::NodeHandle nh;
  const std::string mode = argv[1];
  if (mode == "pong") {
    ros::Publisher pong = nh.advertise<nav_msgs::Odometry>("pong", 10);
    ros::Subscriber ping = nh.subscribe<quadrotor_sim::RotorSpeeds>(
        "ping", 10,
        [&](const quadrotor_sim::RotorSpeeds::ConstPtr& m) {
          nav_msgs::Odometry o;
          o.header.stamp = m->header.stamp;
          pong.publish(o);
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    ros::spin();
    return 0;
  }
  const int rounds = argc > 2 ? std::stoi(argv[2]) : 5000;
  using Clock = std::chrono::steady_clock;
  ros::Publisher ping = nh.advertise<quadrotor_sim::RotorSpeeds>("ping", 10);
  bool answered = false;
  ros::Subscriber pong = nh.subscribe<nav_msgs::Odometry>(
      "pong", 10, [&](const nav_msgs::Odometry::ConstPtr&) { answered = true; }, ros::VoidConstPtr(),
      ros::TransportHints().tcpNoDelay());
  const Clock::time_point give_up = Clock::now() + std::chrono::seconds(60);
  while (ros::ok() && (ping.getNumSubscribers() == 0 || pong.getNumPublishers() == 0)) {
    if (Clock::now() > give_up) return 1;
    ros::WallDuration(0.01).sleep();
  }
  ros::WallDuration(0.5).sleep();
  std::vector<double> rtt;
  quadrotor_sim::RotorSpeeds m;
  m.angular_velocities.assign(4, 440.0);
  for (int k = 0; k < rounds + 100 && ros::ok(); ++k) {
    answered = false;
    const Clock::time_point t0 = Clock::now();
    ping.publish(m);
    while (!answered && ros::ok()) ros::spinOnce();
    if (k >= 100) rtt.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  std::sort(rtt.begin(), rtt.end());
  std::printf("round_trip_us_p50 %.0f\n", rtt[rtt.size() / 2]);
  return 0;
}
