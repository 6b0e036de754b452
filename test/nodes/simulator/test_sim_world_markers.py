#!/usr/bin/env python3
"""The simulator's world/markers: a latched MarkerArray of the world file's
shapes (test/config/worlds/markers.yaml), a marker each, of its type, at its
place, of its size, in the world frame; a subscriber that comes late gets
it, a node simulating several vehicles publishes it once, and of a swarm
in shards only shard 0 publishes it."""
import math
import threading
import time
import unittest

import rosgraph
import rospy
import rostest
from visualization_msgs.msg import Marker, MarkerArray

from sim_test_util import wait_until


class Inbox(object):
    """Every MarkerArray on a topic."""

    def __init__(self, topic):
        self.lock = threading.Lock()
        self.got = []
        self.sub = rospy.Subscriber(topic, MarkerArray, self._add, queue_size=10)

    def _add(self, msg):
        with self.lock:
            self.got.append(msg)

    def wait_one(self):
        wait_until(lambda: self.got, 30.0, "a MarkerArray on " + self.sub.name)
        time.sleep(1.0)  # a second one would come now
        with self.lock:
            return list(self.got)


class SimWorldMarkers(unittest.TestCase):
    def check_world(self, array):
        by_ns = {m.ns: m for m in array.markers}
        self.assertEqual(len(array.markers), 5)
        self.assertEqual(sorted(by_ns), ["box", "cylinder", "mesh", "plane", "sphere"])
        self.assertEqual(len({(m.ns, m.id) for m in array.markers}), 5)
        self.assertEqual(len({m.id for m in array.markers}), 5)
        for m in array.markers:
            self.assertEqual(m.header.frame_id, "world")
            self.assertEqual(m.action, Marker.ADD)
            self.assertEqual(m.color.a > 0.0, True)

        box = by_ns["box"]
        self.assertEqual(box.type, Marker.CUBE)
        self.assertEqual((box.pose.position.x, box.pose.position.y, box.pose.position.z), (3.0, 1.0, 0.5))
        self.assertEqual((box.scale.x, box.scale.y, box.scale.z), (1.0, 2.0, 0.5))
        # yaw 90 deg: q = (cos 45 deg, 0, 0, sin 45 deg)
        self.assertAlmostEqual(box.pose.orientation.w, math.sqrt(0.5), places=9)
        self.assertAlmostEqual(box.pose.orientation.z, math.sqrt(0.5), places=9)
        self.assertAlmostEqual(box.pose.orientation.x, 0.0, places=9)

        sphere = by_ns["sphere"]
        self.assertEqual(sphere.type, Marker.SPHERE)
        self.assertEqual((sphere.pose.position.x, sphere.pose.position.y, sphere.pose.position.z), (-2.0, 4.0, 1.0))
        self.assertEqual((sphere.scale.x, sphere.scale.y, sphere.scale.z), (1.5, 1.5, 1.5))

        cylinder = by_ns["cylinder"]
        self.assertEqual(cylinder.type, Marker.CYLINDER)
        self.assertEqual((cylinder.pose.position.x, cylinder.pose.position.y, cylinder.pose.position.z),
                         (5.0, -3.0, 2.0))
        self.assertEqual((cylinder.scale.x, cylinder.scale.y, cylinder.scale.z), (0.4, 0.4, 4.0))
        self.assertEqual(cylinder.pose.orientation.w, 1.0)

        plane = by_ns["plane"]
        self.assertEqual(plane.type, Marker.CUBE)
        # a thin slab, its top face on the plane z = -1
        self.assertEqual((plane.scale.x, plane.scale.y, plane.scale.z), (200.0, 200.0, 0.01))
        self.assertAlmostEqual(plane.pose.position.z + 0.5 * plane.scale.z, -1.0, places=12)

        mesh = by_ns["mesh"]
        self.assertEqual(mesh.type, Marker.TRIANGLE_LIST)
        self.assertEqual((mesh.pose.position.x, mesh.pose.position.y, mesh.pose.position.z), (0.0, -6.0, 0.0))
        # two triangles, their corners times the scale 2, in the shape's frame
        corners = sorted({(p.x, p.y, p.z) for p in mesh.points})
        self.assertEqual(len(mesh.points), 6)
        self.assertEqual(corners, [(0.0, 0.0, 0.0), (0.0, 0.0, 2.0), (0.0, 2.0, 0.0), (2.0, 0.0, 0.0)])

    def test_1_one_vehicle_latched_for_a_late_subscriber(self):
        # Subscribed well after the simulator started and published.
        wait_until(lambda: "/one/world/markers" in dict(rospy.get_published_topics()), 30.0,
                   "the simulator to advertise /one/world/markers")
        time.sleep(2.0)
        got = Inbox("/one/world/markers").wait_one()
        self.assertEqual(len(got), 1)
        self.check_world(got[0])

    def test_2_several_vehicles_publish_it_once(self):
        got = Inbox("/swarm/world/markers").wait_one()
        self.assertEqual(len(got), 1)
        self.check_world(got[0])
        topics = [t for t, _ in rospy.get_published_topics() if t.endswith("world/markers")]
        self.assertIn("/swarm/world/markers", topics)

    def test_3_of_two_shards_only_shard_0_publishes_it(self):
        master = rosgraph.Master(rospy.get_name())

        def publishers():
            return next((nodes for topic, nodes in master.getSystemState()[0] if topic == "/shards/world/markers"), [])

        # Both shards up (each has advertised its own topics) before looking.
        wait_until(lambda: {"/shards/shard0", "/shards/shard1"} <= {n for _, nodes in master.getSystemState()[0]
                                                                      for n in nodes}, 30.0, "both shards")
        got = Inbox("/shards/world/markers").wait_one()
        self.assertEqual(len(got), 1)
        self.check_world(got[0])
        self.assertEqual(publishers(), ["/shards/shard0"])


if __name__ == "__main__":
    rospy.init_node("test_sim_world_markers")
    rostest.rosrun("quadrotor_sim", "sim_world_markers", SimWorldMarkers)
