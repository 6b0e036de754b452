<!-- Several drones, each in its own namespace (uav1, uav2, ...) with its own
     simulator, controller and drawing, frames uav1/base_link, ..., started
     1.5 m apart along x. uav1's simulator owns /clock, the others follow it.
     One rviz shows them all, with a 2D Nav Goal tool for each drone, in
     order (/uavN/goal): scripts/multi_rviz.py writes its configuration for
     `count` at launch time. The launch file includes itself once per drone. -->
<launch>
  <arg name="count" default="3"/>
  <arg name="rviz" default="true"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="airframe" default="$(find quadrotor_sim)/config/airframes/hummingbird_x.yaml"/>
  <arg name="output" default="log"/>
  <!-- internal: which drone this level of the recursion starts -->
  <arg name="index" default="1"/>

  <include file="$(find quadrotor_sim)/launch/sim.launch">
    <arg name="ns" value="uav$(arg index)"/>
    <arg name="x" value="$(eval 1.5 * (arg('index') - 1))"/>
    <arg name="airframe" value="$(arg airframe)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="publish_clock" value="$(eval arg('index') == 1)"/>
    <arg name="goal_topic" value="goal"/>
    <arg name="trail_marker" value="true"/>
    <arg name="rviz" value="false"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <include if="$(eval arg('index') &lt; arg('count'))" file="$(find quadrotor_sim)/launch/multi.launch">
    <arg name="count" value="$(arg count)"/>
    <arg name="index" value="$(eval arg('index') + 1)"/>
    <arg name="rviz" value="false"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="airframe" value="$(arg airframe)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <!-- One goal tool for each drone: multi_rviz.py writes the configuration and starts rviz. -->
  <node if="$(eval arg('rviz') and arg('index') == 1)" pkg="quadrotor_sim" type="multi_rviz.py" name="rviz"
        args="$(arg count)" output="log"/>
</launch>
