# Actuator commands, wire-identical to mav_msgs/Actuators (same fields, same
# order, so the same MD5 sum): RotorS's controllers publish it on
# command/motor_speed, and the simulator takes it there like
# command/rotor_speeds. Only angular_velocities is read (rad/s, one per
# rotor in the airframe's rotors.layout order); angles and normalized are
# ignored and may be empty.
Header header

float64[] angles              # rad, per actuator (servo angles); unused here
float64[] angular_velocities  # rad/s, per rotor
float64[] normalized          # anything else, in [-1, 1]; unused here
