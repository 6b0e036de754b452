# A forest of 600 trunks in a 60 m x 60 m stand from x = 4 m on: the origin
# and the 4 m before the first trunk are clear, for a start there. The
# trunks stand on the ground (z = 0); the trees are the seed's, the same
# every time. The format: docs/worlds.md.
shapes:
  - type: forest
    name: forest
    area: [[4, -30], [64, 30]]
    count: 600
    trunk_radius: [0.1, 0.35]
    height: [6, 15]
    seed: 2027
