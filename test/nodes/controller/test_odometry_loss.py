#!/usr/bin/env python3
"""The controller's odometry timeout counts sim time: while sim time is held
(a lockstep simulator waiting for other controllers, a paused one, one that
is stopping) a pause in odometry is no loss, however long in wall time; 0.5
s of sim time without odometry is, and the warning names the controller
(its namespace) and the odometry topic."""
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock, Log

from quadrotor_sim.msg import ControllerStatus


class OdometryLoss(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_odometry_loss")
        cls.logs, cls.status = [], []
        cls.rosout = rospy.Subscriber("/rosout", Log, cls.logs.append, queue_size=1000)
        rospy.Subscriber("/uav7/controller_status", ControllerStatus, cls.status.append, queue_size=100)
        cls.clock = rospy.Publisher("/clock", Clock, queue_size=10)
        cls.odom = rospy.Publisher("/uav7/odom", Odometry, queue_size=10)
        deadline = time.monotonic() + 30.0
        while cls.odom.get_num_connections() == 0 or cls.clock.get_num_connections() == 0 or not cls.status:
            assert time.monotonic() < deadline, "the controller did not come up"
            cls.clock.publish(Clock(clock=rospy.Time(1.0)))
            time.sleep(0.05)
        code, _, uri = rospy.get_master().lookupNode("/uav7/controller")
        while not any(c[1] == uri for c in cls.rosout.impl.get_stats_info()):
            assert time.monotonic() < deadline, "the controller's /rosout did not connect"
            time.sleep(0.05)

    def warnings(self):
        return [m.msg for m in list(self.logs) if m.level >= Log.WARN]

    def send_odometry(self, t):
        m = Odometry()
        m.header.stamp = rospy.Time(t)
        m.header.frame_id = "world"
        m.pose.pose.orientation.w = 1.0
        self.odom.publish(m)

    def hold(self, t, wall_seconds):
        """Sim time held at t (published at 50 Hz) for this many wall seconds."""
        end = time.monotonic() + wall_seconds
        while time.monotonic() < end:
            self.clock.publish(Clock(clock=rospy.Time(t)))
            time.sleep(0.02)

    def test_a_pause_in_sim_time_is_no_loss_and_a_loss_is_named(self):
        self.hold(1.0, 0.3)
        self.send_odometry(1.0)
        self.hold(1.0, 0.3)
        self.assertEqual(self.status[-1].state, "taking off")
        # 1.5 s of wall time, sim time held: three odometry timeouts of wall time.
        self.hold(1.0, 1.5)
        self.assertEqual(self.warnings(), [])
        self.assertEqual(self.status[-1].state, "taking off")
        # Sim time goes on without odometry: 0.6 s of it is a loss.
        for k in range(1, 31):
            self.hold(1.0 + 0.02 * k, 0.02)
        self.hold(1.6, 0.3)
        said = "/uav7/controller: no odometry on /uav7/odom for 0.50 s: stopped commanding until it comes back"
        self.assertEqual(self.warnings(), [said])
        self.assertEqual(self.status[-1].state, "waiting for odometry")


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "odometry_loss", OdometryLoss)
