<!-- The controller node itself, for sim.launch (which puts it in a namespace
     or not). Required: sim.launch passes them all. -->
<launch>
  <arg name="airframe"/>
  <arg name="controller_config"/>
  <arg name="lockstep"/>
  <arg name="auto_takeoff"/>
  <arg name="takeoff_height"/>
  <arg name="control_rate"/>
  <arg name="output"/>
  <node pkg="quadrotor_sim" type="controller_node" name="controller" output="$(arg output)" required="true">
    <param name="airframe" value="$(arg airframe)"/>
    <param name="config" value="$(arg controller_config)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="auto_takeoff" value="$(arg auto_takeoff)"/>
    <param name="takeoff_height" value="$(arg takeoff_height)"/>
    <param name="rate" value="$(arg control_rate)"/>
    <!-- rviz's 2D Nav Goal -->
    <remap from="goal" to="/move_base_simple/goal"/>
  </node>
</launch>
