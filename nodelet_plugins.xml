<class_libraries>
  <library path="lib/libquadrotor_sim_nodelets">
    <class name="quadrotor_sim/Simulator" type="quadrotor_sim::SimulatorNodelet" base_class_type="nodelet::Nodelet">
      <description>The simulator node as a nodelet (same parameters, topics and services).</description>
    </class>
    <class name="quadrotor_sim/Controller" type="quadrotor_sim::ControllerNodelet" base_class_type="nodelet::Nodelet">
      <description>The controller node as a nodelet (same parameters, topics and services).</description>
    </class>
  </library>
  <library path="lib/libquadrotor_sim_bench_nodelets">
    <class name="quadrotor_sim/LatencyProbe" type="quadrotor_sim::bench::LatencyProbeNodelet" base_class_type="nodelet::Nodelet">
      <description>Benchmark: the command-to-odometry latency probe, in the simulator's manager.</description>
    </class>
  </library>
</class_libraries>
