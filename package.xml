<?xml version="1.0"?>
<package format="3">
  <name>quadrotor_sim</name>
  <version>0.1.0</version>
  <description>
    A quadrotor simulator: a ROS-free physics core (quaternion attitude,
    body-frame Newton-Euler with drag, rotor allocation from geometry, RK4),
    an offline runner, and the ROS nodes, launch files and tests around it.
  </description>
  <maintainer email="maintainers@quadrotor-sim.org">quadrotor_sim maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <!-- quadrotor_sim.core, the Python module (src/python) -->
  <build_depend>pybind11-dev</build_depend>
  <build_depend>python3-dev</build_depend>
  <depend>dynamic_reconfigure</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>rosgraph_msgs</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>geographiclib</depend>
  <!-- the world's obstacles (core/geometry): Embree 3 casts the rays, Assimp reads
       meshes, OctoMap octomaps -->
  <depend>embree</depend>
  <depend>assimp</depend>
  <depend>liboctomap-dev</depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>tf2_py</exec_depend>
  <exec_depend>rviz</exec_depend>
  <depend>rosbag</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>xvfb</test_depend>
  <test_depend>imagemagick</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
