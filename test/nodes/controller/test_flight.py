#!/usr/bin/env python3
"""Simulator and controller in lockstep (sim time): take-off, a step with a
yaw change, yaw wrap-around, velocity mode, a square, a side force, odometry
stopping mid-flight, landing. One flight, in order."""
import math
import os
import sys
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, TwistStamped, Wrench
from rosgraph_msgs.msg import Log
from std_srvs.srv import Empty, Trigger

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "simulator"))
from quadrotor_sim.msg import RotorSpeeds  # noqa: E402
from quadrotor_sim.srv import ApplyWrench  # noqa: E402
from sim_test_util import Recorder, distance, wait_until  # noqa: E402


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


class Flight(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_flight")
        cls.rec = Recorder()
        cls.commands = []
        rospy.Subscriber("command/rotor_speeds", RotorSpeeds, cls._on_command, queue_size=10000)
        cls.pose_pub = rospy.Publisher("command/pose", PoseStamped, queue_size=10, latch=True)
        cls.velocity_pub = rospy.Publisher("command/velocity", TwistStamped, queue_size=10)
        cls.warnings = []
        rospy.Subscriber("/rosout", Log, lambda m: cls.warnings.append(m.msg) if m.level >= Log.WARN else None,
                         queue_size=1000)
        cls.rec.wait_connected()
        wait_until(lambda: cls.pose_pub.get_num_connections() > 0, 30.0, "the controller")
        rospy.wait_for_service("unpause", 30.0)
        rospy.ServiceProxy("unpause", Empty)()

    @classmethod
    def _on_command(cls, msg):
        cls.commands.append(msg)

    def now(self):
        return self.rec.odom[-1].header.stamp.to_sec()

    def fly_to(self, x, y, z, yaw):
        msg = PoseStamped()
        msg.header.frame_id = "world"
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = x, y, z
        msg.pose.orientation.z, msg.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        t0 = self.now()
        self.pose_pub.publish(msg)
        return t0

    def test_1_takes_off_to_1_m_without_overshoot(self):
        self.rec.until(self.rec.odom, 6.0)
        z_max = max(m.pose.pose.position.z for m in self.rec.between(self.rec.odom, 0.0, 6.0))
        self.assertLess(z_max, 1.1)
        at5 = self.rec.at(self.rec.odom, 5.0)
        self.assertLess(distance(at5, (0.0, 0.0, 1.0)), 0.02)

    def test_2_step_to_a_pose_with_yaw(self):
        start = self.rec.odom[-1].pose.pose.position
        step = math.sqrt((2 - start.x) ** 2 + (1 - start.y) ** 2 + (3 - start.z) ** 2)
        t0 = self.fly_to(2.0, 1.0, 3.0, math.pi / 2)
        self.rec.until(self.rec.odom, t0 + 10.0)
        at5 = self.rec.between(self.rec.odom, t0 + 5.0, t0 + 5.01)[0]
        self.assertLess(distance(at5, (2.0, 1.0, 3.0)), 0.02 * step)
        self.assertLess(abs(wrap(yaw_of(at5.pose.pose.orientation) - math.pi / 2)), 0.02 * math.pi / 2)
        settled = self.rec.between(self.rec.odom, t0 + 8.0, t0 + 10.0)
        self.assertGreaterEqual(len(settled), 250)  # 2 s at 250 Hz: 500
        for m in settled:
            self.assertLess(distance(m, (2.0, 1.0, 3.0)), 0.01)
        # One command per odometry: this test's 10 s alone are 2,500.
        self.assertGreaterEqual(len(self.commands), 1250)
        for c in self.commands:
            self.assertTrue(all(math.isfinite(w) for w in c.angular_velocities))

    def test_3_yaw_takes_the_short_way_round(self):
        t0 = self.fly_to(2.0, 1.0, 3.0, math.radians(170))
        self.rec.until(self.rec.odom, t0 + 4.0)
        t1 = self.fly_to(2.0, 1.0, 3.0, math.radians(-170))
        self.rec.until(self.rec.odom, t1 + 4.0)
        yaws = [yaw_of(m.pose.pose.orientation) for m in self.rec.between(self.rec.odom, t1, t1 + 4.0)]
        # The long way would pass yaw 0, 180 deg away from 180 deg.
        self.assertLess(max(abs(wrap(y - math.pi)) for y in yaws), math.radians(10.5))
        self.assertLess(abs(wrap(yaws[-1] - math.radians(-170))), math.radians(1.0))

    def test_4_velocity_mode_moves_and_then_holds(self):
        t0 = self.now()
        x0 = self.rec.odom[-1].pose.pose.position.x
        while self.now() < t0 + 3.0:
            msg = TwistStamped()
            msg.header.frame_id = "world"
            msg.twist.linear.x = 0.5
            self.velocity_pub.publish(msg)
            time.sleep(0.02)
        x1 = self.rec.odom[-1].pose.pose.position.x
        self.assertGreater(x1 - x0, 1.0)
        self.assertLess(x1 - x0, 1.6)
        t1 = self.now()
        # Commands stopped: after the velocity timeout (0.5 s) it holds a position.
        self.rec.until(self.rec.odom, t1 + 5.0)
        held = self.rec.between(self.rec.odom, t1 + 4.0, t1 + 5.0)
        self.assertLess(max(abs(m.twist.twist.linear.x) for m in held), 0.05)
        self.assertLess(abs(held[-1].pose.pose.position.x - held[0].pose.pose.position.x), 0.05)

    def test_5_square_of_four_waypoints(self):
        # Each leg's end reached within 10 cm (and held for a second). The
        # command reaches the controller a little after t0: the test's wall
        # time runs at a quarter of sim time here.
        for corner in ((0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0), (0.0, 0.0)):
            target = (corner[0], corner[1], 2.0)
            t0 = self.fly_to(corner[0], corner[1], 2.0, 0.0)
            self.rec.until(self.rec.odom, t0 + 10.0)
            window = self.rec.between(self.rec.odom, t0, t0 + 10.0)
            near = [m.header.stamp.to_sec() for m in window if distance(m, target) < 0.10]
            self.assertTrue(near, corner)
            self.rec.until(self.rec.odom, near[0] + 4.0)
            held = self.rec.between(self.rec.odom, near[0] + 3.0, near[0] + 4.0)
            self.assertGreaterEqual(len(held), 125, corner)  # 1 s at 250 Hz: 250
            self.assertTrue(all(distance(m, target) < 0.10 for m in held), corner)

    def test_6_rejects_a_constant_2_N_side_force(self):
        wrench = Wrench()
        wrench.force.y = 2.0
        t0 = self.now()
        res = rospy.ServiceProxy("apply_wrench", ApplyWrench)(wrench, 15.0)
        self.assertTrue(res.success)
        self.rec.until(self.rec.odom, t0 + 14.0)
        pushed = max(distance(m, (0.0, 0.0, 2.0)) for m in self.rec.between(self.rec.odom, t0, t0 + 14.0))
        self.assertGreater(pushed, 0.05)  # it did push
        rejected = self.rec.between(self.rec.odom, t0 + 10.0, t0 + 14.0)
        self.assertGreaterEqual(len(rejected), 500)  # 4 s at 250 Hz: 1,000
        for m in rejected:
            self.assertLess(distance(m, (0.0, 0.0, 2.0)), 0.05)
        self.rec.until(self.rec.odom, t0 + 22.0)

    def test_7_odometry_stopping_stops_the_commands_and_flight_resumes(self):
        rospy.ServiceProxy("pause", Empty)()
        time.sleep(1.5)  # wall: the controller's odometry timeout is 0.5 s
        n = len(self.commands)
        time.sleep(1.0)
        self.assertEqual(len(self.commands), n, "the controller kept commanding without odometry")
        t0 = self.now()
        rospy.ServiceProxy("unpause", Empty)()
        self.rec.until(self.rec.odom, t0 + 3.0)
        self.assertGreater(len(self.commands), n)
        self.assertLess(distance(self.rec.odom[-1], (0.0, 0.0, 2.0)), 0.05)

    def test_75_bad_setpoints_are_rejected_and_the_last_good_one_stays(self):
        def pose(x, y, z, qw, qx, qy, qz, frame="world"):
            msg = PoseStamped()
            msg.header.frame_id = frame
            msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = x, y, z
            o = msg.pose.orientation
            o.w, o.x, o.y, o.z = qw, qx, qy, qz
            return msg
        nan = float("nan")
        bad = [pose(nan, 0, 2, 1, 0, 0, 0), pose(1, 1, 1, 0, 0, 0, 0), pose(1, 1, 1, 0.5, 0.5, 0, 0),
               pose(1, 1, 1, nan, 0, 0, 1), pose(1, 1, 1, 1, 0, 0, 0, frame="base_link")]
        before = len(self.warnings)
        t0 = self.now()
        # 5,000 of them, as fast as they go, and as many bad velocities.
        flood = rospy.Publisher("command/pose", PoseStamped, queue_size=6000)
        vflood = rospy.Publisher("command/velocity", TwistStamped, queue_size=6000)
        wait_until(lambda: flood.get_num_connections() > 0 and vflood.get_num_connections() > 0, 10.0,
                   "the controller")
        v = TwistStamped()
        v.header.frame_id = "world"
        for k in range(5000):
            flood.publish(bad[k % len(bad)])
            v.twist.linear.x, v.twist.angular.z = (nan, 0.0) if k % 2 else (0.3, float("inf"))
            vflood.publish(v)
        self.rec.until(self.rec.odom, t0 + 3.0)
        kept = self.rec.between(self.rec.odom, t0, t0 + 3.0)
        self.assertGreaterEqual(len(kept), 375)  # 3 s at 250 Hz: 750
        for m in kept:
            self.assertLess(distance(m, (0.0, 0.0, 2.0)), 0.05)
        wait_until(lambda: any("rejected" in w for w in self.warnings[before:]), 10.0, "a rejection warning")

    def test_8_lands_to_rest_with_the_rotors_stopped(self):
        res = rospy.ServiceProxy("land", Trigger)()
        self.assertTrue(res.success, res.message)
        t0 = self.now()
        self.rec.until(self.rec.rotors, t0 + 8.0)
        last = self.rec.between(self.rec.odom, t0 + 7.0, t0 + 8.0)
        self.assertGreaterEqual(len(last), 125)  # 1 s at 250 Hz: 250
        for m in last:
            self.assertEqual(m.pose.pose.position.z, 0.0)
        stopped = self.rec.between(self.rec.rotors, t0 + 7.5, t0 + 8.0)
        self.assertGreaterEqual(len(stopped), 62)  # 0.5 s at 250 Hz (the odometry's stamps): 125
        for m in stopped:
            self.assertLess(max(m.angular_velocities), 1e-6)
        self.assertTrue(self.rec.status[-1].on_ground)
        self.assertLess(distance(last[-1], (0.0, 0.0, 0.0)), 0.1)

    def test_9_reset_mid_flight_returns_both_to_their_start(self):
        res = rospy.ServiceProxy("takeoff", Trigger)()
        self.assertTrue(res.success, res.message)
        t0 = self.fly_to(2.0, 1.0, 3.0, 1.0)
        self.rec.until(self.rec.odom, t0 + 6.0)
        rospy.ServiceProxy("reset", Empty)()
        t1 = self.now()
        # The simulator: back at the start, at rest. The controller: back to
        # its start too, so it takes off again (auto take-off) to 1 m above
        # the start, without overshoot from integrals carried over.
        self.rec.until(self.rec.odom, t1 + 6.0)
        window = self.rec.between(self.rec.odom, t1, t1 + 6.0)
        back = [i for i, m in enumerate(window) if distance(m, (0.0, 0.0, 0.0)) < 0.01]
        self.assertTrue(back, "never back at the start")
        after = window[back[0]:]  # from the reset on (messages sent before it may still arrive)
        self.assertLess(window[back[0]].header.stamp.to_sec() - t1, 0.2)
        self.assertLess(max(m.pose.pose.position.z for m in after), 1.1)
        self.assertLess(max(abs(m.pose.pose.position.x) + abs(m.pose.pose.position.y) for m in after), 0.02)
        self.assertLess(distance(after[-1], (0.0, 0.0, 1.0)), 0.02)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "flight", Flight)
