# Body rates and thrust, wire-identical to mav_msgs/RateThrust.
# Body frame x forward, y left, z up. For a multirotor the collective thrust
# is thrust.z, in N along body z; x and y are 0.
Header header

geometry_msgs/Vector3 angular_rates  # roll, pitch and yaw rate about the body axes, rad/s
geometry_msgs/Vector3 thrust         # N, in the body frame
