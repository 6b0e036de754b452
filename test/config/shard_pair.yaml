# A swarm of two in two shards, one drone each, hovering with the hover
# command held (test/nodes/simulator/sim_shards.test).
swarm_count: 2
swarm_spacing: 3.0
shard_count: 2
shard_timeout: 5.0
start_at_hover: true
command_timeout: 1000.0
real_time_factor: 0.0
odom_rate: 50.0
status_rate: 10.0
collisions: {enabled: true, radius: 0.25, restitution: 0.5}
