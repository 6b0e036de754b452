#!/usr/bin/env python3
"""Command timeout: without commands for ~command_timeout (0.5 s of sim
time) the rotors spin down, and spin up again on the next command. A
commander that is still there but silent is warned about, naming the topic;
one that left (a controller stopped, a launch shutting down) is no
timeout: the spin-down is said at INFO, with no warning."""
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Log

from quadrotor_sim.msg import RotorSpeeds
from sim_test_util import Recorder, wait_until

SPEED = 300.0


class SimTimeout(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_timeout")
        cls.logs = []
        cls.rosout = rospy.Subscriber("/rosout", Log, cls.logs.append, queue_size=1000)
        cls.rec = Recorder()
        cls.pub = rospy.Publisher("command/rotor_speeds", RotorSpeeds, queue_size=10)
        wait_until(lambda: cls.pub.get_num_connections() > 0, 30.0, "the simulator to subscribe")
        wait_until(lambda: cls.rec.status, 30.0, "a status")
        code, _, uri = rospy.get_master().lookupNode("/simulator")
        wait_until(lambda: any(c[1] == uri for c in cls.rosout.impl.get_stats_info()), 30.0, "the simulator's /rosout")

    def command_for(self, seconds, pub=None):
        """Sends SPEED to every rotor at about 50 Hz for `seconds` of sim time."""
        start = self.rec.odom[-1].header.stamp.to_sec()
        while self.rec.odom[-1].header.stamp.to_sec() < start + seconds:
            msg = RotorSpeeds()
            msg.header.stamp = rospy.Time.now()
            msg.angular_velocities = [SPEED] * 4
            (pub or self.pub).publish(msg)
            time.sleep(0.02)
        return self.rec.odom[-1].header.stamp.to_sec()

    def said(self, level, text):
        return [m.msg for m in list(self.logs) if m.name == "/simulator" and m.level == level and text in m.msg]

    def test_1_rotors_spin_down_after_the_timeout_and_up_again(self):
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
        # The publisher is still there: a timeout, warned about.
        wait_until(lambda: self.said(Log.WARN, "/command/rotor_speeds: no command for 0.50 s: spinning the rotors down"),
                   10.0, "the timeout's warning")
        # Spin up again on the next command.
        self.command_for(0.3)
        self.assertAlmostEqual(self.rec.rotors[-1].angular_velocities[0], SPEED, delta=1e-3)
        wait_until(lambda: not self.rec.status[-1].rotors_timed_out, 10.0, "the timeout to clear")

    def test_2_a_commander_that_left_is_no_timeout(self):
        self.pub.unregister()
        pub = rospy.Publisher("command/rotor_speeds", RotorSpeeds, queue_size=10)
        wait_until(lambda: pub.get_num_connections() > 0, 30.0, "the simulator to subscribe")
        warnings_before = len([m for m in list(self.logs) if m.name == "/simulator" and m.level >= Log.WARN])
        t_last = self.command_for(0.5, pub)
        timeouts_before = self.rec.status[-1].command_timeouts
        pub.unregister()
        wait_until(lambda: self.rec.status[-1].command_timeouts == timeouts_before + 1, 30.0, "the spin-down")
        wait_until(lambda: self.said(Log.INFO, "/command/rotor_speeds: no command for 0.50 s since its last publisher "
                                               "left: spinning the rotors down"), 10.0, "the spin-down said")
        self.rec.until(self.rec.status, t_last + 1.5)
        time.sleep(0.5)  # the log messages' own way here
        warnings = [m.msg for m in list(self.logs) if m.name == "/simulator" and m.level >= Log.WARN]
        self.assertEqual(warnings[warnings_before:], [])


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_timeout", SimTimeout)
