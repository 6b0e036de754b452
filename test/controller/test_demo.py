#!/usr/bin/env python3
"""launch/demo.launch headless and unpaced: it flies its square, lands,
exits by itself with code 0 and one summary line, in seconds of wall time."""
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
        self.assertEqual(len(lines), 1, run.stdout[-3000:])
        m = re.search(r"flight time ([0-9.]+) s \(sim\), largest tracking error ([0-9.]+) m", lines[0])
        self.assertIsNotNone(m, lines[0])
        flight_time, error = float(m.group(1)), float(m.group(2))
        print(lines[0], "(roslaunch: %.1f s wall)" % wall)
        # Unpaced, the sim time the mission node takes to notice that a
        # waypoint is reached depends on how busy the machine is: the flight
        # time is at least the 20 s the legs take, and bounded loosely.
        self.assertGreater(flight_time, 15.0)
        self.assertLess(flight_time, 600.0)
        self.assertGreater(error, 0.0)
        self.assertLess(error, 0.3)
        self.assertLess(wall, 60.0)
        # The recorded flight: it visited the square's far corner and ended on the ground.
        _, c = flight_log.read_csv(csv)
        far = min((x - 2) ** 2 + (y - 2) ** 2 for x, y in zip(c["x"], c["y"]))
        self.assertLess(far, 0.05 ** 2)
        self.assertEqual(c["z"][-1], 0.0)
        self.assertLess(c["rotor1"][-1], 1.0)


if __name__ == "__main__":
    rospy.init_node("test_demo", anonymous=True)
    rostest.rosrun("quadrotor_sim", "demo", Demo)
