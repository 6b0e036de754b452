#!/usr/bin/env python3
"""Bad input at full speed (part of issue 7): 100,000 fuzzed rotor commands.
Afterwards the simulator is alive, every odometry and IMU message it sent is
finite, its counters match what was sent, and its memory grew by little."""
import math
import os
import subprocess
import sys
import time
import unittest

import rospy
import rostest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "nodes", "simulator"))
from quadrotor_sim.processes import start, stop  # noqa: E402
from sim_test_util import Recorder, wait_until  # noqa: E402

COUNT = 100000


def rss_kib(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise AssertionError("no VmRSS for %d" % pid)


def finite(*values):
    return all(math.isfinite(v) for v in values)


class Fuzz(unittest.TestCase):
    def test_simulator_survives_100000_fuzzed_commands(self):
        rospy.init_node("test_fuzz")
        sim = start(["rosrun", "quadrotor_sim", "simulator_node", "__name:=simulator",
                     "_command_queue_size:=%d" % (COUNT + 10)])
        try:
            rec = Recorder()
            rec.wait_connected()
            wait_until(lambda: rec.status, 30.0, "a status")
            time.sleep(1.0)
            pid = sim.pid  # rosrun execs the node: this very simulator, not another run's
            rss_before = rss_kib(pid)
            out = subprocess.run(["rosrun", "quadrotor_sim", "fuzz_commands", str(COUNT), "4", "7"],
                                 capture_output=True, text=True, timeout=300).stdout
            got = {k: int(v) for k, v in (line.split() for line in out.splitlines() if line)}
            self.assertEqual(got["sent"], COUNT)
            wait_until(lambda: rec.status[-1].commands_received + rec.status[-1].commands_rejected >= COUNT,
                       60.0, "the simulator to count every command")
            status = rec.status[-1]
            self.assertEqual(status.commands_rejected, got["bad"])
            self.assertEqual(status.commands_received, got["good"])
            self.assertGreater(status.commands_clamped, 0)
            self.assertEqual(status.non_finite_resets, 0)
            self.assertIsNone(sim.poll(), "the simulator died")
            n = len(rec.status)
            wait_until(lambda: len(rec.status) > n + 5, 30.0, "the simulator to go on")
            for m in list(rec.odom):
                p, q, v, w = m.pose.pose.position, m.pose.pose.orientation, m.twist.twist.linear, m.twist.twist.angular
                self.assertTrue(finite(p.x, p.y, p.z, q.w, q.x, q.y, q.z, v.x, v.y, v.z, w.x, w.y, w.z))
            imu = list(rec.imu)
            self.assertGreater(len(imu), 200)  # as the odometry's > 100 below, at twice its rate
            for m in imu:
                a, w = m.linear_acceleration, m.angular_velocity
                self.assertTrue(finite(a.x, a.y, a.z, w.x, w.y, w.z))
            self.assertGreater(len(rec.odom), 100)
            grown = rss_kib(pid) - rss_before
            print("simulator memory: %d KiB before, grew by %d KiB" % (rss_before, grown))
            self.assertLess(grown, 20 * 1024)
        finally:
            stop(sim)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "fuzz", Fuzz)
