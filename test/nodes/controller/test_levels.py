#!/usr/bin/env python3
"""Every command level of controller_node flown against the simulator in
lockstep: a body-rate step's rise time as the gains predict, an attitude
step within 2 degrees, an acceleration integrating to its velocity, a body-
frame velocity after a quarter turn, a 2 m/s figure eight tracked within
5 cm RMS, switching levels mid-flight, and bad input on every topic refused
and counted. The first argument names the attitude law (pid or geometric)."""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from dynamic_reconfigure.client import Client
from geometry_msgs.msg import AccelStamped, PoseStamped, Transform, Twist, TwistStamped
from rosgraph_msgs.msg import Log
from std_srvs.srv import Empty
from trajectory_msgs.msg import MultiDOFJointTrajectory, MultiDOFJointTrajectoryPoint

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "simulator"))
from quadrotor_sim.msg import AttitudeThrust, ControllerStatus, RateThrust, RollPitchYawrateThrust, RotorSpeeds  # noqa: E402
from sim_test_util import Recorder, distance, wait_until  # noqa: E402

MASS, G = 0.716, 9.81
K_RATE_YAW, TAU_M = 8.0, 0.0125   # config/controller.yaml rate.p yaw; the airframe's motor lag
MAX_SPEED = 838.0


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def predicted_rise(K, tau, lo=0.1, hi=0.9):
    """10-90 % rise time of tau w'' + w' + K w = K w_d (the rate loop with the motor lag)."""
    w = wd = t = 0.0
    h = 1e-5
    t_lo = None
    while w < hi:
        wdd = (K * (1.0 - w) - wd) / tau
        wd += h * wdd
        w += h * wd
        t += h
        if t_lo is None and w >= lo:
            t_lo = t
    return t - t_lo


