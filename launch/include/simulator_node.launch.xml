<!-- The simulator node itself, for simulator.launch (which puts it in a
     namespace or not); all its args come from there. -->
<launch>
  <!-- Required: simulator.launch passes them all. -->
  <arg name="airframe"/>
  <arg name="ns"/>
  <arg name="x"/>
  <arg name="y"/>
  <arg name="z"/>
  <arg name="yaw"/>
  <arg name="use_sim_time"/>
  <arg name="real_time_factor"/>
  <arg name="lockstep"/>
  <arg name="odom_rate"/>
  <arg name="imu_rate"/>
  <arg name="sensors_noise" default=""/>
  <arg name="dt"/>
  <arg name="command_timeout"/>
  <arg name="paused"/>
  <arg name="publish_clock"/>
  <arg name="output"/>
  <!-- Optional: RotorS's topic names too (`odometry` out; `command/motor_speed` is always in). -->
  <arg name="rotors_topics" default="false"/>

  <node pkg="quadrotor_sim" type="simulator_node" name="simulator" output="$(arg output)" required="true">
    <param name="airframe" value="$(arg airframe)"/>
    <rosparam param="initial_position" subst_value="true">[$(arg x), $(arg y), $(arg z)]</rosparam>
    <param name="initial_yaw" value="$(arg yaw)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="odom_rate" value="$(arg odom_rate)"/>
    <param if="$(eval arg('imu_rate') != '')" name="imu_rate" value="$(arg imu_rate)"/>
    <param if="$(eval arg('sensors_noise') != '')" name="sensors_noise" value="$(arg sensors_noise)"/>
    <param name="dt" value="$(arg dt)"/>
    <param name="command_timeout" value="$(arg command_timeout)"/>
    <param name="start_paused" value="$(arg paused)"/>
    <param name="publish_clock" value="$(arg publish_clock)"/>
    <param name="rotors_topics" value="$(arg rotors_topics)"/>
  </node>
</launch>
