# Health of one simulated vehicle, published on `status`.
Header header
string vehicle              # the vehicle's namespace ("" for the node's own)
float64 sim_time            # s
float64 real_time_factor    # simulated seconds per wall second, measured over about 1 s of wall time
uint64 steps                # physics steps taken
uint64 commands_received    # rotor-speed commands accepted
uint64 commands_rejected    # rejected whole: wrong length, NaN or Inf
uint64 commands_clamped     # accepted with speeds limited to [min_speed, max_speed]
uint64 command_timeouts     # times the rotors were spun down for want of commands
uint64 inputs_rejected      # wind, pose, wrench and efficiency requests refused
uint64 non_finite_resets    # times a non-finite state forced a reset
uint64 collisions           # contacts with other vehicles (~collisions/enabled) and with the world's shapes
uint64 crashes              # impacts at or above the world's crash_speed
bool rotors_timed_out       # true while spun down for want of commands
bool on_ground
bool crashed                # crashed into the world: rotors stopped until `reset`
