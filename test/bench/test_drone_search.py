#!/usr/bin/env python3
"""The drone-count search of bench/run_benchmarks.py: where the paced search
starts from the unpaced points, and what a paced point that never reports
counts as. The benchmark itself is not run here."""
import os
import sys
import unittest

import rospkg
import rostest

sys.path.insert(0, os.path.join(rospkg.RosPack().get_path("quadrotor_sim"), "bench"))
import run_benchmarks as rb  # noqa: E402

# One run's unpaced points on two threads (drones, real-time factor).
POINTS = [(100, 49.46), (200, 23.38), (400, 16.75), (800, 6.54), (3200, 1.58), (4800, 1.10)]


class DroneSearch(unittest.TestCase):
    def test_the_estimate_comes_from_the_largest_count_at_real_time_or_faster(self):
        # A drone costs more the more there are, so 400 at 16.75 would say
        # 6,700 where 4,800 ran at 1.10: 5,280.
        self.assertEqual(rb.realtime_estimate(POINTS), 5280)

    def test_a_count_below_real_time_is_not_used(self):
        self.assertEqual(rb.realtime_estimate([(100, 10.0), (200, 4.0), (400, 0.7)]), 800)

    def test_without_a_count_at_real_time_the_first_point_scales_down(self):
        self.assertEqual(rb.realtime_estimate([(100, 0.55)]), 50)

    def test_a_paced_point_without_status_counts_as_not_held(self):
        def silent(n, paced, settle, threads):
            raise RuntimeError("no status from a swarm of %d" % n)
        self.assertEqual(rb.paced_rtf(100, 2, swarm=silent), 0.0)

        def held(n, paced, settle, threads):
            self.assertTrue(paced)
            return 0.99
        self.assertEqual(rb.paced_rtf(100, 2, swarm=held), 0.99)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "drone_search", DroneSearch)
