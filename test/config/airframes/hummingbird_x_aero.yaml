# A frozen copy of config/airframes/hummingbird_x_aero.yaml, kept with the tests: the recorded
# flights of test/config/flights/ were flown on it, so later changes to the
# shipped file do not move them.
#
# The default airframe (hummingbird_x.yaml, whose figures and sources are
# below) with every aerodynamic term on: rotor drag, translational lift,
# blade flapping, parasitic drag, ground effect, the rotors' spin-up
# reaction torque and a slower spin-down. docs/physics.md "Aerodynamics"
# gives the equations.
#
# Sources of the aerodynamic figures (the same AscTec Hummingbird class):
# - rotor_drag, translational_lift, parasitic_drag: the Hummingbird
#   parameters of the RotorPy simulator (Folk et al. 2023,
#   rotorpy/vehicles/hummingbird_params.py): k_d = 1.19e-4, k_z = 2.32e-4
#   N/((m/s)(rad/s)), k_h = 3.39e-3 N/(m/s)^2, c_Dx = c_Dy = 0.5e-2,
#   c_Dz = 1e-2 N/(m/s)^2 (RotorPy's body is 0.5 kg, this one 0.716 kg).
# - flapping: RotorPy sets k_flap = 0 for the Hummingbird and no published
#   figure for this class was found. 1.0e-6 N m/((m/s)(rad/s)) is an assumed
#   size, about 2 mN m per rotor at hover speed and 5 m/s of air speed;
#   replace it with an identified value.
# - ground_effect.rotor_radius: 0.1 m, RotorS's Hummingbird rotor radius.
# - time_constant_down: 0.025 s, RotorS's spin-down constant for the
#   Hummingbird (time_constant, 0.0125 s, is then the spin-up one).
#
# The AscTec Hummingbird, flown as a quad-X.
#
# Source of the figures: the Hummingbird model of the RotorS simulator
# (ethz-asl/rotors_simulator, rotors_description/urdf/hummingbird.xacro,
# which takes them from J. Wang et al., "Novel Dynamic Inversion
# Architecture Design for Quadrocopter Control"): mass 0.716 kg (RotorS's
# body of 0.68 kg and its four rotors of 0.009 kg, the mass RotorS's
# controllers assume), arm 0.17 m,
# inertia diag(0.007, 0.007, 0.012) kg m^2, motor constant 8.54858e-6
# N/(rad/s)^2, moment constant 0.016 m (k_m = 0.016 k_f), time constant
# 0.0125 s (spin-up; spin-down 0.025 s), max
# speed 838 rad/s, rotor mass 0.009 kg and radius 0.1 m.
#
# RotorS places the four arms on the body axes ("+"). Here the body frame is
# turned 45 deg about z so that forward lies between two arms (X): the same
# machine, the same (axisymmetric) inertia, rotors at 0.17/sqrt(2) = 0.1202 m
# along x and y, each keeping its RotorS spin. hummingbird_plus.yaml is the
# "+" itself, in RotorS's rotor order.
#
# Hover (out of ground effect): Omega = sqrt(m g / (4 k_f)) = 453.2 rad/s, 54 % of the maximum.
mass: 0.716
inertia: [0.007, 0.007, 0.012]
gravity: 9.81
ground: {enabled: true, height: 0.0}
rotors:
  thrust_coefficient: 8.54858e-6   # k_f, N/(rad/s)^2
  torque_coefficient: 1.3677728e-7 # k_m = 0.016 m * k_f, N m/(rad/s)^2
  time_constant: 0.0125            # tau_m while spinning up, s
  time_constant_down: 0.025        # tau_m while spinning down, s (RotorS)
  min_speed: 0.0                   # rad/s
  max_speed: 838.0                 # rad/s
  # J_r about the spin axis, the RotorS cuboid 0.1 m x 0.015 m x 0.003 m of
  # 0.009 kg: m (x^2 + y^2) / 12.
  inertia: 7.67e-6
  spin_up_torque: true             # -J_r sum_i s_i Omega_dot_i about body z
  layout:
    - {position: [ 0.1202, -0.1202, 0.0], spin: cw}    # 1 front-right (RotorS "front")
    - {position: [ 0.1202,  0.1202, 0.0], spin: ccw}   # 2 front-left  (RotorS "left")
    - {position: [-0.1202,  0.1202, 0.0], spin: cw}    # 3 rear-left   (RotorS "back")
    - {position: [-0.1202, -0.1202, 0.0], spin: ccw}   # 4 rear-right  (RotorS "right")
aerodynamics:
  rotor_drag: [1.19e-4, 1.19e-4, 2.32e-4]  # [k_d, k_d, k_z], N/((m/s)(rad/s)), body x, y, z (RotorPy)
  translational_lift: 3.39e-3              # k_h, N/(m/s)^2 (RotorPy)
  flapping: 1.0e-6                         # k_flap, N m/((m/s)(rad/s)) (assumed, see above)
  parasitic_drag: [0.5e-2, 0.5e-2, 1.0e-2] # [c_Dx, c_Dy, c_Dz], N/(m/s)^2 (RotorPy)
  ground_effect: {rotor_radius: 0.1}       # R, m (RotorS)
