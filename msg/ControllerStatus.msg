# Health of one controller_node, published on `controller_status` at ~status_rate.
Header header
string state            # waiting for odometry, idle on the ground, taking off, tracking, landing, landed
string level            # where commands enter the cascade: position, velocity, acceleration, attitude, rates
uint64 thrust_limited   # commands whose collective thrust was beyond the rotors' and was limited
string[] topics         # the input topics, in the order of `rejected`
uint64[] rejected       # inputs refused on each topic (not finite, not unit, unknown frame, unsorted, ...)
