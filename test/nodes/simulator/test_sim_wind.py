#!/usr/bin/env python3
"""The simulator's ~wind on wind/actual: two simulators given the same wind
and seed, following one /clock, publish the same wind at every stamp; it
is turbulent about its mean, and the gust peaks at its time."""
import math
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
from geometry_msgs.msg import Vector3Stamped
from rosgraph_msgs.msg import Clock

from sim_test_util import wait_until


class SimWind(unittest.TestCase):
    def test_the_same_seed_gives_the_same_wind_and_the_gust_peaks_on_time(self):
        lock = threading.Lock()
        got = {"a": {}, "b": {}}

        def keep(msg, ns):
            with lock:
                got[ns][msg.header.stamp.to_nsec()] = msg

        subs = [rospy.Subscriber(ns + "/wind/actual", Vector3Stamped, keep, ns, queue_size=10000) for ns in got]
        clock = rospy.Publisher("/clock", Clock, queue_size=100)
        master = rosgraph.Master(rospy.get_name())

        def clock_subscribers():
            return next((nodes for topic, nodes in master.getSystemState()[1] if topic == "/clock"), [])

        # Both simulators subscribed to /clock, and connected to this publisher:
        # the first /clock each sees, its origin, is then the same.
        wait_until(lambda: all(s.get_num_connections() > 0 for s in subs) and
                   {"/a/simulator", "/b/simulator"} <= set(clock_subscribers()) and
                   clock.get_num_connections() >= len(clock_subscribers()), 30.0, "both simulators")
        time.sleep(1.0)  # a connection just made may not pass the first message yet
        # /clock from 0.01 s to 5 s in steps of 10 ms, waiting for both to
        # answer each (each simulator's sim time starts at the first /clock it sees).
        for k in range(1, 501):
            t = rospy.Time.from_sec(0.01 * k).to_nsec()
            clock.publish(Clock(clock=rospy.Time(nsecs=t)))
            # The first /clock sets the origin; each later one brings the
            # odometry steps (and their wind) up to it. rospy's from_sec
            # truncates, so t can fall a nanosecond below the step's stamp:
            # the simulator still takes that step.
            if k == 1:
                time.sleep(0.5)  # both take it as their origin before the next comes
            else:
                wait_until(lambda: all(got[ns] and max(got[ns]) >= t - 1000 for ns in got), 10.0, "the wind at %d ns (have %s)" % (t, [max(got[n]) if got[n] else None for n in got]))
        with lock:
            stamps = sorted(set(got["a"]) & set(got["b"]))
            a = [got["a"][s] for s in stamps]
            b = [got["b"][s] for s in stamps]
        self.assertGreaterEqual(len(stamps), 450)
        for ma, mb in zip(a, b):
            self.assertEqual(ma.header.frame_id, "world")
            self.assertEqual((ma.vector.x, ma.vector.y, ma.vector.z), (mb.vector.x, mb.vector.y, mb.vector.z))
        # Turbulent about the 1 m/s mean along x.
        xs = [m.vector.x for m in a]
        self.assertGreater(max(xs) - min(xs), 0.05)
        self.assertLess(abs(sum(xs) / len(xs) - 1.0), 1.0)
        # The gust: 4 m/s along y at its middle (sim time 3.5 s, the stamps
        # starting at the first /clock) on top of turbulence of sigma_v 0.4 m/s.
        t0 = stamps[0] * 1e-9
        ys = [(s * 1e-9 - t0, m.vector.y) for s, m in zip(stamps, a)]
        peak_t, peak = max(ys, key=lambda p: p[1])
        self.assertAlmostEqual(peak_t, 3.5, delta=0.2)
        self.assertGreater(peak, 3.0)
        self.assertLess(max(abs(y) for t, y in ys if t < 2.9), 2.0)
        self.assertTrue(all(math.isfinite(m.vector.x + m.vector.y + m.vector.z) for m in a))


if __name__ == "__main__":
    rospy.init_node("test_sim_wind")
    rostest.rosrun("quadrotor_sim", "sim_wind", SimWind)
