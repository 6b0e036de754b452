# The default airframe (hummingbird_x.yaml, which gives its figures and
# their sources) with every aerodynamic term on: rotor drag, translational lift,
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
# Hover (out of ground effect): Omega = sqrt(m g / (4 k_f)) = 453.2 rad/s, 54 % of the maximum.
base: hummingbird_x.yaml           # the rest of the airframe
rotors:
  time_constant_down: 0.025        # tau_m while spinning down, s (RotorS)
  spin_up_torque: true             # -J_r sum_i s_i Omega_dot_i about body z
aerodynamics:
  rotor_drag: [1.19e-4, 1.19e-4, 2.32e-4]  # [k_d, k_d, k_z], N/((m/s)(rad/s)), body x, y, z (RotorPy)
  translational_lift: 3.39e-3              # k_h, N/(m/s)^2 (RotorPy)
  flapping: 1.0e-6                         # k_flap, N m/((m/s)(rad/s)) (assumed, see above)
  parasitic_drag: [0.5e-2, 0.5e-2, 1.0e-2] # [c_Dx, c_Dy, c_Dz], N/(m/s)^2 (RotorPy)
  ground_effect: {rotor_radius: 0.1}       # R, m (RotorS)
