# Health of one controller_node, published on `controller_status` at ~status_rate.
Header header
string state            # waiting for odometry, idle on the ground, taking off, tracking, landing, landed
string level            # the level being flown: position (also taking off, landing, holding), velocity,
                        # acceleration, attitude (also roll-pitch-yawrate), rates, or trajectory (a trajectory
                        # or a path through waypoints, which enters the cascade at position with feed-forward)
uint64 thrust_limited   # commands whose collective thrust was beyond the rotors' and was limited
string[] topics         # the input topics, in the order of `rejected`
uint64[] rejected       # inputs refused on each topic (not finite, not unit, unknown frame, unsorted, ...)
