#!/usr/bin/env python3
"""launch/demo.launch headless and unpaced: it flies its square, lands,
exits by itself with code 0 and one summary line, in seconds of wall time,
without a node reported dead."""
import math
import os
import re
import subprocess
import tempfile
import time
import unittest

import rospy
import rostest

from quadrotor_sim import flight_log


class Demo(unittest.TestCase):
    def test_demo_flies_lands_and_exits_with_a_summary(self):
        csv = os.path.join(tempfile.mkdtemp(), "demo.csv")
        start = time.monotonic()
        run = subprocess.run(["roslaunch", "quadrotor_sim", "demo.launch", "rviz:=false",
                              "real_time_factor:=0", "csv:=" + csv],
                             capture_output=True, text=True, timeout=120)
        wall = time.monotonic() - start
        self.assertEqual(run.returncode, 0, run.stdout[-3000:] + run.stderr[-3000:])
        lines = [l for l in run.stdout.splitlines() if l.startswith("demo finished:")]
        self.assertEqual(len(lines), 1, "no summary line. stdout:\n" + run.stdout[-1500:] +
                         "\nstderr:\n" + run.stderr[-3000:])
        # The mission ends the launch as Ctrl-C does: no node died on the way.
        self.assertNotIn("REQUIRED process", run.stdout + run.stderr,
                         "stdout:\n" + run.stdout[-1500:] + "\nstderr:\n" + run.stderr[-3000:])
        m = re.search(r"flight time ([0-9.]+) s \(sim\), largest tracking error ([0-9.]+) m", lines[0])
        self.assertIsNotNone(m, lines[0])
        flight_time, error = float(m.group(1)), float(m.group(2))
        said = "%s (roslaunch: %.1f s wall)" % (lines[0], wall)
        print(said)
        # Unpaced, the sim time the mission node takes to notice that a
        # waypoint is reached depends on how busy the machine is: the flight
        # time is at least the 20 s the legs take, and bounded loosely.
        self.assertGreater(flight_time, 15.0, said)
        self.assertLess(flight_time, 600.0, said)
        self.assertGreater(error, 0.0, said)
        self.assertLess(error, 0.3, said)
        self.assertLess(wall, 60.0, said)
        # The recorded flight: it visited the square's far corner and ended on the ground.
        _, c = flight_log.read_csv(csv)
        far = min(math.hypot(x - 2, y - 2) for x, y in zip(c["x"], c["y"]))
        self.assertLess(far, 0.05, "%d rows; closest to (2, 2): %.3f m" % (len(c["x"]), far))
        self.assertEqual(c["z"][-1], 0.0, "%d rows; last z %g" % (len(c["x"]), c["z"][-1]))
        self.assertLess(c["rotor1"][-1], 1.0, "%d rows" % len(c["x"]))


if __name__ == "__main__":
    rospy.init_node("test_demo", anonymous=True)
    rostest.rosrun("quadrotor_sim", "demo", Demo)
