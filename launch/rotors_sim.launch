<!-- The simulator as RotorS's controllers expect it: RotorS's Hummingbird as
     RotorS flies it (a '+', 0.716 kg), `command/motor_speed`
     (mav_msgs/Actuators on the wire) in, `odometry` out. Start RotorS's
     lee_position_controller_node (with its own parameter files) beside it;
     docs/rotors.md says how. -->
<launch>
  <arg name="lockstep" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="paused" default="false"/>
  <arg name="output" default="screen"/>
  <include file="$(find quadrotor_sim)/launch/simulator.launch">
    <arg name="airframe" value="$(find quadrotor_sim)/config/airframes/hummingbird_plus.yaml"/>
    <arg name="rotors_topics" value="true"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="paused" value="$(arg paused)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
