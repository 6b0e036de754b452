#!/usr/bin/env python3
"""A world file's shapes in the simulator node: a drone dropped from 1.2 m
above a box's top (rotors stopped) hits it at sqrt(2 g 1.2) = 4.85 m/s,
above the default crash speed of 4 m/s. One message on `collisions` names
the box and the impact, the status says crashed and counts it, the rotors
stay stopped, and `reset` clears it."""
import math
import unittest

import rospy
import rostest
from std_srvs.srv import Empty

from quadrotor_sim.msg import Collision
from sim_test_util import Recorder, wait_until


class SimWorld(unittest.TestCase):
    def test_a_fall_onto_a_box_is_one_collision_and_a_crash_until_reset(self):
        rospy.init_node("test_sim_world")
        rec = Recorder()
        collisions = []
        sub = rospy.Subscriber("collisions", Collision, collisions.append, queue_size=100)
        rec.wait_connected()
        wait_until(lambda: sub.get_num_connections() > 0, 30.0, "the collisions topic")
        rospy.wait_for_service("unpause", 30.0)
        rospy.ServiceProxy("unpause", Empty)()
        wait_until(lambda: rec.status and rec.status[-1].sim_time > 1.5, 60.0, "1.5 s of sim time")
        self.assertEqual(len(collisions), 1, collisions)
        c = collisions[0]
        self.assertEqual(c.other, "box0")
        self.assertEqual(c.header.frame_id, "world")
        self.assertTrue(c.crashed)
        self.assertAlmostEqual(c.impact_speed, math.sqrt(2 * 9.81 * 1.2), delta=0.05)
        self.assertAlmostEqual(c.normal.z, 1.0, places=9)
        self.assertAlmostEqual(c.position.z, 1.0, places=6)
        # The fall lasts sqrt(2 h / g) = 0.49 s; stamped at the step of the contact.
        self.assertAlmostEqual(c.header.stamp.to_sec(), math.sqrt(2 * 1.2 / 9.81), delta=0.01)
        status = rec.status[-1]
        self.assertTrue(status.crashed)
        self.assertEqual(status.crashes, 1)
        self.assertGreaterEqual(status.collisions, 1)
        self.assertEqual(max(rec.rotors[-1].angular_velocities), 0.0)
        self.assertAlmostEqual(rec.odom[-1].pose.pose.position.z, 1.25, delta=1e-3)  # on the top, 0.25 m sphere
        rospy.ServiceProxy("reset", Empty)()
        t_reset = rec.status[-1].sim_time
        wait_until(lambda: rec.status[-1].sim_time > t_reset + 0.2, 30.0, "a status after the reset")
        self.assertFalse(rec.status[-1].crashed)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_world", SimWorld)
