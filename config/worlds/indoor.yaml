# An indoor course: a hall of 20 m x 10 m x 3 m around the origin with
# pillars to weave through, a door in its -x wall, and a window of
# 1.2 m x 1 m in its +x wall (its sill 1 m up) to fly out by; a crate and a
# table on the floor. The hall has no floor slab: the airframe's ground is
# the floor. The format: docs/worlds.md.
contact: {restitution: 0.2, friction: 0.6, crash_speed: 3.0}
shapes:
  - type: room
    name: hall
    size: [20, 10, 3]
    wall_thickness: 0.2
    openings:
      - {wall: -x, center: [0, 1.0], size: [1.0, 2.0]}  # the door
      - {wall: +x, center: [0, 1.5], size: [1.2, 1.0]}  # the window
    pillars: {count: 8, radius: 0.25}
    seed: 7
  - {type: box, name: crate, position: [-6, 3, 0.4], size: [0.8, 0.8, 0.8]}
  - {type: box, name: table, position: [5, -3, 0.375], rpy: [0, 0, 0.4], size: [1.6, 0.8, 0.75]}
