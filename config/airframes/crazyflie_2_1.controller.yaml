# Controller gains for crazyflie_2_1.yaml (controller_node reads this file
# with that airframe: docs/controller_gains.md, "An airframe's own gains").
# Keys, units and ranges: config/controller.yaml and
# include/quadrotor_sim/control/controller_keys.def.
#
# The Crazyflie's motors lag 0.145 s (crazyflow's identified rotor model):
# config/controller.yaml's rate loop (20 1/s) and attitude loop (8 1/s)
# ring up against it. Here the rate loop is 10 1/s and the attitude loop
# 4.5 1/s in roll and pitch, the velocity loop 2 1/s, the position loop
# 1 1/s (1.5 1/s and 4 1/s along z); the geometric law's gains are the same
# loops' (k_x = velocity.p position.p, k_v = velocity.p, k_R = rate.p
# attitude.p, k_Omega = rate.p). test/control/test_airframes.cpp flies them
# through 2 m steps: within 5 cm and 5 cm/s 8 s after each, tilting under
# 40 deg.

position:
  p: [1.0, 1.0, 1.5]          # 1/s: position error -> velocity command
velocity:
  p: [2.0, 2.0, 4.0]          # 1/s: velocity error -> acceleration
  i: [0.3, 0.3, 1.0]          # 1/s^2
  d: [0.0, 0.0, 0.0]          # s: on the measured acceleration (unused at 0)
  i_limit: [5.0, 5.0, 5.0]    # m/s^2: most the integral may add
attitude:
  p: [4.5, 4.5, 1.5]          # 1/s: rotation error (rad) -> body rate (tilt first: README)
rate:
  p: [10.0, 10.0, 4.0]        # 1/s: body-rate error -> angular acceleration
  i: [1.0, 1.0, 0.5]          # 1/s^2
  d: [0.0, 0.0, 0.0]          # s
  i_limit: [10.0, 10.0, 5.0]  # rad/s^2
limits:
  max_tilt_deg: 35.0          # deg, below 90
  max_speed_xy: 3.0           # m/s
  max_speed_z: 1.5            # m/s
  max_acceleration: 6.0       # m/s^2
  max_rate_deg: [220.0, 220.0, 120.0]   # deg/s, roll pitch yaw
# The geometric tracking law on SE(3) (Lee, Leok and McClamroch 2010), the
# alternative to the cascade above for position and velocity references;
# the mixer is shared, lower references fly the shared stages. Gains per kg
# of mass and per kg m^2 of inertia about each axis.
geometric:
  k_x: [2.0, 2.0, 6.0]        # 1/s^2 (N/m per kg): position error e_x -> force
  k_v: [2.0, 2.0, 4.0]        # 1/s (N s/m per kg): velocity error e_v -> force
  k_i: [0.3, 0.3, 1.0]        # 1/s^2 (N/m per kg): integral of e_v + (k_x / k_v) e_x
  i_limit: [5.0, 5.0, 5.0]    # m/s^2: most the integral may add
  k_R: [45.0, 45.0, 6.0]   # 1/s^2 (N m/rad per kg m^2): attitude error e_R -> moment
  k_Omega: [10.0, 10.0, 4.0]  # 1/s (N m s/rad per kg m^2): body-rate error e_Omega -> moment
geometric_law: false          # true: position and velocity references fly the geometric law
gravity_feedforward: true

# The flight manager's thresholds. controller_node's private parameters of
# the same names (~takeoff_height, ~land_speed, ...) override them.
flight:
  auto_takeoff: true           # take off on the first odometry
  takeoff_height: 1.0          # m above where the take-off starts
  takeoff_tolerance: 0.1       # m: this close to the take-off height, tracking begins
  takeoff_timeout: 10.0        # s: tracking begins then anyway, with a warning
  land_speed: 0.5              # m/s of the landing descent
  landing_depth: 0.5           # m below the ground the descending setpoint may go
  touchdown_time: 0.5          # s on the ground before the rotors stop
  ground_height_margin: 0.02   # m above the ground that count as on it
  ground_speed_margin: 0.05    # m/s of vertical speed that count as still
  odom_timeout: 0.5            # s (sim time) without odometry before commanding stops
  velocity_timeout: 0.5        # s without a velocity command before holding position
  acceleration_timeout: 0.5    # s without an acceleration command before holding position
  attitude_timeout: 0.5        # s without an attitude command before holding position
  rates_timeout: 0.5           # s without a body-rate command before holding position
  trajectory_timeout: 0.5      # s after a trajectory's last point before holding position
  waypoint_speed: 1.0          # m/s: the most a path planned through waypoints flies
  waypoint_acceleration: 1.0   # m/s^2: the most a path planned through waypoints accelerates
