#!/usr/bin/env python3
"""Faults (part of issue 7): the controller killed mid-flight, then
restarted; the simulator killed, then restarted. Starts the nodes itself."""
import os
import sys
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "nodes", "simulator"))
from quadrotor_sim import processes  # noqa: E402
from quadrotor_sim.processes import kill, stop  # noqa: E402
from sim_test_util import G, Recorder, wait_until  # noqa: E402


def start(kind, *params):
    return processes.start(["rosrun", "quadrotor_sim", kind + "_node", "__name:=" + kind] +
                           ["_%s:=%s" % p for p in params])


class Faults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_faults")

    def airborne(self, rec, timeout=60.0):
        """Waits until the drone hovers at 1 m; returns the largest height seen."""
        wait_until(lambda: rec.odom and rec.odom[-1].pose.pose.position.z > 0.98 and
                   abs(rec.odom[-1].twist.twist.linear.z) < 0.02, timeout, "a hover at 1 m")
        return max(m.pose.pose.position.z for m in rec.odom[-300:])

    def test_1_controller_killed_then_restarted(self):
        sim = start("simulator")
        ctrl = start("controller")
        rec = Recorder()
        try:
            self.airborne(rec)
            kill(ctrl)
            t_kill = rec.odom[-1].header.stamp.to_sec()
            # The simulator's timeout (0.5 s) spins the rotors down; the drone
            # falls and comes to rest on the ground.
            rec.until(rec.odom, t_kill + 3.0)
            stopped = [m for m in rec.between(rec.rotors, t_kill, t_kill + 3.0) if max(m.angular_velocities) < 1.0]
            self.assertTrue(stopped, "the rotors never stopped")
            t_stop = stopped[0].header.stamp.to_sec()
            self.assertGreater(t_stop, t_kill + 0.5)
            self.assertLess(t_stop, t_kill + 0.9)
            falling = [m for m in rec.between(rec.odom, t_stop + 0.05, t_stop + 0.3) if m.pose.pose.position.z > 0.05]
            self.assertGreater(len(falling), 5)
            a = (falling[-1].twist.twist.linear.z - falling[0].twist.twist.linear.z) / \
                (falling[-1].header.stamp.to_sec() - falling[0].header.stamp.to_sec())
            self.assertAlmostEqual(a, -G, delta=0.05 * G)  # free fall, level
            resting = rec.between(rec.odom, t_kill + 2.0, t_kill + 3.0)
            self.assertGreaterEqual(len(resting), 50)  # 1 s at 100 Hz: 100
            for m in resting:
                self.assertEqual(m.pose.pose.position.z, 0.0)
            # A new controller takes off again.
            ctrl = start("controller")
            top = self.airborne(rec)
            self.assertLess(top, 1.1)
        finally:
            stop(ctrl)
            stop(sim)
            rec.unregister()

    def test_2_simulator_killed_then_restarted(self):
        sim = start("simulator")
        ctrl = start("controller")
        rec = Recorder()
        try:
            self.airborne(rec)
            kill(sim)
            time.sleep(2.0)  # wall: the controller's odometry timeout is 0.5 s
            rec.odom.clear()
            rec.rotors.clear()
            sim = start("simulator")
            # The controller waited without winding up: the new drone takes
            # off to the same 1 m with no more overshoot than the first time.
            top = self.airborne(rec)
            self.assertLess(top, 1.1)
            self.assertLess(rec.odom[0].header.stamp.to_sec(), 1.0)  # a new sim time
        finally:
            stop(ctrl)
            stop(sim)
            rec.unregister()


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "faults", Faults)
