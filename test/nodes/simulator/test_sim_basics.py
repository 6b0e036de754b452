#!/usr/bin/env python3
"""The simulator alone, rotors stopped, from 10 m (sim time, real time):
free fall, landing, IMU, TF against odometry, publication rates."""
import math
import unittest

import rospy
import rostest
import tf2_ros

from std_srvs.srv import Empty

from sim_test_util import G, Recorder, wait_until

Z0 = 10.0


class SimBasics(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_basics")
        cls.tf_buffer = tf2_ros.Buffer(cache_time=rospy.Duration(30))
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        cls.rec = Recorder()
        cls.rec.wait_connected()
        wait_until(lambda: cls.tf_listener.tf_sub.get_num_connections() > 0, 30.0, "/tf")
        # The simulator starts paused: sim time begins once we listen.
        rospy.wait_for_service("unpause", 30.0)
        rospy.ServiceProxy("unpause", Empty)()
        cls.rec.until(cls.rec.odom, 4.0)
        cls.rec.until(cls.rec.imu, 4.0)

    def test_free_fall_follows_half_g_t_squared(self):
        samples = self.rec.between(self.rec.odom, 0.0, 1.0)
        self.assertGreater(len(samples), 90)
        for m in samples:
            t = m.header.stamp.to_sec()
            self.assertAlmostEqual(m.pose.pose.position.z, Z0 - G * t * t / 2, delta=1e-3, msg="t=%.3f" % t)
            # twist in the body frame, level: w = -g t
            self.assertAlmostEqual(m.twist.twist.linear.z, -G * t, delta=1e-3)
        self.assertEqual(samples[0].header.frame_id, "world")
        self.assertEqual(samples[0].child_frame_id, "base_link")

    def test_imu_reads_zero_in_free_fall_and_plus_g_at_rest(self):
        falling = self.rec.between(self.rec.imu, 0.1, 1.0)
        self.assertGreaterEqual(len(falling), 90)  # 0.9 s at 200 Hz: 180
        for m in falling:
            a = m.linear_acceleration
            self.assertLess(math.sqrt(a.x ** 2 + a.y ** 2 + a.z ** 2), 1e-6)
        # It lands at sqrt(2 z0 / g) = 1.43 s.
        rest = self.rec.between(self.rec.imu, 2.0, 4.0)
        self.assertGreater(len(rest), 300)
        for m in rest:
            self.assertAlmostEqual(m.linear_acceleration.x, 0.0, delta=1e-9)
            self.assertAlmostEqual(m.linear_acceleration.y, 0.0, delta=1e-9)
            self.assertAlmostEqual(m.linear_acceleration.z, G, delta=1e-9)
            self.assertEqual(m.header.frame_id, "imu_link")  # its own frame, a static child of base_link
            self.assertAlmostEqual(m.orientation.w, 1.0, delta=1e-9)

    def test_rests_on_the_ground_after_landing(self):
        landed = self.rec.between(self.rec.odom, 1.5, 4.0)
        self.assertGreaterEqual(len(landed), 125)  # 2.5 s at 100 Hz: 250
        for m in landed:
            self.assertEqual(m.pose.pose.position.z, 0.0)
            self.assertEqual(m.twist.twist.linear.z, 0.0)

    def test_tf_equals_odometry(self):
        checked = 0
        for m in self.rec.between(self.rec.odom, 0.5, 3.5)[::25]:
            tf = self.tf_buffer.lookup_transform("world", "base_link", m.header.stamp, rospy.Duration(1.0))
            self.assertEqual(tf.header.stamp, m.header.stamp)
            p, q = m.pose.pose.position, m.pose.pose.orientation
            t, r = tf.transform.translation, tf.transform.rotation
            self.assertAlmostEqual(t.x, p.x, delta=1e-12)
            self.assertAlmostEqual(t.y, p.y, delta=1e-12)
            self.assertAlmostEqual(t.z, p.z, delta=1e-12)
            self.assertAlmostEqual(abs(r.w * q.w + r.x * q.x + r.y * q.y + r.z * q.z), 1.0, delta=1e-12)
            checked += 1
        self.assertGreater(checked, 5)

    def test_rates_within_five_percent_in_sim_time(self):
        odom = self.rec.between(self.rec.odom, 1.0 + 1e-6, 3.0)
        imu = self.rec.between(self.rec.imu, 1.0 + 1e-6, 3.0)
        self.assertAlmostEqual(len(odom) / 2.0, 100.0, delta=5.0)
        self.assertAlmostEqual(len(imu) / 2.0, 200.0, delta=10.0)
        stamps = [m.header.stamp.to_sec() for m in odom]
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        self.assertAlmostEqual(max(gaps), 0.01, delta=1e-6)
        self.assertAlmostEqual(min(gaps), 0.01, delta=1e-6)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_basics", SimBasics)
