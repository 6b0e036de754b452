<!-- N drones in one simulator process (uav1 ... uavN on a grid 1.5 m apart,
     each with the topics, services and frame a lone simulator has in its
     namespace) and their controllers as nodelets in one manager.
     controllers:=false starts the simulator alone. -->
<launch>
  <arg name="count" default="10"/>
  <arg name="controllers" default="true"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="odom_rate" default="50.0"/>
  <arg name="imu_rate" default="0.0"/>
  <arg name="airframe" default="$(find quadrotor_sim)/config/airframes/hummingbird_x.yaml"/>
  <arg name="output" default="log"/>
  <!-- internal: which controller this level of the recursion starts -->
  <arg name="index" default="0"/>

  <group if="$(eval arg('index') == 0)">
    <param name="/use_sim_time" value="true"/>
    <node pkg="quadrotor_sim" type="simulator_node" name="swarm_simulator" output="$(arg output)" required="true">
      <param name="airframe" value="$(arg airframe)"/>
      <param name="swarm_count" value="$(arg count)"/>
      <param name="real_time_factor" value="$(arg real_time_factor)"/>
      <param name="odom_rate" value="$(arg odom_rate)"/>
      <param name="imu_rate" value="$(arg imu_rate)"/>
      <param name="status_rate" value="1.0"/>
    </node>
    <node if="$(arg controllers)" pkg="nodelet" type="nodelet" name="controllers" args="manager" output="$(arg output)"/>
    <include if="$(arg controllers)" file="$(find quadrotor_sim)/launch/swarm.launch" pass_all_args="true">
      <arg name="index" value="1"/>
    </include>
  </group>

  <group if="$(eval arg('index') &gt; 0)">
    <node pkg="nodelet" type="nodelet" name="controller" ns="uav$(arg index)"
          args="load quadrotor_sim/Controller /controllers" output="$(arg output)">
      <param name="airframe" value="$(arg airframe)"/>
      <param name="rate" value="$(arg odom_rate)"/>
      <param name="takeoff_height" value="$(eval 1.0 + 0.1 * (arg('index') % 5))"/>
    </node>
    <include if="$(eval arg('index') &lt; arg('count'))" file="$(find quadrotor_sim)/launch/swarm.launch" pass_all_args="true">
      <arg name="index" value="$(eval arg('index') + 1)"/>
    </include>
  </group>
</launch>
