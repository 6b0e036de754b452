<!-- Simulator and controller in lockstep, started paused; test_levels.py
     flies every command level with the attitude law `law`. -->
<launch>
  <arg name="law"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="quadrotor_sim" type="simulator_node" name="simulator" required="true">
    <param name="lockstep" value="true"/>
    <param name="publish_clock" value="true"/>
    <param name="real_time_factor" value="3.0"/>
    <param name="start_paused" value="true"/>
  </node>
  <node pkg="quadrotor_sim" type="controller_node" name="controller" required="true">
    <param name="lockstep" value="true"/>
  </node>
  <test test-name="levels_$(arg law)" pkg="quadrotor_sim" type="test_levels.py" time-limit="400" args="$(arg law)"/>
</launch>
