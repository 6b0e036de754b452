<!-- The simulator and the controller as nodelets in one manager: messages
     between them pass by pointer. Same parameters as sim.launch's nodes. -->
<launch>
  <arg name="airframe" default="$(find quadrotor_sim)/config/airframes/hummingbird_x.yaml"/>
  <arg name="controller_config" default="$(find quadrotor_sim)/config/controller.yaml"/>
  <arg name="use_sim_time" default="true"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="lockstep" default="false"/>
  <arg name="control_rate" default="250.0"/>
  <!-- serve the controller's callbacks in the simulator's thread (no thread switch per period) -->
  <arg name="shared_queue" default="true"/>
  <arg name="output" default="screen"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="$(arg output)" required="true">
    <param name="num_worker_threads" value="1"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="simulator" args="load quadrotor_sim/Simulator manager"
        output="$(arg output)" required="true">
    <param name="airframe" value="$(arg airframe)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="odom_rate" value="$(eval arg('control_rate') if arg('lockstep') else 100.0)"/>
    <param name="shared_queue" value="$(arg shared_queue)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="controller" args="load quadrotor_sim/Controller manager"
        output="$(arg output)" required="true">
    <param name="airframe" value="$(arg airframe)"/>
    <param name="config" value="$(arg controller_config)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="rate" value="$(arg control_rate)"/>
    <param name="shared_queue" value="$(arg shared_queue)"/>
  </node>
</launch>
