"""Python helpers of quadrotor_sim (flight logs); the messages are in .msg and .srv."""
