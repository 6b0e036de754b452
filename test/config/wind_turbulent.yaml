# A wind for the tests (the simulator's ~wind, the offline runner's --wind):
# 1 m/s along x, seeded Dryden turbulence, one gust along y at t = 3 s.
mean: [1.0, 0.0, 0.0]                  # m/s, world
turbulence:
  intensity: [0.5, 0.4, 0.3]           # sigma_u, sigma_v, sigma_w, m/s
  scale_length: [10.0, 10.0, 5.0]      # L_u, L_v, L_w, m
  seed: 5
gusts:
  - {start: 3.0, duration: 1.0, velocity: [0.0, 4.0, 0.0]}   # s, s, m/s peak
