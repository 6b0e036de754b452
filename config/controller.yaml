# Gains and limits of the cascade controller (controller_node, and the control
# library's tests). Lists are [x, y, z] in world axes for position and
# velocity, [roll, pitch, yaw] in body axes for attitude and rates. Every key
# is required, an unknown or repeated key is an error, and every value must
# lie in its range; names, units and ranges are those of the table
# include/quadrotor_sim/control/controller_keys.def. The node can retune each
# value at run time through dynamic_reconfigure, as the key with '_' for '.'
# and the axis appended: velocity.p [x, y, z] is velocity_p_x, velocity_p_y,
# velocity_p_z; limits.max_tilt_deg is limits_max_tilt_deg.

position:
  p: [1.2, 1.2, 1.5]          # 1/s: position error -> velocity command
velocity:
  p: [3.0, 3.0, 4.0]          # 1/s: velocity error -> acceleration
  i: [2.0, 2.0, 2.0]          # 1/s^2
  d: [0.0, 0.0, 0.0]          # s: on the measured acceleration (unused at 0)
  i_limit: [5.0, 5.0, 5.0]    # m/s^2: most the integral may add
attitude:
  p: [8.0, 8.0, 3.0]          # 1/s: rotation error (rad) -> body rate (tilt first: README)
rate:
  p: [20.0, 20.0, 8.0]        # 1/s: body-rate error -> angular acceleration
  i: [5.0, 5.0, 2.0]          # 1/s^2
  d: [0.0, 0.0, 0.0]          # s
  i_limit: [10.0, 10.0, 5.0]  # rad/s^2
limits:
  max_tilt_deg: 35.0          # deg, below 90
  max_speed_xy: 3.0           # m/s
  max_speed_z: 1.5            # m/s
  max_acceleration: 6.0       # m/s^2
  max_rate_deg: [220.0, 220.0, 120.0]   # deg/s, roll pitch yaw
gravity_feedforward: true
