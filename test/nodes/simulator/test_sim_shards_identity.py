#!/usr/bin/env python3
"""launch/swarm.launch with shards:=1 and shards:=2, in lockstep: the same
flight, every drone's odometry the same to 1e-12 m at every stamp, the
collisions between drones of different shards included."""
import threading
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry

from quadrotor_sim import processes
from quadrotor_sim.msg import SimulatorStatus
from sim_test_util import wait_until

COUNT = 4
SIM_SECONDS = 4.0


class Trajectories(object):
    def __init__(self):
        self.lock = threading.Lock()
        self.odom = {i: {} for i in range(1, COUNT + 1)}
        self.collisions = {}
        self._subs = []
        for i in range(1, COUNT + 1):
            self._subs.append(rospy.Subscriber("/uav%d/odom" % i, Odometry, self._add, i, queue_size=100000))
            self._subs.append(rospy.Subscriber("/uav%d/status" % i, SimulatorStatus, self._status, i,
                                               queue_size=100))

    def _add(self, msg, i):
        with self.lock:
            self.odom[i][msg.header.stamp.to_nsec()] = msg.pose.pose.position

    def _status(self, msg, i):
        with self.lock:
            self.collisions[i] = (msg.sim_time, msg.collisions)

    def reached(self, t):
        with self.lock:
            return all(d and max(d) >= t * 1e9 for d in self.odom.values())

    def stop(self):
        for s in self._subs:
            s.unregister()


def flight(shards):
    rec = Trajectories()
    launch = processes.start(["roslaunch", "quadrotor_sim", "swarm.launch", "count:=%d" % COUNT,
                              "shards:=%d" % shards, "lockstep:=true", "collisions:=true", "spacing:=0.45",
                              "real_time_factor:=0"])
    try:
        wait_until(lambda: rec.reached(SIM_SECONDS), 150.0, "%d shards to fly %.0f s" % (shards, SIM_SECONDS))
    finally:
        processes.stop(launch, 20.0)
    rec.stop()
    return rec


class SimShardsIdentity(unittest.TestCase):
    def test_one_shard_and_two_fly_the_same(self):
        rospy.init_node("test_sim_shards_identity")
        one = flight(1)
        two = flight(2)
        worst, compared = 0.0, 0
        for i in range(1, COUNT + 1):
            stamps = [s for s in sorted(one.odom[i]) if s in two.odom[i] and s <= SIM_SECONDS * 1e9]
            # Odometry at 50 Hz for 4 s: 200 stamps each (a few may be lost
            # to a slow subscriber, none may differ).
            self.assertGreater(len(stamps), 150, "uav%d" % i)
            for s in stamps:
                a, b = one.odom[i][s], two.odom[i][s]
                worst = max(worst, abs(a.x - b.x), abs(a.y - b.y), abs(a.z - b.z))
                compared += 1
        self.assertLess(worst, 1e-12)
        # A flight worth comparing: they took off (1.1 to 1.4 m) and were
        # pushed apart across shards (uav1-uav3 and uav2-uav4: shard 0 and 1).
        for i in range(1, COUNT + 1):
            self.assertGreater(one.odom[i][max(one.odom[i])].z, 0.9)
            self.assertGreaterEqual(one.collisions[i][1], 1)
        print("compared %d positions, largest difference %.3g m" % (compared, worst))


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_shards_identity", SimShardsIdentity)
