// The simulator node's parameters of the world and of its loop.
#include "quadrotor_sim/core/runtime/worker_pool.hpp"
#include "quadrotor_sim/nodes/common/param_reader.hpp"
#include "quadrotor_sim/nodes/simulator/simulator_node.hpp"

namespace quadrotor_sim {

WorldOptions read_world_options(ParamReader& params) {
  WorldOptions world;
  world.dt = params.positive("dt", 0.001);
  world.odom_rate = params.positive("odom_rate", 100.0);
  // Overrides each airframe's sensors.imu.rate when given; 0: no IMU.
  world.imu_rate = params.has("imu_rate") ? params.non_negative("imu_rate", 0.0) : -1.0;
  world.status_rate = params.positive("status_rate", 10.0);
  // Any count gives the same bits; on two cores two step 1.3 times the drones of one.
  world.threads = params.integer("threads", WorkerPool::hardware_threads(), 1);
  world.collisions = params.boolean("collisions/enabled", false);
  world.spheres.radius = params.number("collisions/radius", 0.25);
  world.spheres.restitution = params.number("collisions/restitution", 0.5);
  return world;
}

LoopConfig read_loop_config(ParamReader& params, WorldOptions& world, std::optional<ShardConfig>& shard) {
  LoopConfig loop;
  loop.lockstep = params.boolean("lockstep", false);
  loop.lockstep_poll = params.non_negative("lockstep_poll", 0.002);
  loop.command_timeout = params.positive("command_timeout", 0.5);
  shard = read_shard_config(params, world, loop.command_timeout);
  // In lockstep a controller acts on the odometry's stamps, not on /clock,
  // and every /clock message wakes every node: 50 Hz of sim time is enough.
  // A shard's /clock moves at window ends only.
  loop.clock_rate = params.positive("clock_rate", shard ? world.odom_rate : loop.lockstep ? 50.0 : 1000.0);
  loop.clock_wall_rate = params.non_negative("clock_wall_rate", 1000.0);
  loop.real_time_factor = params.non_negative("real_time_factor", 1.0);  // 0: as fast as possible
  bool use_sim_time = false;
  ros::param::param("/use_sim_time", use_sim_time, false);
  const bool publish_clock = params.boolean("publish_clock", use_sim_time);
  loop.time_source = publish_clock || shard ? TimeSource::kOwnClock
                     : use_sim_time         ? TimeSource::kFollowClock
                                            : TimeSource::kWallClock;
  if (loop.lockstep && loop.time_source != TimeSource::kOwnClock) {
    ROS_WARN("%s needs the simulator to own sim time (~publish_clock true, its default when "
             "/use_sim_time is true): running without lockstep",
             params.resolved("lockstep").c_str());
    loop.lockstep = false;
  }
  return loop;
}

}  // namespace quadrotor_sim
