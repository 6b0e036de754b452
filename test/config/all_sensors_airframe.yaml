# The default airframe (config/airframes/hummingbird_x.yaml, its figures
# and sources) with every sensor on, off its centre of mass, and delayed
# where a sensor can be: for the sensors' rostest.
mass: 0.716
inertia: [0.007, 0.007, 0.012]
gravity: 9.81
ground: {enabled: true, height: 0.0}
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
sensors:
  seed: 17
  imu: {mounting: {position: [0.02, -0.01, 0.01], rpy: [0.0, 0.0, 0.1]}}
  gps: {delay: 0.1, mounting: {position: [0.0, 0.0, 0.05]}}
  rangefinder: {enabled: true}
  noisy_odometry: {enabled: true, delay: 0.02}
