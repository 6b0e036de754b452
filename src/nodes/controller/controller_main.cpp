// controller_node: odometry in, rotor-speed commands out; flies to poses.
#include <ros/ros.h>

#include <exception>

#include "quadrotor_sim/nodes/controller/controller_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "controller");
  ros::NodeHandle nh, pnh("~");
  try {
    quadrotor_sim::ControllerNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}
