// The simulator node's parameters: the World's, every vehicle's and the
// node's own, each read by its table's rows (core/config/options.hpp) and
// checked by the table's checks.
#include "quadrotor_sim/core/aero/wind.hpp"
#include "quadrotor_sim/core/runtime/worker_pool.hpp"
#include "quadrotor_sim/nodes/common/node_util.hpp"
#include "quadrotor_sim/nodes/common/param_reader.hpp"
#include "quadrotor_sim/nodes/simulator/sensor_publishers.hpp"
#include "quadrotor_sim/nodes/simulator/simulator_node.hpp"

namespace quadrotor_sim {

const std::vector<Option<SimulatorNodeOptions>>& simulator_node_option_table() {
  using O = SimulatorNodeOptions;
  using T = OptionType;
  using R = OptionRange;
  static const std::vector<Option<O>> table = {
      {"airframe", T::kText, [](O& o) -> std::string& { return o.airframe; }, "", {}, "airframe file",
       "config/airframes/hummingbird_x.yaml"},
      {"world_frame", T::kText, [](O& o) -> std::string& { return o.world_frame; }, "", {}, "world frame"},
      {"body_frame", T::kText, [](O& o) -> std::string& { return o.body_frame; }, "", {}, "body frame (one vehicle)",
       "base_link (NS/base_link)"},
      {"real_time_factor", T::kNumber, [](O& o) -> double& { return o.loop.real_time_factor; }, "", R::at_least(0.0),
       "pace; 0: as fast as possible"},
      {"publish_clock", T::kBoolean, [](O& o) -> bool& { return o.publish_clock; }, "", {},
       "own sim time and publish /clock (while no other process listens, the simulator sets its own process's "
       "sim time directly)",
       "/use_sim_time"},
      {"clock_rate", T::kNumber, [](O& o) -> double& { return o.loop.clock_rate; }, "Hz", R::positive(),
       "/clock, sim time, at most one per step; unless given, " + options_detail::default_text(kLockstepClockRate) +
           " in lockstep and odom_rate in a shard"},
      {"clock_wall_rate", T::kNumber, [](O& o) -> double& { return o.loop.clock_wall_rate; }, "Hz, wall",
       R::at_least(0.0), "faster than real time, at most this many /clock a wall second (0: no limit)"},
      {"lockstep", T::kBoolean, [](O& o) -> bool& { return o.loop.lockstep; }, "", {},
       "wait for each vehicle's command after each odometry (needs publish_clock)"},
      {"lockstep_poll", T::kNumber, [](O& o) -> double& { return o.loop.lockstep_poll; }, "s, wall", R::at_least(0.0),
       "how long a lockstep wait polls before it sleeps"},
      {"command_queue_size", T::kInteger, [](O& o) -> int& { return o.command_queue_size; }, "", R::at_least(1),
       "commands waiting before the oldest is dropped"},
      {"rotors_topics", T::kBoolean, [](O& o) -> bool& { return o.rotors_topics; }, "", {},
       "also publish odometry on RotorS's `odometry`"},
      {"start_paused", T::kBoolean, [](O& o) -> bool& { return o.start_paused; }, "", {}, "wait for `unpause`", "",
       "paused"},
      {"vehicles", T::kYaml, nullptr, "", {},
       "several vehicles: a list of {ns, airframe, initial_position, initial_yaw}", "none"},
      {"swarm_count", T::kInteger, [](O& o) -> int& { return o.swarm_count; }, "", R::at_least(0),
       "without vehicles: drones uav1 to uavN on a grid", "", "count"},
      {"swarm_spacing", T::kNumber, [](O& o) -> double& { return o.swarm_spacing; }, "m", R::positive(),
       "the swarm grid's spacing", "", "spacing"},
      {"shard_count", T::kInteger, nullptr, "", R::at_least(1),
       "one shard of a swarm of swarm_count split across this many processes", "none", "shards"},
      {"shard_index", T::kInteger, nullptr, "", R::at_least(0), "the block of the swarm this shard steps", "0",
       "shard"},
      {"shard_timeout", T::kNumber, nullptr, "s, wall", R::positive(),
       "a shard that says nothing this long is no longer waited for", "command_timeout"},
      {"shared_queue", T::kBoolean, [](O& o) -> bool& { return o.shared_queue; }, "", {},
       "as a nodelet: serve the queue the controller nodelet shares"},
  };
  return table;
}

SimulatorSetup read_simulator_setup(ParamReader& params) {
  SimulatorSetup s;
  // The node's own default: every core (any count gives the same bits).
  s.world.threads = WorkerPool::hardware_threads();
  read_options(params, world_option_table(), s.world);
  read_options(params, vehicle_option_table(), s.common);
  if (const auto wind = params.yaml("wind")) s.common.wind = parse_wind(YAML::Dump(*wind), "parameter ~wind");
  read_deprecated_imu(params, s.common.sensors);

  SimulatorNodeOptions& node = s.node;
  bool use_sim_time = false;
  ros::param::param("/use_sim_time", use_sim_time, false);
  node.publish_clock = use_sim_time;
  read_options(params, simulator_node_option_table(), node);
  if (node.airframe.empty()) node.airframe = default_airframe_path();
  LoopConfig& loop = node.loop;
  loop.command_timeout = s.common.command_timeout;
  s.shard = read_shard_config(params, s.world, loop.command_timeout);
  // A shard's /clock moves at window ends only.
  if (!params.has("clock_rate")) {
    loop.clock_rate = s.shard ? s.world.odom_rate : loop.lockstep ? kLockstepClockRate : loop.clock_rate;
  }
  loop.time_source = node.publish_clock || s.shard ? TimeSource::kOwnClock
                     : use_sim_time               ? TimeSource::kFollowClock
                                                  : TimeSource::kWallClock;
  if (loop.lockstep && loop.time_source != TimeSource::kOwnClock) {
    ROS_WARN("%s needs the simulator to own sim time (~publish_clock true, its default when "
             "/use_sim_time is true): running without lockstep",
             params.resolved("lockstep").c_str());
    loop.lockstep = false;
  }
  return s;
}

}  // namespace quadrotor_sim
