#!/usr/bin/env python3
"""A shard that dies does not hang the others: shard 0 waits for it for the
timeout (0.5 s), says which shard is missing, and goes on; the shard,
started again, rejoins at the swarm's sim time and is waited for again."""
import time
import unittest

import rospy
import rostest

from quadrotor_sim import processes
from shard_test_util import BarrierWatch
from sim_test_util import Recorder, wait_until

WINDOW = 0.02  # s: odometry at 50 Hz


def start_shard1():
    return processes.start(["rosrun", "quadrotor_sim", "simulator_node", "__name:=shard1", "_swarm_count:=2",
                            "_shard_count:=2", "_shard_index:=1", "_shard_timeout:=0.5", "_start_at_hover:=true",
                            "_command_timeout:=1000.0", "_odom_rate:=50.0"])


class SimShardsRestart(unittest.TestCase):
    def test_a_killed_shard_is_given_up_and_rejoins(self):
        rospy.init_node("test_sim_shards_restart")
        watch = BarrierWatch()
        uav2 = Recorder("uav2")
        shard1 = start_shard1()
        try:
            # Both running, each waiting for the other.
            wait_until(lambda: watch.last(1) and watch.last(1).step >= 100, 60.0, "shard 1 at 2 s")
            self.assertEqual(list(bytearray(watch.last(0).waits_for)), [1, 1])
            self.assertEqual(watch.last(0).timeouts, 0)
            gap = abs(watch.last(0).header.stamp.to_sec() - watch.last(1).header.stamp.to_sec())
            self.assertLessEqual(gap, WINDOW + 1e-9)  # the barrier: never a window apart
            processes.kill(shard1)
            killed_at = watch.last(0).header.stamp.to_sec()
            killed_wall = time.monotonic()
            # Shard 0 goes on after 0.5 s (wall), paced at real time: 2 s of
            # sim time in about 2.5 s.
            wait_until(lambda: watch.last(0).header.stamp.to_sec() > killed_at + 2.0, 10.0,
                       "shard 0 to go on without shard 1")
            self.assertLess(time.monotonic() - killed_wall, 5.0)
            last0 = watch.last(0)
            self.assertEqual(last0.timeouts, 1)
            self.assertEqual(list(bytearray(last0.waits_for)), [1, 0])
            wait_until(lambda: watch.warned("shard 1 said nothing"), 10.0, "the warning naming shard 1")
            self.assertIn("going on without it", watch.warned("shard 1 said nothing")[0])
            # Started again: it joins at shard 0's time, not at 0.
            n1 = watch.count(1)
            now0 = watch.last(0).header.stamp.to_sec()
            shard1 = start_shard1()
            wait_until(lambda: watch.count(1) > n1 + 20, 60.0, "shard 1's reports again")
            with watch.lock:
                again = watch.reports[1][n1:]
            # It says it started (step 0) until it hears the others; then
            # every report is at the swarm's time or later: no replay from 0.
            past_start = [r for r in again if r.step > 0]
            self.assertEqual(len(past_start) + len([r for r in again if r.step == 0]), len(again))
            t_rejoin = past_start[0].header.stamp.to_sec()
            self.assertGreaterEqual(t_rejoin, now0)
            steps = [r.step for r in past_start]
            self.assertEqual(steps, sorted(steps))
            wait_until(lambda: [o for o in uav2.odom if o.header.stamp.to_sec() > t_rejoin + 0.5], 30.0,
                       "uav2's odometry after the rejoin")
            after = [o for o in uav2.odom if o.header.stamp.to_sec() > t_rejoin - 1e-9]
            # Its drone back at its start (the grid's second place, 1.5 m
            # along x), on the ground, at the swarm's time.
            self.assertAlmostEqual(after[0].pose.pose.position.x, 1.5, delta=1e-9)
            self.assertAlmostEqual(after[0].header.stamp.to_sec(), t_rejoin + WINDOW, delta=1e-9)
            # Waited for again, and in step again.
            wait_until(lambda: list(bytearray(watch.last(0).waits_for)) == [1, 1], 10.0, "shard 0 to wait again")
            time.sleep(1.0)
            gap = abs(watch.last(0).header.stamp.to_sec() - watch.last(1).header.stamp.to_sec())
            self.assertLessEqual(gap, WINDOW + 1e-9)
            self.assertEqual(watch.last(0).timeouts, 1)
        finally:
            processes.stop(shard1)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_shards_restart", SimShardsRestart)
