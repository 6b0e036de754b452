#!/usr/bin/env python3
"""The drone-count search of bench/run_benchmarks.py: where the paced search
starts from the unpaced points, what a paced point that never reports
counts as, and how long a swarm's start-up is waited for; the search for
drones with depth, and --only's parts. The benchmark itself is not run
here."""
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
    def test_drones_with_depth_start_from_100_times_the_factor_and_step_down_a_tenth(self):
        tried = []

        def rtf_of(n):
            tried.append(n)
            return 120.0 / n  # up to 120 drones keep up
        self.assertEqual(rb.realtime_with_depth(1.57, rtf_of), 110)
        self.assertEqual(tried, [150, 130, 110])

    def test_drones_with_depth_none_keeping_up_reads_zero(self):
        tried = []

        def rtf_of(n):
            tried.append(n)
            return 0.5
        self.assertEqual(rb.realtime_with_depth(0.25, rtf_of), 0)
        self.assertEqual(tried, [20])

    def test_only_selects_parts_in_their_order_and_refuses_an_unknown_one(self):
        self.assertEqual(rb.parts("world"), ["world"])
        self.assertEqual(rb.parts("shards,core,world"), ["core", "world", "shards"])
        self.assertEqual(rb.parts(None), list(rb.PARTS))
        with self.assertRaisesRegex(ValueError, "no part wrold"):
            rb.parts("world,wrold")
    def test_the_estimate_comes_from_the_largest_count_at_real_time_or_faster(self):
        # A drone costs more the more there are, so 400 at 16.75 would say
        # 6,700 where 4,800 ran at 1.10: 5,280.
        self.assertEqual(rb.realtime_estimate(POINTS), 5280)

    def test_counts_either_side_of_real_time_give_the_count_between_at_factor_1(self):
        # 200 at 4.0 and 400 at 0.7: f = 4 (n / 200)^-2.515, 1 at 200 x 2^0.7953 = 347, floored to tens: 340.
        self.assertEqual(rb.realtime_estimate([(100, 10.0), (200, 4.0), (400, 0.7)]), 340)
        # A factor that falls as the square of the count: 400 at 2 crosses 1 at 400 sqrt(2).
        self.assertEqual(rb.realtime_estimate([(400, 2.0), (800, 0.5)]), 560)

    def test_the_paced_search_steps_down_a_tenth_and_stops_after_its_probes(self):
        tried = []

        def held_at(n):
            tried.append(n)
            return 1.0 if n <= 2000 else 0.9
        self.assertEqual(rb.paced_search(2560, lambda n: 1.0), 2560)
        self.assertEqual(rb.paced_search(2560, held_at), 1860)
        self.assertEqual(tried, [2560, 2300, 2070, 1860])
        tried.clear()
        rb.paced_search(9000, held_at)
        self.assertEqual(len(tried), 4)  # at most four launches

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


class FakeClock:
    """Sim of the wall clock: moves only when a receive waits."""

    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


class Status:
    def __init__(self, real_time_factor):
        self.real_time_factor = real_time_factor


def swarm_statuses(clock, first_at, factors, interval=1.3):
    """A receive(timeout) of a swarm that starts up in first_at s and then
    sends a status every interval s with the given factors."""
    queue = list(factors)
    calls = []

    def receive(timeout):
        calls.append(timeout)
        if len(calls) > 1000 or timeout <= 0.0:
            raise AssertionError("receive called %d times, last with timeout %g" % (len(calls), timeout))
        if clock.t < first_at and clock.t + timeout < first_at:
            clock.t += timeout
            raise rb.rospy.ROSException("timeout")
        clock.t = max(clock.t, first_at) + interval
        if not queue:
            clock.t += timeout
            raise rb.rospy.ROSException("timeout")
        return Status(queue.pop(0))
    return receive


class StartUp(unittest.TestCase):
    def test_a_swarm_that_starts_slowly_is_waited_for(self):
        # 6,840 drones took 410 s to start here: ROS 1's master checks each
        # new registration against a list of the node's others. The wait
        # allowed 60 + n / 20 = 402 s, and the benchmark counted the swarm
        # as not holding real time.
        clock = FakeClock()
        receive = swarm_statuses(clock, 410.0, [0.01, 0.758, 0.79, 0.802, 0.758, 0.716, 0.658])
        rtf = rb.status_rtf(6840, 5, paced=True, alive=lambda: True, receive=receive, clock=clock)
        # settle + 1 windows read, the first (start-up) dropped; paced: the
        # worst of the last three.
        self.assertEqual(rtf, 0.716)

    def test_a_swarm_process_that_died_is_not_waited_for(self):
        clock = FakeClock()
        receive = swarm_statuses(clock, 1e9, [])
        with self.assertRaises(RuntimeError):
            rb.status_rtf(100, 5, alive=lambda: clock.t < 50.0, receive=receive, clock=clock)
        self.assertLess(clock.t, 120.0)

    def test_the_start_up_wait_has_an_end(self):
        clock = FakeClock()
        receive = swarm_statuses(clock, 1e9, [])
        with self.assertRaises(RuntimeError):
            rb.status_rtf(100, 5, alive=lambda: True, receive=receive, clock=clock)
        self.assertLessEqual(clock.t, rb.START_UP_CAP + 60.0)


class Harness(DroneSearch, StartUp):
    """Both, in the one result file rostest reads."""


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "drone_search", Harness)
