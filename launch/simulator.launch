<!-- The simulator alone: rotor-speed commands in, odometry, TF, IMU (and
     /clock with sim time) out. Topics are relative: `ns` gives a second drone. -->
<launch>
  <arg name="airframe" default="$(find quadrotor_sim)/config/airframes/hummingbird_x.yaml"/>
  <arg name="ns" default=""/>
  <arg name="x" default="0.0"/>
  <arg name="y" default="0.0"/>
  <arg name="z" default="0.0"/>
  <arg name="yaw" default="0.0"/>
  <arg name="use_sim_time" default="true"/>
  <!-- 1: real time; 0: as fast as possible (with use_sim_time) -->
  <arg name="real_time_factor" default="1.0"/>
  <arg name="lockstep" default="false"/>
  <arg name="odom_rate" default="100.0"/>
  <!-- Hz; "": the airframe's sensors.imu.rate (200 by default); 0: no IMU -->
  <arg name="imu_rate" default=""/>
  <!-- false: every sensor exact (no noise, no bias); "": as the airframe says -->
  <arg name="sensors_noise" default=""/>
  <arg name="dt" default="0.001"/>
  <arg name="command_timeout" default="0.5"/>
  <!-- true: wait for the `unpause` service before sim time starts -->
  <arg name="paused" default="false"/>
  <!-- own sim time and publish /clock (default: with sim time) -->
  <arg name="publish_clock" default="$(arg use_sim_time)"/>
  <arg name="output" default="screen"/>
  <!-- true: odometry also on RotorS's `odometry` (RotorS's controllers run unchanged) -->
  <arg name="rotors_topics" default="false"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <!-- A <group> cannot have an empty ns: two ways in, one node definition. -->
  <group if="$(eval ns != '')">
    <group ns="$(arg ns)">
      <include file="$(find quadrotor_sim)/launch/include/simulator_node.launch.xml" pass_all_args="true"/>
    </group>
  </group>
  <group unless="$(eval ns != '')">
    <include file="$(find quadrotor_sim)/launch/include/simulator_node.launch.xml" pass_all_args="true"/>
  </group>
</launch>
