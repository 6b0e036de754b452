#!/usr/bin/env python3
"""Command timeout: without commands for ~command_timeout (0.5 s of sim
time) the rotors spin down, and spin up again on the next command."""
import time
import unittest

import rospy
import rostest

from quadrotor_sim.msg import RotorSpeeds
from sim_test_util import Recorder, wait_until

SPEED = 300.0


class SimTimeout(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_timeout")
        cls.rec = Recorder()
        cls.pub = rospy.Publisher("command/rotor_speeds", RotorSpeeds, queue_size=10)
        wait_until(lambda: cls.pub.get_num_connections() > 0, 30.0, "the simulator to subscribe")
        wait_until(lambda: cls.rec.status, 30.0, "a status")

    def command_for(self, seconds):
        """Sends SPEED to every rotor at about 50 Hz for `seconds` of sim time."""
        start = self.rec.odom[-1].header.stamp.to_sec()
        while self.rec.odom[-1].header.stamp.to_sec() < start + seconds:
            msg = RotorSpeeds()
            msg.header.stamp = rospy.Time.now()
            msg.angular_velocities = [SPEED] * 4
            self.pub.publish(msg)
            time.sleep(0.02)
        return self.rec.odom[-1].header.stamp.to_sec()

    def test_rotors_spin_down_after_the_timeout_and_up_again(self):
        wait_until(lambda: self.rec.odom, 30.0, "odometry")
        t_last = self.command_for(1.0)
        self.assertAlmostEqual(self.rec.rotors[-1].angular_velocities[0], SPEED, delta=1e-3)
        self.assertFalse(self.rec.status[-1].rotors_timed_out)
        # Still commanded shortly after the last command...
        self.rec.until(self.rec.rotors, t_last + 0.3)
        self.assertAlmostEqual(self.rec.between(self.rec.rotors, t_last + 0.3, t_last + 0.3)[0]
                               .angular_velocities[0], SPEED, delta=1e-3)
        # ...and spun down (lag 12.5 ms) well after the 0.5 s timeout.
        self.rec.until(self.rec.status, t_last + 1.0)
        spun_down = self.rec.between(self.rec.rotors, t_last + 0.8, t_last + 1.0)
        self.assertGreaterEqual(len(spun_down), 10)  # 0.2 s at 100 Hz (the odometry's stamps): 20
        for m in spun_down:
            self.assertLess(max(m.angular_velocities), 1e-3)
        status = self.rec.between(self.rec.status, t_last + 0.8, t_last + 1.0)[-1]
        self.assertTrue(status.rotors_timed_out)
        self.assertEqual(status.command_timeouts, 1)
        # Spin up again on the next command.
        self.command_for(0.3)
        self.assertAlmostEqual(self.rec.rotors[-1].angular_velocities[0], SPEED, delta=1e-3)
        wait_until(lambda: not self.rec.status[-1].rotors_timed_out, 10.0, "the timeout to clear")


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_timeout", SimTimeout)
