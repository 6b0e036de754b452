<!-- The controller node and the drone's drawing (visualizer_node), the one
     definition every launch file includes (pass_all_args="true"): each of
     their parameters is an argument here, and each launch file that starts
     them declares them too (roslaunch cannot share <arg> declarations), so
     that none is dropped silently. An empty value leaves the parameter
     unset: the node's own default, or the controller file's flight: value,
     applies (docs/launch_args.md). The nodes start with clear_params. -->
<launch>
  <!-- How they start: in a namespace or not, the controller as a node or a nodelet. -->
  <arg name="ns" default=""/>
  <!-- a nodelet manager's name: load the controller there as quadrotor_sim/Controller -->
  <arg name="nodelet_manager" default=""/>
  <arg name="node_required" default="true"/>
  <arg name="output"/>
  <!-- where the controller's `goal` comes from (rviz's 2D Nav Goal) -->
  <arg name="goal_topic"/>
  <arg name="visualizer"/>

  <!-- The controller's parameters (required: every launch file passes them all). -->
  <arg name="airframe"/>
  <arg name="controller_config"/>
  <arg name="lockstep"/>
  <arg name="control_rate"/>
  <arg name="controller_status_rate"/>
  <arg name="world_frame"/>
  <arg name="body_frame"/>
  <arg name="heading_frame"/>
  <arg name="setpoints"/>
  <arg name="shared_queue"/>
  <!-- the flight manager's thresholds: they override the controller file's flight: section -->
  <arg name="auto_takeoff"/>
  <arg name="takeoff_height"/>
  <arg name="takeoff_tolerance"/>
  <arg name="takeoff_timeout"/>
  <arg name="land_speed"/>
  <arg name="landing_depth"/>
  <arg name="touchdown_time"/>
  <arg name="ground_height_margin"/>
  <arg name="ground_speed_margin"/>
  <arg name="odom_timeout"/>
  <arg name="velocity_timeout"/>
  <arg name="acceleration_timeout"/>
  <arg name="attitude_timeout"/>
  <arg name="rates_timeout"/>
  <arg name="trajectory_timeout"/>
  <arg name="waypoint_speed"/>
  <arg name="waypoint_acceleration"/>
  <!-- The visualizer's. -->
  <arg name="trail_marker"/>
  <arg name="trail_length"/>
  <arg name="blade_slowdown"/>

  <!-- A <group> cannot have an empty ns: in a namespace, this file again inside one. -->
  <group if="$(eval ns != '')">
    <group ns="$(arg ns)">
      <include file="$(find quadrotor_sim)/launch/include/controller_node.launch.xml" pass_all_args="true">
        <arg name="ns" value=""/>
      </include>
    </group>
  </group>

  <group unless="$(eval ns != '')">
    <node name="controller" output="$(arg output)" required="$(arg node_required)" clear_params="true"
          pkg="$(eval 'nodelet' if nodelet_manager else 'quadrotor_sim')"
          type="$(eval 'nodelet' if nodelet_manager else 'controller_node')"
          args="$(eval 'load quadrotor_sim/Controller ' + nodelet_manager if nodelet_manager else '')">
      <param name="airframe" value="$(arg airframe)"/>
      <param if="$(eval controller_config != '')" name="config" value="$(arg controller_config)"/>
      <param if="$(eval lockstep != '')" name="lockstep" value="$(arg lockstep)"/>
      <param if="$(eval control_rate != '')" name="rate" value="$(arg control_rate)"/>
      <param if="$(eval controller_status_rate != '')" name="status_rate" value="$(arg controller_status_rate)"/>
      <param if="$(eval world_frame != '')" name="world_frame" value="$(arg world_frame)"/>
      <param if="$(eval body_frame != '')" name="body_frame" value="$(arg body_frame)"/>
      <param if="$(eval heading_frame != '')" name="heading_frame" value="$(arg heading_frame)"/>
      <param if="$(eval setpoints != '')" name="setpoints" value="$(arg setpoints)"/>
      <param if="$(eval shared_queue != '')" name="shared_queue" value="$(arg shared_queue)"/>
      <param if="$(eval auto_takeoff != '')" name="auto_takeoff" value="$(arg auto_takeoff)"/>
      <param if="$(eval takeoff_height != '')" name="takeoff_height" value="$(arg takeoff_height)"/>
      <param if="$(eval takeoff_tolerance != '')" name="takeoff_tolerance" value="$(arg takeoff_tolerance)"/>
      <param if="$(eval takeoff_timeout != '')" name="takeoff_timeout" value="$(arg takeoff_timeout)"/>
      <param if="$(eval land_speed != '')" name="land_speed" value="$(arg land_speed)"/>
      <param if="$(eval landing_depth != '')" name="landing_depth" value="$(arg landing_depth)"/>
      <param if="$(eval touchdown_time != '')" name="touchdown_time" value="$(arg touchdown_time)"/>
      <param if="$(eval ground_height_margin != '')" name="ground_height_margin" value="$(arg ground_height_margin)"/>
      <param if="$(eval ground_speed_margin != '')" name="ground_speed_margin" value="$(arg ground_speed_margin)"/>
      <param if="$(eval odom_timeout != '')" name="odom_timeout" value="$(arg odom_timeout)"/>
      <param if="$(eval velocity_timeout != '')" name="velocity_timeout" value="$(arg velocity_timeout)"/>
      <param if="$(eval acceleration_timeout != '')" name="acceleration_timeout" value="$(arg acceleration_timeout)"/>
      <param if="$(eval attitude_timeout != '')" name="attitude_timeout" value="$(arg attitude_timeout)"/>
      <param if="$(eval rates_timeout != '')" name="rates_timeout" value="$(arg rates_timeout)"/>
      <param if="$(eval trajectory_timeout != '')" name="trajectory_timeout" value="$(arg trajectory_timeout)"/>
      <param if="$(eval waypoint_speed != '')" name="waypoint_speed" value="$(arg waypoint_speed)"/>
      <param if="$(eval waypoint_acceleration != '')" name="waypoint_acceleration" value="$(arg waypoint_acceleration)"/>
      <remap from="goal" to="$(arg goal_topic)"/>
    </node>
    <node if="$(arg visualizer)" pkg="quadrotor_sim" type="visualizer_node" name="visualizer" output="$(arg output)"
          clear_params="true">
      <param name="airframe" value="$(arg airframe)"/>
      <param if="$(eval world_frame != '')" name="world_frame" value="$(arg world_frame)"/>
      <param if="$(eval body_frame != '')" name="body_frame" value="$(arg body_frame)"/>
      <param if="$(eval trail_marker != '')" name="trail_marker" value="$(arg trail_marker)"/>
      <param if="$(eval trail_length != '')" name="trail_length" value="$(arg trail_length)"/>
      <param if="$(eval blade_slowdown != '')" name="blade_slowdown" value="$(arg blade_slowdown)"/>
    </node>
  </group>
</launch>
