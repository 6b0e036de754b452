# Rotor angular speeds, one per rotor, in the order of the airframe file's
# rotors.layout. Used for the commands to the simulator and for its feedback.
Header header
float64[] angular_velocities  # rad/s, >= 0
