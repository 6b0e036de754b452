# config/controller.yaml with every y gain unlike x and every pitch gain
# unlike roll: the node must keep each as given (test/controller/gains.test).
position:
  p: [1.2, 1.3, 1.5]
velocity:
  p: [3.0, 3.5, 4.0]
  i: [2.0, 2.2, 2.4]
  d: [0.0, 0.1, 0.2]
  i_limit: [5.0, 5.5, 6.0]
attitude:
  p: [8.0, 9.0, 3.0]
rate:
  p: [20.0, 25.0, 8.0]
  i: [5.0, 6.0, 2.0]
  d: [0.0, 0.05, 0.1]
  i_limit: [10.0, 11.0, 5.0]
limits:
  max_tilt_deg: 33.0
  max_speed_xy: 2.5
  max_speed_z: 1.25
  max_acceleration: 5.5
  max_rate_deg: [220.0, 200.0, 120.0]
geometric:
  k_x: [3.6, 3.9, 6.0]
  k_v: [3.0, 3.5, 4.0]
  k_i: [2.0, 2.2, 2.4]
  i_limit: [5.0, 5.5, 6.0]
  k_R: [160.0, 180.0, 24.0]
  k_Omega: [20.0, 22.0, 8.0]
geometric_law: false
gravity_feedforward: false
