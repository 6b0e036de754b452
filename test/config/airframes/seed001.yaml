# A frozen copy of config/airframes/seed001.yaml, kept with the tests: the recorded
# flights of test/config/flights/ were flown on it, so later changes to the
# shipped file do not move them.
#
# The airframe of seed 001 (table 1), with its rotor numbering and spins.
#
# Table 1 gives I_xx = I_yy = 4.856e-3, I_zz = 8.801e-3 kg m^2, alpha = pi/4,
# l = 0.225 m, b = 2.980e-6 N s^2/rad^2, k = 1.140e-7 N m s^2/rad^2. Its
# eq. (13) fixes the layout:
#   tau_x = b l sin(alpha) (-O1^2 + O2^2 + O3^2 - O4^2)  -> rotors 2, 3 on +y (left)
#   tau_y = b l cos(alpha) (-O1^2 - O2^2 + O3^2 + O4^2)  -> rotors 1, 2 on +x (front)
#   tau_z = k (O1^2 - O2^2 + O3^2 - O4^2)                -> rotors 1, 3 spin cw
# so rotor 1 is front-right, 2 front-left, 3 rear-left, 4 rear-right, at
# l cos(alpha) = l sin(alpha) = 0.1591 m along each axis.
#
# The seed gives no mass. We use 0.468 kg, the mass that T. Luukkonen,
# "Modelling and control of quadcopter" (Aalto University, 2011) gives with
# this same set of l, b, k and inertia. Speed limits and the motor time
# constant are not in the seed either: 0 to 1200 rad/s and 0.05 s are ours.
# Hover: sqrt(m g / (4 b)) = 620.6 rad/s.
mass: 0.468
inertia: [4.856e-3, 4.856e-3, 8.801e-3]
gravity: 9.81
rotors:
  thrust_coefficient: 2.980e-6
  torque_coefficient: 1.140e-7
  time_constant: 0.05
  min_speed: 0.0
  max_speed: 1200.0
  layout:
    - {position: [ 0.1591, -0.1591, 0.0], spin: cw}    # 1 front-right
    - {position: [ 0.1591,  0.1591, 0.0], spin: ccw}   # 2 front-left
    - {position: [-0.1591,  0.1591, 0.0], spin: cw}    # 3 rear-left
    - {position: [-0.1591, -0.1591, 0.0], spin: ccw}   # 4 rear-right
