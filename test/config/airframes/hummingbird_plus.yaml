# A frozen copy of config/airframes/hummingbird_plus.yaml, kept with the tests: the recorded
# flights of test/config/flights/ were flown on it, so later changes to the
# shipped file do not move them.
#
# The AscTec Hummingbird as the RotorS simulator flies it: a "+", with
# RotorS's rotor order, positions and spins, so that RotorS's own
# controllers (lee_position_controller_node with RotorS's hummingbird.yaml)
# command it unchanged on command/motor_speed.
#
# Source: ethz-asl/rotors_simulator, rotors_description/urdf/hummingbird.xacro
# (the model) and rotors_gazebo/resource/hummingbird.yaml (what its
# controllers assume). Mass 0.716 kg, the total of RotorS's model: its body
# of 0.68 kg and four rotors of 0.009 kg (the controllers' file says 0.716).
# Inertia, rotor coefficients, time constant, speed range and rotor inertia
# as in hummingbird_x.yaml (the same machine, the same figures).
#
# Rotor order: RotorS's motor_number, which is its command order (RotorS
# counts from 0; here the same rotors are 1 to 4, as set_rotor_efficiency
# numbers them):
#   0 "front" at (+0.17, 0), 1 "left" at (0, +0.17), 2 "back" at (-0.17, 0),
#   3 "right" at (0, -0.17); arm 0.17 m on the body axes. RotorS mounts its
#   rotors 0.01 m above the body origin; with the thrust along body z that
#   height gives no moment, so here they sit at z = 0 as in hummingbird_x.
#
# Spins: RotorS's body frame is x forward, y left, z up, as ours is, and
# both name a spin as seen from above (from body +z), the rotor turning
# about +z for ccw. The xacro gives front and back "cw", left and right
# "ccw"; its controllers' file says the same with `direction` -1 (cw) and
# +1 (ccw), and RotorS's motor model applies the air's reaction torque
# -direction c_m F about z (c_m = 0.016 m, F the rotor's thrust), as ours
# does for cw/ccw. So RotorS's
# direction -1 is our cw, +1 our ccw, in the same order.
#
# Hover: Omega = sqrt(m g / (4 k_f)) = 453.2 rad/s, 54 % of the maximum.
mass: 0.716
inertia: [0.007, 0.007, 0.012]
gravity: 9.81
ground: {enabled: true, height: 0.0}
rotors:
  thrust_coefficient: 8.54858e-6   # k_f, N/(rad/s)^2
  torque_coefficient: 1.3677728e-7 # k_m = 0.016 m * k_f, N m/(rad/s)^2
  time_constant: 0.0125            # tau_m, s
  min_speed: 0.0                   # rad/s
  max_speed: 838.0                 # rad/s
  inertia: 7.67e-6                 # J_r, kg m^2 (see hummingbird_x.yaml)
  layout:
    - {position: [ 0.17,  0.0,  0.0], spin: cw}    # 1: RotorS's 0, front (direction -1)
    - {position: [ 0.0,   0.17, 0.0], spin: ccw}   # 2: RotorS's 1, left  (+1)
    - {position: [-0.17,  0.0,  0.0], spin: cw}    # 3: RotorS's 2, back  (-1)
    - {position: [ 0.0,  -0.17, 0.0], spin: ccw}   # 4: RotorS's 3, right (+1)
# Rotor drag, RotorS's rotor_drag_coefficient 8.06428e-5 N/((m/s)(rad/s))
# (rotors_description/urdf/hummingbird.xacro): each rotor's hub feels
# -Omega k v_perp, its air velocity in the rotor plane, as RotorS's motor
# model applies it; none along the spin axis.
aerodynamics:
  rotor_drag: [8.06428e-5, 8.06428e-5, 0.0]  # [k_d, k_d, k_z], N/((m/s)(rad/s))
