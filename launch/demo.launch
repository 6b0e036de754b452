<!-- The demo: take off, fly a square facing the way it flies, land, and exit
     with a one-line summary. rviz:=false runs it headless; with
     real_time_factor:=0 it takes a few seconds of wall time. When the mission
     is done, demo_mission ends the launch as Ctrl-C does (exit code 0); it is
     required, so a mission that fails ends the launch as well. -->
<launch>
  <arg name="rviz" default="true"/>
  <arg name="mission" default="square"/>
  <arg name="real_time_factor" default="1.0"/>
  <!-- lockstep: the controller keeps up at any real-time factor -->
  <arg name="lockstep" default="true"/>
  <arg name="airframe" default="$(find quadrotor_sim)/config/airframes/hummingbird_x.yaml"/>
  <!-- write the flight as CSV here (empty: do not) -->
  <arg name="csv" default=""/>
  <arg name="output" default="log"/>

  <include file="$(find quadrotor_sim)/launch/sim.launch">
    <arg name="airframe" value="$(arg airframe)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <node pkg="quadrotor_sim" type="demo_mission.py" name="demo_mission" output="screen" required="true">
    <param name="mission" value="$(arg mission)"/>
    <param name="csv" value="$(arg csv)"/>
  </node>
</launch>
