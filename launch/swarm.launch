<!-- N drones (uav1 ... uavN on a grid `spacing` m apart, each with the
     topics, services and frame a lone simulator has in its namespace) in
     `shards` simulator processes, each stepping its block of them, all on
     one sim clock (the barrier: quadrotor_sim/core/runtime/lockstep.hpp), and their
     controllers as nodelets in one manager. controllers:=false starts the
     simulators alone.
     Shards on other hosts: machines:=HOST0,HOST1,... puts shard s on the
     s-th host (roslaunch <machine>, started over ssh), each host sourcing
     env_loader (a script there, such as its workspace's devel/env.sh, as
     the roslaunch docs describe). Every host needs ROS_MASTER_URI of one
     master and ROS_IP or ROS_HOSTNAME that the others can reach: README. -->
<launch>
  <arg name="count" default="10"/>
  <arg name="shards" default="1"/>
  <arg name="machines" default=""/>
  <arg name="env_loader" default=""/>
  <arg name="controllers" default="true"/>
  <arg name="lockstep" default="false"/>
  <arg name="collisions" default="false"/>
  <arg name="spacing" default="1.5"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="odom_rate" default="50.0"/>
  <arg name="imu_rate" default="0.0"/>
  <arg name="airframe" default="$(find quadrotor_sim)/config/airframes/hummingbird_x.yaml"/>
  <arg name="output" default="log"/>
  <!-- internal: which controller (index > 0) or shard (shard >= 0) this level of the recursion starts -->
  <arg name="index" default="0"/>
  <arg name="shard" default="-1"/>

  <group if="$(eval arg('index') == 0 and arg('shard') == -1)">
    <param name="/use_sim_time" value="true"/>
    <include file="$(find quadrotor_sim)/launch/swarm.launch" pass_all_args="true">
      <arg name="shard" value="0"/>
    </include>
    <node if="$(arg controllers)" pkg="nodelet" type="nodelet" name="controllers" args="manager" output="$(arg output)"/>
    <include if="$(arg controllers)" file="$(find quadrotor_sim)/launch/swarm.launch" pass_all_args="true">
      <arg name="index" value="1"/>
    </include>
  </group>

  <group if="$(eval arg('shard') &gt;= 0)">
    <machine if="$(eval arg('machines') != '')" name="shard$(arg shard)_host" default="never" env-loader="$(arg env_loader)"
             address="$(eval arg('machines').split(',')[arg('shard')].strip())"/>
    <node pkg="quadrotor_sim" type="simulator_node" name="swarm_shard$(arg shard)" output="$(arg output)"
          required="true" machine="$(eval 'shard%d_host' % arg('shard') if arg('machines') != '' else '')">
      <param name="airframe" value="$(arg airframe)"/>
      <param name="swarm_count" value="$(arg count)"/>
      <param name="swarm_spacing" value="$(arg spacing)"/>
      <param name="shard_count" value="$(arg shards)"/>
      <param name="shard_index" value="$(arg shard)"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="collisions/enabled" value="$(arg collisions)"/>
      <param name="real_time_factor" value="$(arg real_time_factor)"/>
      <param name="odom_rate" value="$(arg odom_rate)"/>
      <param name="imu_rate" value="$(arg imu_rate)"/>
      <param name="status_rate" value="1.0"/>
    </node>
    <include if="$(eval arg('shard') + 1 &lt; arg('shards'))" file="$(find quadrotor_sim)/launch/swarm.launch"
             pass_all_args="true">
      <arg name="shard" value="$(eval arg('shard') + 1)"/>
    </include>
  </group>

  <group if="$(eval arg('index') &gt; 0)">
    <node pkg="nodelet" type="nodelet" name="controller" ns="uav$(arg index)"
          args="load quadrotor_sim/Controller /controllers" output="$(arg output)">
      <param name="airframe" value="$(arg airframe)"/>
      <param name="rate" value="$(arg odom_rate)"/>
      <param name="lockstep" value="$(arg lockstep)"/>
      <param name="takeoff_height" value="$(eval 1.0 + 0.1 * (arg('index') % 5))"/>
    </node>
    <include if="$(eval arg('index') &lt; arg('count'))" file="$(find quadrotor_sim)/launch/swarm.launch" pass_all_args="true">
      <arg name="index" value="$(eval arg('index') + 1)"/>
    </include>
  </group>
</launch>
