#!/usr/bin/env python3
"""launch/demo.launch headless and unpaced: it flies its square (and, as
the path mission, a minimum-snap path along the square), lands, exits by
itself with code 0 and its summary printed once, in seconds of wall time,
without a node reported dead. The flown path stays within 0.2 m of the
square's edges and of its 1.5 m height, and the summary's distances from
the square are those of the recorded flight."""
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
        if mission in ("square", "path"):
            m_square = re.search(r"largest distance from the square ([0-9.]+) m across, ([0-9.]+) m in height",
                                 lines[0])
            self.assertIsNotNone(m_square, lines[0])
            across, height, rows = self.off_the_square(c)
            # The summary's figures are the recorded flight's (to its 3 decimals).
            self.assertAlmostEqual(float(m_square.group(1)), across, delta=0.0006, msg="%s; %d rows" % (said, rows))
            self.assertAlmostEqual(float(m_square.group(2)), height, delta=0.0006, msg="%s; %d rows" % (said, rows))
            print("%s: recorded %d rows round the square, %.4f m from its edges at most, %.4f m from its height" % (
                mission, rows, across, height))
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

    def off_the_square(self, c):
        """The largest distance of the recorded flight from the 2 m square's
        edges (horizontal) and from its 1.5 m height, over the rows from the
        first within 2 cm of its first corner (0, 0, 1.5) to the first settled
        there again (5 cm, under 0.1 m/s) after having been more than 0.5 m
        away; and the number of those rows."""
        phase, across, height, rows = "before", 0.0, 0.0, 0
        for x, y, z, u, v, w in zip(*(c[k] for k in ("x", "y", "z", "u", "v", "w"))):
            d = math.sqrt(x * x + y * y + (z - 1.5) ** 2)
            if phase == "before":
                if d >= 0.02:
                    continue
                phase = "on"
            if 0.0 < x < 2.0 and 0.0 < y < 2.0:
                edges = min(x, 2.0 - x, y, 2.0 - y)  # inside: to the nearest edge
            else:
                edges = math.hypot(max(0.0, -x, x - 2.0), max(0.0, -y, y - 2.0))  # outside: to the square
            across, height, rows = max(across, edges), max(height, abs(z - 1.5)), rows + 1
            if phase == "on" and d > 0.5:
                phase = "away"
            elif phase == "away" and d < 0.05 and math.sqrt(u * u + v * v + w * w) < 0.1:
                phase = "done"
                break
        self.assertEqual(phase, "done", "the flight did not go round the square back to (0, 0, 1.5)")
        return across, height, rows

    def test_demo_flies_lands_and_exits_with_a_summary(self):
        flight_time, error, said, c = self.run_demo("square")
        # Unpaced, the sim time the mission node takes to notice that a
        # waypoint is reached depends on how busy the machine is: the flight
        # time is at least the 20 s the legs take, and bounded loosely.
        self.assertGreater(flight_time, 15.0, said)
        self.assertLess(flight_time, 600.0, said)
        self.assertGreater(error, 0.0, said)
        self.assertLess(error, 0.3, said)
        # The recorded flight: it visited the square's far corner, and kept
        # to its straight legs.
        far = self.closest_to(c, 2, 2)
        self.assertLess(far, 0.05, "%d rows; closest to (2, 2): %.3f m" % (len(c["x"]), far))
        across, height, _ = self.off_the_square(c)
        self.assertLess(across, 0.2, said)
        self.assertLess(height, 0.2, said)

    def test_the_path_mission_flies_a_planned_path_along_the_square(self):
        flight_time, error, said, c = self.run_demo("path")
        # One minimum-snap path along the square at the waypoint limits
        # (1 m/s, 1 m/s^2): longer than the 8 m at full speed, and the
        # drone keeps within 5 cm of the moving reference (each odometry
        # paired with the reference of its stamp; the climb to the first
        # corner counts too, from its straight leg).
        self.assertGreater(flight_time, 8.0, said)
        self.assertLess(flight_time, 600.0, said)
        self.assertGreater(error, 0.0, said)
        self.assertLess(error, 0.05, said)
        for corner in ((2, 0), (2, 2), (0, 2)):
            d = self.closest_to(c, *corner)
            self.assertLess(d, 0.1, "%d rows; closest to %s: %.3f m" % (len(c["x"]), corner, d))
        # A regression: through the corners alone the path swung 0.95 m
        # outside the square and climbed to 1.69 m.
        across, height, rows = self.off_the_square(c)
        self.assertGreater(rows, 1000, said)
        self.assertLess(across, 0.2, said)
        self.assertLess(height, 0.2, said)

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
