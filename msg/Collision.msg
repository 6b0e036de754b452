# A vehicle's contact with a shape of the world file, published on
# `collisions` when it begins (the first step of a run of steps touching).
Header header                   # stamp: sim time of the step's end; frame_id: the world frame
string vehicle                  # the vehicle's namespace ("" for the node's own)
string other                    # the shape's name (the world file's `name`, or its type and index)
geometry_msgs/Point position    # the surface point touched, world frame, m
geometry_msgs/Vector3 normal    # unit, world frame, from the shape towards the vehicle
float64 impact_speed            # m/s the vehicle moved into the surface (0: it came to rest on it)
bool crashed                    # this impact crashed the vehicle (at or above the world's crash_speed)
