#!/usr/bin/env python3
"""Where the manager's own sim-time subscriber is the only listener of
/clock, the simulator sets the manager's time itself and sends none
(nodes/clock_publisher.hpp): the manager's time must still follow the
simulator's, so that the controller's sim-time timer runs and the drone
flies to its pose."""
import os
import threading
import unittest

import rosgraph
import rospkg
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from nodelet.srv import NodeletLoad

from quadrotor_sim import processes
from quadrotor_sim.msg import ControllerStatus
from sim_test_util import wait_until


class SimOwnTime(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_own_time")  # on wall time: /use_sim_time is not set yet
        share = rospkg.RosPack().get_path("quadrotor_sim")
        airframe = os.path.join(share, "config", "airframes", "hummingbird_x.yaml")
        rospy.set_param("/use_sim_time", True)
        rospy.set_param("/simulator", {"airframe": airframe, "real_time_factor": 1.0, "odom_rate": 100.0,
                                       "shared_queue": True})
        rospy.set_param("/controller", {"airframe": airframe, "config": os.path.join(share, "config", "controller.yaml"),
                                        "rate": 250.0, "shared_queue": True})
        cls.manager = processes.start(["rosrun", "nodelet", "nodelet", "manager", "__name:=manager"])
        rospy.wait_for_service("/manager/load_nodelet", 30.0)
        load = rospy.ServiceProxy("/manager/load_nodelet", NodeletLoad)
        for name, kind in (("/simulator", "quadrotor_sim/Simulator"), ("/controller", "quadrotor_sim/Controller")):
            if not load(name, kind, [], [], [], "").success:
                raise AssertionError("the manager did not load " + kind)
        cls.lock = threading.Lock()
        cls.odom, cls.status = [], []
        cls.subs = [rospy.Subscriber("odom", Odometry, cls.add, cls.odom, queue_size=1000),
                    rospy.Subscriber("controller_status", ControllerStatus, cls.add, cls.status, queue_size=100)]

    @classmethod
    def add(cls, msg, into):
        with cls.lock:
            into.append(msg)

    @classmethod
    def tearDownClass(cls):
        processes.stop(cls.manager, 15.0)

    def test_1_only_the_manager_listens_to_clock(self):
        wait_until(lambda: len(self.odom) > 10, 30.0, "odometry")
        state = rosgraph.Master(rospy.get_name()).getSystemState()
        subscribers = dict((topic, nodes) for topic, nodes in state[1]).get("/clock", [])
        self.assertEqual(subscribers, ["/manager"])

    def test_2_the_managers_time_follows_the_simulator_and_the_drone_flies(self):
        wait_until(lambda: len(self.status) > 3, 30.0, "controller status")
        pub = rospy.Publisher("command/pose", PoseStamped, queue_size=10, latch=True)
        goal = PoseStamped()
        goal.header.frame_id = "world"
        goal.pose.position.z = 1.0
        goal.pose.orientation.w = 1.0
        pub.publish(goal)
        # The controller's sim-time timer sends the commands: without the
        # manager's time it would never fire, and the drone would not lift.
        wait_until(lambda: self.odom[-1].pose.pose.position.z > 0.9, 30.0, "the drone at 0.9 m")
        with self.lock:
            status, odom = self.status[-1], self.odom[-1]
        # The controller stamps its status with the manager's ros::Time::now().
        self.assertGreater(status.header.stamp.to_sec(), 1.0)
        self.assertLess(abs(status.header.stamp.to_sec() - odom.header.stamp.to_sec()), 0.25,
                        "status at %.3f s, odometry at %.3f s" % (status.header.stamp.to_sec(),
                                                                  odom.header.stamp.to_sec()))


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_own_time", SimOwnTime)
