# The default airframe (config/airframes/hummingbird_x.yaml) with linear drag,
# for tests where the air matters (wind, drag against a disturbance). Its
# mass stays 0.68 kg (RotorS's body without its rotors; the default is now
# 0.716 kg): the tests' closed forms use this figure.
mass: 0.68
inertia: [0.007, 0.007, 0.012]
gravity: 9.81
drag: {linear: [0.3, 0.3, 0.3]}
rotors:
  thrust_coefficient: 8.54858e-6
  torque_coefficient: 1.3677728e-7
  time_constant: 0.0125
  min_speed: 0.0
  max_speed: 838.0
  inertia: 7.67e-6
  layout:
    - {position: [ 0.1202, -0.1202, 0.0], spin: cw}
    - {position: [ 0.1202,  0.1202, 0.0], spin: ccw}
    - {position: [-0.1202,  0.1202, 0.0], spin: cw}
    - {position: [-0.1202, -0.1202, 0.0], spin: ccw}
