# Roll, pitch, yaw rate and thrust, wire-identical to
# mav_msgs/RollPitchYawrateThrust: for a low-level attitude loop that does
# not know the absolute yaw. Body frame x forward, y left, z up; angles
# z-y'-x'' (yaw about the fixed z, then pitch about the new y, then roll
# about the newest x), roll and pitch in header.frame_id. For a multirotor
# the collective thrust is thrust.z, in N along body z; x and y are 0.
Header header

float64 roll      # rad
float64 pitch     # rad
float64 yaw_rate  # rad/s, about z

geometry_msgs/Vector3 thrust  # N, in the body frame