class Levels(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_levels")
        cls.law = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("__") else "pid"
        cls.rec = Recorder()
        cls.commands = []
        cls.status = []
        cls.warnings = []
        rospy.Subscriber("command/rotor_speeds", RotorSpeeds, cls.commands.append, queue_size=10000)
        rospy.Subscriber("controller_status", ControllerStatus, cls.status.append, queue_size=100)
        rospy.Subscriber("/rosout", Log, lambda m: cls.warnings.append(m.msg) if m.level >= Log.WARN else None,
                         queue_size=1000)
        cls.pubs = {
            "pose": rospy.Publisher("command/pose", PoseStamped, queue_size=10),
            "velocity": rospy.Publisher("command/velocity", TwistStamped, queue_size=10),
            "acceleration": rospy.Publisher("command/acceleration", AccelStamped, queue_size=10),
            "attitude": rospy.Publisher("command/attitude_thrust", AttitudeThrust, queue_size=10),
            "rpy": rospy.Publisher("command/roll_pitch_yawrate_thrust", RollPitchYawrateThrust, queue_size=10),
            "rates": rospy.Publisher("command/rate_thrust", RateThrust, queue_size=10),
            "trajectory": rospy.Publisher("command/trajectory", MultiDOFJointTrajectory, queue_size=10),
        }
        cls.rec.wait_connected()
        for name, pub in cls.pubs.items():
            wait_until(lambda: pub.get_num_connections() > 0, 30.0, "the controller on " + name)
        cls.gains = Client("controller", timeout=30)
        cls.gains.update_configuration({"geometric_law": cls.law == "geometric"})
        rospy.wait_for_service("unpause", 30.0)
        rospy.ServiceProxy("unpause", Empty)()
        cls.rec.until(cls.rec.odom, 6.0)  # take-off to 1 m

    def now(self):
        return self.rec.odom[-1].header.stamp.to_sec()

    def hold_for(self, publish, seconds):
        """Calls publish() every 10 ms of sim time (at least) for `seconds` of sim time."""
        t0 = self.now()
        while self.now() < t0 + seconds:
            publish()
            t = self.now()
            wait_until(lambda: self.now() >= t + 0.01, 10.0, "sim time")
        return t0

    def fly_to(self, x, y, z, yaw=0.0, settle=5.0):
        msg = PoseStamped()
        msg.header.frame_id = "world"
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = x, y, z
        msg.pose.orientation.z, msg.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        self.pubs["pose"].publish(msg)
        t0 = self.now()
        self.rec.until(self.rec.odom, t0 + settle)
        self.assertLess(distance(self.rec.odom[-1], (x, y, z)), 0.05)

    def test_1_a_yaw_rate_step_rises_as_the_gains_predict(self):
        self.fly_to(0, 0, 1.5)
        # The prediction is the proportional loop's: its integral off for the step.
        ki = self.gains.get_configuration()["rate_i_yaw"]
        self.gains.update_configuration({"rate_i_yaw": 0.0})
        msg = RateThrust()
        msg.angular_rates.z = 1.0
        msg.thrust.z = MASS * G
        t0 = self.hold_for(lambda: self.pubs["rates"].publish(msg), 1.5)
        self.gains.update_configuration({"rate_i_yaw": ki})
        r = [(m.header.stamp.to_sec(), m.twist.twist.angular.z) for m in self.rec.between(self.rec.odom, t0, t0 + 1.5)]
        t10 = next(t for t, w in r if w >= 0.1)
        t90 = next(t for t, w in r if w >= 0.9)
        predicted = predicted_rise(K_RATE_YAW, TAU_M)
        print("yaw rate step: 10-90 %% rise %.3f s, predicted %.3f s" % (t90 - t10, predicted))
        # Within 10 %, and the odometry's 10 ms samples.
        self.assertAlmostEqual(t90 - t10, predicted, delta=0.1 * predicted + 0.01)
        self.assertTrue(any(s.level == "rates" for s in self.status[-20:]))
        self.rec.until(self.rec.odom, t0 + 1.5 + 3.0)  # the rate timeout: a position hold
        self.assertLess(abs(self.rec.odom[-1].twist.twist.angular.z), 0.05)

    def test_2_an_attitude_step_settles_within_2_degrees(self):
        self.fly_to(0, 0, 1.5)
        roll = math.radians(10.0)
        msg = AttitudeThrust()
        msg.header.frame_id = "world"
        msg.attitude.x, msg.attitude.w = math.sin(roll / 2), math.cos(roll / 2)
        msg.thrust.z = MASS * G / math.cos(roll)
        t0 = self.hold_for(lambda: self.pubs["attitude"].publish(msg), 1.0)
        for m in self.rec.between(self.rec.odom, t0 + 0.6, t0 + 1.0):
            q = m.pose.pose.orientation
            angle = 2 * math.acos(min(1.0, abs(q.w * msg.attitude.w + q.x * msg.attitude.x)))
            self.assertLess(angle, math.radians(2.0))

    def test_3_an_acceleration_integrates_to_its_velocity(self):
        self.fly_to(0, 0, 1.5)
        msg = AccelStamped()
        msg.header.frame_id = "world"
        msg.accel.linear.x = 1.0
        t0 = self.hold_for(lambda: self.pubs["acceleration"].publish(msg), 2.0)
        a = self.rec.between(self.rec.odom, t0 + 0.5, t0 + 0.5)  # noqa: F841
        at = lambda t: min(self.rec.between(self.rec.odom, t - 0.006, t + 0.006),  # noqa: E731
                           key=lambda m: abs(m.header.stamp.to_sec() - t))
        v = lambda m: m.twist.twist.linear.x  # level flight: body x is world x  # noqa: E731
        dv = v(at(t0 + 2.0)) - v(at(t0 + 0.7))
        print("1 m/s^2 for 1.3 s: %.3f m/s" % dv)
        self.assertAlmostEqual(dv, 1.3, delta=0.1 * 1.3)

    def test_4_a_body_frame_velocity_after_a_quarter_turn_moves_along_world_y(self):
        self.fly_to(0, 0, 1.5, math.pi / 2, settle=6.0)
        msg = TwistStamped()
        msg.header.frame_id = "base_link"
        msg.twist.linear.x = 0.5
        start = self.rec.odom[-1].pose.pose.position
        self.hold_for(lambda: self.pubs["velocity"].publish(msg), 2.0)
        end = self.rec.odom[-1].pose.pose.position
        self.assertGreater(end.y - start.y, 0.6)
        self.assertLess(abs(end.x - start.x), 0.1)
        self.fly_to(0, 0, 1.5, 0.0, settle=6.0)

    def figure_eight(self, feed_forward):
        """A 2 m/s figure eight, one message of 20 s, stamped with its start; the RMS error."""
        A, omega = 2.0, 2.0 / (2.0 * math.sqrt(2.0))
        self.fly_to(0, 0, 1.5)
        t_start = self.now() + 0.5
        msg = MultiDOFJointTrajectory()
        msg.header.frame_id = "world"
        msg.header.stamp = rospy.Time.from_sec(t_start)
        for i in range(1001):
            t = 0.02 * i
            p = MultiDOFJointTrajectoryPoint()
            tf = Transform()
            tf.translation.x, tf.translation.y, tf.translation.z = A * math.sin(omega * t), A / 2 * math.sin(2 * omega * t), 1.5
            tf.rotation.w = 1.0
            p.transforms.append(tf)
            v, a = Twist(), Twist()
            if feed_forward:
                v.linear.x, v.linear.y = A * omega * math.cos(omega * t), A * omega * math.cos(2 * omega * t)
                a.linear.x, a.linear.y = -A * omega ** 2 * math.sin(omega * t), -2 * A * omega ** 2 * math.sin(2 * omega * t)
            p.velocities.append(v)
            p.accelerations.append(a)
            p.time_from_start = rospy.Duration.from_sec(t)
            msg.points.append(p)
        self.pubs["trajectory"].publish(msg)
        self.rec.until(self.rec.odom, t_start + 20.0, timeout=120.0)
        errors = []
        for m in self.rec.between(self.rec.odom, t_start + 2.0, t_start + 20.0):
            t = m.header.stamp.to_sec() - t_start
            want = (A * math.sin(omega * t), A / 2 * math.sin(2 * omega * t), 1.5)
            errors.append(distance(m, want) ** 2)
        self.assertGreater(len(errors), 1000)
        # controller_status names the level being flown: the trajectory (not
        # the position level that it enters the cascade at).
        flying = [s.level for s in self.status if t_start + 1.0 <= s.header.stamp.to_sec() <= t_start + 19.0]
        self.assertGreater(len(flying), 10)
        self.assertEqual(set(flying), {"trajectory"})
        return math.sqrt(sum(errors) / len(errors))

    def test_5_a_2_m_s_figure_eight_is_tracked_with_feed_forward(self):
        rms = self.figure_eight(True)
        bare = self.figure_eight(False)
        print("figure eight at 2 m/s (%s law): RMS %.4f m with feed-forward, %.4f m without" % (self.law, rms, bare))
        # With the shipped gains: about 3 cm, against about 1 m without the feed-forward.
        self.assertLess(rms, 0.05)
        self.assertLess(rms, 0.1 * bare)

    def test_6_switching_levels_never_leaves_the_rotor_limits(self):
        n0 = len(self.commands)
        self.fly_to(0.5, 0, 1.5, settle=3.0)
        rates = RateThrust()
        rates.angular_rates.x, rates.angular_rates.z = 0.5, 2.0
        rates.thrust.z = 1.3 * MASS * G
        self.hold_for(lambda: self.pubs["rates"].publish(rates), 0.3)
        msg = MultiDOFJointTrajectory()
        msg.header.frame_id = "world"
        for i, (x, t) in enumerate(((0.0, 0.0), (1.0, 1.0), (0.0, 2.0))):
            p = MultiDOFJointTrajectoryPoint()
            tf = Transform()
            tf.translation.x, tf.translation.z = x, 1.5
            tf.rotation.w = 1.0
            p.transforms.append(tf)
            p.time_from_start = rospy.Duration.from_sec(t)
            msg.points.append(p)
        self.pubs["trajectory"].publish(msg)
        self.rec.until(self.rec.odom, self.now() + 2.5)
        self.fly_to(0, 0, 1.5, settle=6.0)
        commands = self.commands[n0:]
        self.assertGreater(len(commands), 500)
        for c in commands:
            self.assertTrue(all(math.isfinite(w) and 0.0 <= w <= MAX_SPEED for w in c.angular_velocities))

    def test_7_bad_input_on_every_topic_is_refused_named_and_counted(self):
        nan, inf = float("nan"), float("inf")
        bad = {"pose": [], "velocity": [], "acceleration": [], "attitude": [], "rpy": [], "rates": [], "trajectory": []}
        p = PoseStamped()
        p.header.frame_id = "world"
        p.pose.position.x = nan
        p.pose.orientation.w = 1.0
        bad["pose"].append(p)
        p = PoseStamped()
        p.header.frame_id = "map"
        p.pose.orientation.w = 1.0
        bad["pose"].append(p)
        p = PoseStamped()  # quaternion of norm 0
        bad["pose"].append(p)
        for frame in ("world", "base_lnik"):
            v = TwistStamped()
            v.header.frame_id = frame
            v.twist.linear.x = inf if frame == "world" else 0.1
            bad["velocity"].append(v)
        a = AccelStamped()
        a.accel.linear.z = nan
        bad["acceleration"].append(a)
        a = AccelStamped()
        a.header.frame_id = "odom"
        bad["acceleration"].append(a)
        att = AttitudeThrust()  # norm 0
        att.thrust.z = MASS * G
        bad["attitude"].append(att)
        att = AttitudeThrust()
        att.attitude.w = 1.0
        att.thrust.z = nan
        bad["attitude"].append(att)
        r = RollPitchYawrateThrust()
        r.roll = inf
        bad["rpy"].append(r)
        rt = RateThrust()
        rt.angular_rates.y = nan
        bad["rates"].append(rt)
        bad["trajectory"].append(MultiDOFJointTrajectory())  # empty
        unsorted = MultiDOFJointTrajectory()
        for t in (1.0, 0.5):
            pt = MultiDOFJointTrajectoryPoint()
            tf = Transform()
            tf.rotation.w = 1.0
            pt.transforms.append(tf)
            pt.time_from_start = rospy.Duration.from_sec(t)
            unsorted.points.append(pt)
        bad["trajectory"].append(unsorted)
        zero_q = MultiDOFJointTrajectory()
        pt = MultiDOFJointTrajectoryPoint()
        pt.transforms.append(Transform())
        zero_q.points.append(pt)
        bad["trajectory"].append(zero_q)
        topics = {"pose": "/command/pose", "velocity": "/command/velocity", "acceleration": "/command/acceleration",
                  "attitude": "/command/attitude_thrust", "rpy": "/command/roll_pitch_yawrate_thrust",
                  "rates": "/command/rate_thrust", "trajectory": "/command/trajectory"}

        def counts():
            n = len(self.status)
            wait_until(lambda: len(self.status) > n + 1, 30.0, "a controller status")
            s = self.status[-1]
            return dict(zip(s.topics, s.rejected))

        before = counts()
        level_before = self.status[-1].level
        for name, msgs in bad.items():
            for m in msgs:
                self.pubs[name].publish(m)
                time.sleep(0.05)
        wait_until(lambda: all(dict(zip(self.status[-1].topics, self.status[-1].rejected)).get(topics[n], 0) >=
                               before.get(topics[n], 0) + len(bad[n]) for n in bad), 30.0, "the refusals counted")
        after = counts()
        for name, msgs in bad.items():
            self.assertEqual(after[topics[name]] - before[topics[name]], len(msgs), name)
        self.assertEqual(self.status[-1].level, level_before)  # the last good command stays
        for name in bad:
            self.assertTrue(any(topics[name] in w and "rejected" in w for w in self.warnings), name)
        self.assertLess(distance(self.rec.odom[-1], (0, 0, 1.5)), 0.05)

    def test_8_a_velocity_in_a_misspelt_frame_is_told_the_frames_it_may_have(self):
        time.sleep(2.1)  # past the refusals' log throttle (2 s per topic)
        v = TwistStamped()
        v.header.frame_id = "wrld"
        self.pubs["velocity"].publish(v)
        said = ("/command/velocity: rejected a velocity in frame 'wrld': the frames accepted are 'world' (also an "
                "empty frame_id), 'heading' and 'base_link'; did you mean 'world'?")
        wait_until(lambda: any(w.startswith(said) for w in self.warnings), 10.0, "the refusal: " + said)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "levels", Levels)
