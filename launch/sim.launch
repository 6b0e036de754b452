<!-- The simulator, the controller, the drone's drawing and rviz: the drone
     takes off when this starts. rviz's 2D Nav Goal (/move_base_simple/goal)
     flies it to that x, y and heading. rviz:=false for headless machines. -->
<launch>
  <arg name="airframe" default="$(find quadrotor_sim)/config/airframes/hummingbird_x.yaml"/>
  <arg name="controller_config" default="$(find quadrotor_sim)/config/controller.yaml"/>
  <arg name="ns" default=""/>
  <arg name="x" default="0.0"/>
  <arg name="y" default="0.0"/>
  <arg name="z" default="0.0"/>
  <arg name="yaw" default="0.0"/>
  <arg name="use_sim_time" default="true"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="lockstep" default="false"/>
  <arg name="auto_takeoff" default="true"/>
  <arg name="takeoff_height" default="1.0"/>
  <arg name="control_rate" default="250.0"/>
  <arg name="paused" default="false"/>
  <arg name="rviz" default="true"/>
  <!-- draw the drone (visualizer_node); false for benchmarks -->
  <arg name="visualizer" default="true"/>
  <!-- for several drones: which drone owns /clock, where its goals come from -->
  <arg name="publish_clock" default="$(arg use_sim_time)"/>
  <arg name="goal_topic" default="/move_base_simple/goal"/>
  <arg name="trail_marker" default="false"/>
  <arg name="rviz_config" default="$(find quadrotor_sim)/rviz/quadrotor.rviz"/>
  <arg name="output" default="screen"/>

  <!-- In lockstep the controller answers each odometry: odometry at the control rate. -->
  <include file="$(find quadrotor_sim)/launch/simulator.launch">
    <arg name="airframe" value="$(arg airframe)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="z" value="$(arg z)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="use_sim_time" value="$(arg use_sim_time)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="odom_rate" value="$(eval arg('control_rate') if arg('lockstep') else 100.0)"/>
    <arg name="paused" value="$(arg paused)"/>
    <arg name="publish_clock" value="$(arg publish_clock)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <group if="$(eval ns != '')">
    <group ns="$(arg ns)">
      <include file="$(find quadrotor_sim)/launch/include/controller_node.launch.xml" pass_all_args="true"/>
    </group>
  </group>
  <group unless="$(eval ns != '')">
    <include file="$(find quadrotor_sim)/launch/include/controller_node.launch.xml" pass_all_args="true"/>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)" output="log"/>
</launch>
