# Attitude and thrust, wire-identical to mav_msgs/AttitudeThrust.
# For a multirotor the collective thrust is thrust.z, in N along body z;
# x and y are 0.
Header header

geometry_msgs/Quaternion attitude  # of the body in header.frame_id
geometry_msgs/Vector3 thrust       # N, in the body frame
