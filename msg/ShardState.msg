# One shard's end of a step window, on the barrier topic (shard_barrier) of
# a swarm split across simulator processes. The protocol:
# quadrotor_sim/core/runtime/lockstep.hpp. Sent once per window, and again every
# 0.1 s of wall time while the shard waits (it is alive).
std_msgs/Header header   # stamp: sim time at the window end, step * dt
int32 shard              # the sender's index, 0 ... shards - 1
int32 shards             # K, shards in the swarm
int32 swarm              # N, vehicles in the whole swarm
int64 step               # physics steps since the start at the window end
int32 window_steps       # physics steps per window (the odometry period)
int32 first_vehicle      # swarm-wide index of the sender's first vehicle (uav<first_vehicle + 1>)
uint8[] waits_for        # per shard: 1 when the sender waits for it at the barrier
# The sender's vehicles after the window's last step, what a collision needs:
float64[] positions      # x, y, z per vehicle, world frame, m
float64[] velocities     # x, y, z per vehicle, world frame, m/s
float64[] masses         # kg per vehicle
# What the sender counted so far:
int64 reports_rejected   # reports it refused (unknown shard, wrong window, ...)
int64 timeouts           # windows it went on without a shard that said nothing
int64 collision_pairs    # touching pairs it owned (their lower-indexed vehicle is its)
float64 barrier_wait_us  # mean wall time per window it waited at the barrier, us
