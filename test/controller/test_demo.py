#!/usr/bin/env python3
"""launch/demo.launch headless and unpaced: it flies its square (and, as
the path mission, a minimum-snap path through the square's corners),
lands, exits by itself with code 0 and its summary printed once, in
seconds of wall time, without a node reported dead."""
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
    def run_demo(self, mission):
        """demo.launch with `mission`, headless and unpaced: its summary's
        flight time and error, what it said, and the recorded flight."""
        csv = os.path.join(tempfile.mkdtemp(), "demo.csv")
        start = time.monotonic()
        run = subprocess.run(["roslaunch", "quadrotor_sim", "demo.launch", "rviz:=false",
                              "real_time_factor:=0", "mission:=" + mission, "csv:=" + csv],
                             capture_output=True, text=True, timeout=120)
        wall = time.monotonic() - start
        self.assertEqual(run.returncode, 0, run.stdout[-3000:] + run.stderr[-3000:])
        lines = [l for l in run.stdout.splitlines() if l.startswith("demo finished:")]
        self.assertEqual(len(lines), 1, "no summary line. stdout:\n" + run.stdout[-1500:] +
                         "\nstderr:\n" + run.stderr[-3000:])
        # A regression: it was printed and logged, so it showed twice.
        said_anywhere = [l for l in (run.stdout + run.stderr).splitlines() if "demo finished:" in l]
        self.assertEqual(len(said_anywhere), 1, "\n".join(said_anywhere))
        # The mission ends the launch as Ctrl-C does: no node died on the way.
        self.assertNotIn("REQUIRED process", run.stdout + run.stderr,
                         "stdout:\n" + run.stdout[-1500:] + "\nstderr:\n" + run.stderr[-3000:])
        m = re.search(r"flight time ([0-9.]+) s \(sim\), largest tracking error ([0-9.]+) m", lines[0])
        self.assertIsNotNone(m, lines[0])
        said = "%s (roslaunch: %.1f s wall)" % (lines[0], wall)
        print(said)
        self.assertLess(wall, 60.0, said)
        _, c = flight_log.read_csv(csv)
        # Every odometry of the flight is a row: the stamps step evenly, with
        # no gaps (a recorder that fell behind would drop rows).
        steps = sorted(set(round(b - a, 4) for a, b in zip(c["t"], c["t"][1:])))
        self.assertEqual(len(steps), 1, "%d rows; stamp steps %s" % (len(c["t"]), steps[:10]))
        # It ended on the ground with the rotors stopped.
        self.assertEqual(c["z"][-1], 0.0, "%d rows; last z %g" % (len(c["x"]), c["z"][-1]))
        self.assertLess(c["rotor1"][-1], 1.0, "%d rows" % len(c["x"]))
        return float(m.group(1)), float(m.group(2)), said, c

    def closest_to(self, c, x0, y0):
        return min(math.hypot(x - x0, y - y0) for x, y in zip(c["x"], c["y"]))

    def test_demo_flies_lands_and_exits_with_a_summary(self):
        flight_time, error, said, c = self.run_demo("square")
        # Unpaced, the sim time the mission node takes to notice that a
        # waypoint is reached depends on how busy the machine is: the flight
        # time is at least the 20 s the legs take, and bounded loosely.
        self.assertGreater(flight_time, 15.0, said)
        self.assertLess(flight_time, 600.0, said)
        self.assertGreater(error, 0.0, said)
        self.assertLess(error, 0.3, said)
        # The recorded flight: it visited the square's far corner.
        far = self.closest_to(c, 2, 2)
        self.assertLess(far, 0.05, "%d rows; closest to (2, 2): %.3f m" % (len(c["x"]), far))

    def test_the_path_mission_flies_a_planned_path_through_the_corners(self):
        flight_time, error, said, c = self.run_demo("path")
        # One minimum-snap path through the corners at the waypoint limits
        # (1 m/s, 1 m/s^2): longer than the 8 m at full speed, and the
        # drone keeps within 5 cm of the moving reference (it measures about
        # 5 mm, each odometry paired with the reference of its stamp).
        self.assertGreater(flight_time, 8.0, said)
        self.assertLess(flight_time, 600.0, said)
        self.assertGreater(error, 0.0, said)
        self.assertLess(error, 0.05, said)
        for corner in ((2, 0), (2, 2), (0, 2)):
            d = self.closest_to(c, *corner)
            self.assertLess(d, 0.1, "%d rows; closest to %s: %.3f m" % (len(c["x"]), corner, d))

    # The demo's recorder pairs odometry and rotor speeds by stamp.

    def test_no_pair_is_lost_however_far_one_topic_falls_behind(self):
        # A regression: pairs were dropped once one topic ran 200 stamps
        # ahead, which an unpaced flight reaches in milliseconds.
        pairs = flight_log.StampPairs()
        got = [pairs.add(0, k, "odom%d" % k) for k in range(1000)]
        got += [pairs.add(1, k, "rotors%d" % k) for k in range(1000)]
        got = [g for g in got if g is not None]
        self.assertEqual(len(got), 1000)
        self.assertEqual(got[123], (123, "odom123", "rotors123"))
        self.assertEqual(len(pairs.pending[0]) + len(pairs.pending[1]), 0)

    def test_a_message_whose_partner_never_comes_is_dropped_once_passed(self):
        pairs = flight_log.StampPairs()
        for k in range(10):
            pairs.add(0, k, k)
        got = [pairs.add(1, k, -k) for k in (0, 1, 5, 9)]
        self.assertEqual([g[0] for g in got], [0, 1, 5, 9])
        self.assertEqual(len(pairs.pending[0]), 0)  # 2, 3, 4, 6, 7, 8 are gone

    def test_a_repeated_message_pairs_once(self):
        pairs = flight_log.StampPairs()
        self.assertIsNotNone(pairs.add(0, 5, "a") or pairs.add(1, 5, "b"))
        self.assertIsNone(pairs.add(0, 5, "a") or pairs.add(1, 5, "b"))
        self.assertEqual(pairs.add(1, 6, "d") or pairs.add(0, 6, "c"), (6, "c", "d"))


if __name__ == "__main__":
    rospy.init_node("test_demo", anonymous=True)
    rostest.rosrun("quadrotor_sim", "demo", Demo)
