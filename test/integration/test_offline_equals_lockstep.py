#!/usr/bin/env python3
"""The controller node flies a timed setpoint file (a square with a yaw
turn) against the simulator node in lockstep; the offline runner flies the
same file with no master. The two trajectories agree to 1e-9 m."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest
from std_srvs.srv import Empty

from quadrotor_sim import processes

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "nodes", "simulator"))
from sim_test_util import Recorder, wait_until  # noqa: E402

DURATION = 15.0


def package_file(relative):
    out = subprocess.run(["rospack", "find", "quadrotor_sim"], stdout=subprocess.PIPE, universal_newlines=True,
                         check=True)
    return os.path.join(out.stdout.strip(), relative)


class OfflineEqualsLockstep(unittest.TestCase):
    def test_the_two_flights_agree_to_a_nanometre(self):
        setpoints = sys.argv[1]
        rospy.init_node("test_offline_equals_lockstep")
        rec = Recorder()
        rec.wait_connected()
        wait_until(lambda: "/command/rotor_speeds" in dict(rospy.get_published_topics()), 30.0, "the controller")
        rospy.wait_for_service("unpause", 30.0)
        rospy.ServiceProxy("unpause", Empty)()
        rec.until(rec.odom, DURATION, timeout=180.0)
        flown = {}
        for m in rec.between(rec.odom, 0.0, DURATION):
            p = m.pose.pose.position
            flown[m.header.stamp.to_nsec()] = (p.x, p.y, p.z)

        with tempfile.NamedTemporaryFile(suffix=".csv") as out:
            subprocess.run([processes.program("quadrotor_sim_offline"),
                            "--airframe", package_file("config/airframes/hummingbird_x.yaml"),
                            "--controller", package_file("config/controller.yaml"), "--setpoints", setpoints,
                            "--duration", repr(DURATION), "--every", "10", "--output", out.name], check=True)
            with open(out.name) as f:
                rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 1501)  # t = 0, 0.01, ..., 15
        worst, compared, moved = 0.0, 0, 0.0
        for row in rows[1:]:
            t_ns = int(round(float(row["t"]) * 1e9))
            self.assertIn(t_ns, flown, "no odometry at t = %s s" % row["t"])
            offline = (float(row["x"]), float(row["y"]), float(row["z"]))
            d = max(abs(a - b) for a, b in zip(flown[t_ns], offline))
            worst = max(worst, d)
            moved = max(moved, abs(offline[0]), abs(offline[1]))
            compared += 1
        print("offline vs lockstep: %d samples, largest difference %.3g m" % (compared, worst))
        self.assertEqual(compared, 1500)
        self.assertGreater(moved, 1.4)  # it flew the square, not a hover
        self.assertLess(worst, 1e-9)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "offline_equals_lockstep", OfflineEqualsLockstep)
