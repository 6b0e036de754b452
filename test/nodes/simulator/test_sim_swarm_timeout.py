#!/usr/bin/env python3
"""A swarm of 24 started at hover without commands: every drone's command
timeout (0.5 s of sim time) begins in the same step. The simulator logs that
once for all of them, naming the first command topic and the count, not once
per drone (6,840 lines at once for the benchmark's biggest swarm)."""
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Log
from std_srvs.srv import Empty

from sim_test_util import Recorder, wait_until

N = 24


class SimSwarmTimeout(unittest.TestCase):
    def test_one_line_for_the_drones_that_time_out_together(self):
        rospy.init_node("test_sim_swarm_timeout")
        logs = []
        rosout = rospy.Subscriber("/rosout", Log, logs.append, queue_size=10000)
        first, last = Recorder("uav1"), Recorder("uav%d" % N)
        first.wait_connected()
        last.wait_connected()
        # The swarm's log messages reach this node only once it is connected
        # to the swarm's /rosout publisher; sim time holds until then.
        code, _, uri = rospy.get_master().lookupNode("/swarm")
        self.assertEqual(code, 1)
        wait_until(lambda: any(c[1] == uri for c in rosout.impl.get_stats_info()), 30.0, "the swarm's /rosout")
        rospy.wait_for_service("unpause", 30.0)
        rospy.ServiceProxy("unpause", Empty)()
        for rec in (first, last):
            wait_until(lambda: rec.status and rec.status[-1].rotors_timed_out, 30.0, "the command timeout")
        # Sim time goes on at real time: a second of it after the timeout.
        first.until(first.status, 2.0)
        time.sleep(0.5)  # the log messages' own way here
        lines = [m.msg for m in list(logs) if m.name == "/swarm" and "no command" in m.msg]
        self.assertEqual(len(lines), 1, lines[:3])
        self.assertIn("/uav1/command/rotor_speeds and %d other vehicles" % (N - 1), lines[0])
        self.assertIn("no command for 0.50 s", lines[0])
        self.assertEqual(last.status[-1].command_timeouts, 1)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_swarm_timeout", SimSwarmTimeout)
