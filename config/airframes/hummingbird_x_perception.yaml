# The default airframe (hummingbird_x.yaml, which gives its figures and
# their sources) carrying a forward depth camera and a lidar on top, as
# forest.launch flies it. Each sensor's other keys are the defaults of
# docs/airframe_keys.md "Sensors": an Intel RealSense D435's depth stream
# (87 deg across, 0.28 to 10 m, sigma = 0.0047 z^2) and a Velodyne VLP-16
# (16 rings over +-15 deg, 1800 azimuths at 10 Hz, 0.4 to 100 m, 3 cm).
#
# The depth camera runs the D435's 424 x 240 mode at 15 Hz rather than
# the default 640 x 480 at 30 Hz: 1.5 million rays a second instead of 9.2,
# leaving room on the cores for rviz and the planner.
base: hummingbird_x.yaml           # the rest of the airframe
sensors:
  depth_camera:
    enabled: true
    rate: 15.0                     # Hz (a D435 mode)
    width: 424                     # px (a D435 mode)
    height: 240                    # px
    mounting: {position: [0.1, 0.0, 0.0]}   # m ahead of the centre, looking along body x
  lidar:
    enabled: true
    mounting: {position: [0.0, 0.0, 0.08]}  # m above the centre, clear of the rotors
