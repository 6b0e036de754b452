<!-- The controller and the drone's drawing, for sim.launch (which puts them
     in a namespace or not). Required: sim.launch passes them all. -->
<launch>
  <arg name="airframe"/>
  <arg name="controller_config"/>
  <arg name="lockstep"/>
  <arg name="auto_takeoff"/>
  <arg name="takeoff_height"/>
  <arg name="control_rate"/>
  <arg name="output"/>
  <arg name="goal_topic" default="/move_base_simple/goal"/>
  <arg name="trail_marker" default="false"/>
  <arg name="visualizer" default="true"/>
  <node pkg="quadrotor_sim" type="controller_node" name="controller" output="$(arg output)" required="true">
    <param name="airframe" value="$(arg airframe)"/>
    <param name="config" value="$(arg controller_config)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="auto_takeoff" value="$(arg auto_takeoff)"/>
    <param name="takeoff_height" value="$(arg takeoff_height)"/>
    <param name="rate" value="$(arg control_rate)"/>
    <!-- rviz's 2D Nav Goal -->
    <remap from="goal" to="$(arg goal_topic)"/>
  </node>
  <node if="$(arg visualizer)" pkg="quadrotor_sim" type="visualizer_node" name="visualizer" output="$(arg output)">
    <param name="airframe" value="$(arg airframe)"/>
    <param name="trail_marker" value="$(arg trail_marker)"/>
  </node>
</launch>
