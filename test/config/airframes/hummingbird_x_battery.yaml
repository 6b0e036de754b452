# A frozen copy of config/airframes/hummingbird_x_battery.yaml, kept with the tests: the recorded
# flights of test/config/flights/ were flown on it, so later changes to the
# shipped file do not move them.
#
# The AscTec Hummingbird as hummingbird_x.yaml, flying on its battery: the
# same airframe plus a `battery:` section, so the pack drains, its voltage
# sags under the load and the rotors' top speed falls with it.
#
# The pack: the Hummingbird flies a 3-cell lithium-polymer pack of
# 2100 mAh, for up to about 20 minutes of hover (AscTec's specification of
# the Hummingbird). The cell curve is the default (Chen and Rincon-Mora 2006,
# docs/physics.md); 10 mOhm per cell is a typical internal resistance of a
# 20C hobby cell of this size; 3.3 V per cell a common low-voltage cut-off
# of an ESC. The efficiency 0.75 (motors, ESCs: electrical power to rotor
# shaft power k_m Omega^3) puts the hover at 50.9 W of shaft power, 67.9 W
# from the pack, and the hover to the cut-off near those 20 minutes
# (docs/testing.md gives the figure the tests measure).
# The rest, from hummingbird_x.yaml:
#
# Source of the figures: the Hummingbird model of the RotorS simulator
# (ethz-asl/rotors_simulator, rotors_description/urdf/hummingbird.xacro,
# which takes them from J. Wang et al., "Novel Dynamic Inversion
# Architecture Design for Quadrocopter Control"): mass 0.716 kg (RotorS's
# body of 0.68 kg and its four rotors of 0.009 kg, the mass RotorS's
# controllers assume), arm 0.17 m,
# inertia diag(0.007, 0.007, 0.012) kg m^2, motor constant 8.54858e-6
# N/(rad/s)^2, moment constant 0.016 m (k_m = 0.016 k_f), time constant
# 0.0125 s (spin-up; the 0.025 s spin-down constant is not modelled), max
# speed 838 rad/s, rotor mass 0.009 kg and radius 0.1 m.
#
# RotorS places the four arms on the body axes ("+"). Here the body frame is
# turned 45 deg about z so that forward lies between two arms (X): the same
# machine, the same (axisymmetric) inertia, rotors at 0.17/sqrt(2) = 0.1202 m
# along x and y, each keeping its RotorS spin. hummingbird_plus.yaml is the
# "+" itself, in RotorS's rotor order.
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
  # J_r about the spin axis, the RotorS cuboid 0.1 m x 0.015 m x 0.003 m of
  # 0.009 kg: m (x^2 + y^2) / 12.
  inertia: 7.67e-6
  layout:
    - {position: [ 0.1202, -0.1202, 0.0], spin: cw}    # 1 front-right (RotorS "front")
    - {position: [ 0.1202,  0.1202, 0.0], spin: ccw}   # 2 front-left  (RotorS "left")
    - {position: [-0.1202,  0.1202, 0.0], spin: cw}    # 3 rear-left   (RotorS "back")
    - {position: [-0.1202, -0.1202, 0.0], spin: ccw}   # 4 rear-right  (RotorS "right")
# Rotor drag, RotorS's rotor_drag_coefficient 8.06428e-5 N/((m/s)(rad/s))
# (rotors_description/urdf/hummingbird.xacro): each rotor's hub feels
# -Omega k v_perp, its air velocity in the rotor plane, as RotorS's motor
# model applies it; none along the spin axis.
aerodynamics:
  rotor_drag: [8.06428e-5, 8.06428e-5, 0.0]  # [k_d, k_d, k_z], N/((m/s)(rad/s))
battery:
  enabled: true
  cells: 3                      # 3S
  capacity_ah: 2.1              # Ah
  internal_resistance: 0.01     # ohm per cell
  cutoff_voltage: 3.3           # V per cell, under load
  efficiency: 0.75              # rotor shaft power / electrical power
  initial_state_of_charge: 1.0
  rate: 10.0                    # Hz of battery_state
