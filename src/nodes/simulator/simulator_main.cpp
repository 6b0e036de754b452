// simulator_node: rotor-speed commands in; odometry, TF, IMU and sim time out.
#include <ros/ros.h>

#include <exception>

#include "quadrotor_sim/core/dynamics/airframe.hpp"
#include "quadrotor_sim/nodes/simulator/simulator_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "simulator");
  ros::NodeHandle nh, pnh("~");
  try {
    quadrotor_sim::SimulatorNode node(nh, pnh);
    node.run();
  } catch (const quadrotor_sim::AirframeError& e) {
    ROS_FATAL("cannot load the airframe: %s", e.what());
    return 1;
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}
