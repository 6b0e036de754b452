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
  depth_camera: {enabled: true, rate: 10.0, width: 8, height: 6, horizontal_fov: 1.2, noise: false, mounting: {rpy: [0.0, 1.5707963267948966, 0.0]}}
  lidar: {enabled: true, rate: 10.0, channels: 2, vertical_fov: [-0.5, -0.3], horizontal_samples: 8, noise: false}
  laser_scan: {enabled: true, rate: 20.0, samples: 5, angle_min: -0.5, angle_max: 0.5, noise: false, mounting: {rpy: [0.0, 1.5707963267948966, 0.0]}}
