# One shape of each drawn type for sim_world_markers.test (an octomap needs
# a binary file: its voxels are left out).
shapes:
  - type: box
    name: crate
    position: [3, 1, 0.5]
    rpy: [0, 0, 1.5707963267948966]
    size: [1.0, 2.0, 0.5]
  - type: sphere
    name: ball
    position: [-2, 4, 1]
    radius: 0.75
  - type: cylinder
    name: post
    position: [5, -3, 2]
    radius: 0.2
    height: 4
  - type: plane
    name: floor
    position: [0, 0, -1]
  - type: mesh
    name: wedge
    position: [0, -6, 0]
    file: wedge.obj
    scale: 2
