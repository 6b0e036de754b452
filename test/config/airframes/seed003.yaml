# A frozen copy of config/airframes/seed003.yaml, kept with the tests: the recorded
# flights of test/config/flights/ were flown on it, so later changes to the
# shipped file do not move them.
#
# The rotor layout of seed 003 (X quad, mixing matrix T), on the default
# airframe's physical figures (hummingbird_x.yaml), so only the numbering and
# the spins differ.
#
# Seed 003 writes gravity in the body frame as (g sin(theta),
# -g cos(theta) sin(phi), -g cos(theta) cos(phi)) = R^T (0, 0, -g): its z
# axis points up, as in FLU. Reading its matrix in that frame, with the torque
# of rotor i at r_i = (x_i, y_i) being (y_i F_i, -x_i F_i):
#   tau_phi   = L/sqrt(2) ( F1 - F2 - F3 + F4)  -> rotors 1, 4 on +y (left)
#   tau_theta = L/sqrt(2) (-F1 - F2 + F3 + F4)  -> rotors 1, 2 on +x (front)
#   tau_psi   = tau1 - tau2 + tau3 - tau4      -> rotors 1, 3 react +z: spin cw
# so rotor 1 is front-left, 2 front-right, 3 rear-right, 4 rear-left.
# (Read in an FRD frame the same matrix would put 1, 2 at the rear: the seed
# does not say, its gravity term decides.) L = 0.17 m, L/sqrt(2) = 0.1202 m.
mass: 0.68
inertia: [0.007, 0.007, 0.012]
gravity: 9.81
rotors:
  thrust_coefficient: 8.54858e-6   # b_p
  torque_coefficient: 1.3677728e-7 # d_p
  time_constant: 0.0125
  min_speed: 0.0
  max_speed: 838.0
  inertia: 7.67e-6                 # J_r
  layout:
    - {position: [ 0.1202,  0.1202, 0.0], spin: cw}    # 1 front-left
    - {position: [ 0.1202, -0.1202, 0.0], spin: ccw}   # 2 front-right
    - {position: [-0.1202, -0.1202, 0.0], spin: cw}    # 3 rear-right
    - {position: [-0.1202,  0.1202, 0.0], spin: ccw}   # 4 rear-left
