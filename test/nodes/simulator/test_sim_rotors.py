#!/usr/bin/env python3
"""The simulator as RotorS's controllers see it (hummingbird_plus, lockstep,
~rotors_topics): the four mav_msgs-compatible messages have mav_msgs' MD5
sums; a publisher that declares the type mav_msgs/Actuators on
command/motor_speed connects and commands the rotors, in RotorS's order and
spins, answering the odometry on `odometry` (the same as `odom`); a
second node sending rotor commands is named in a warning; and when the
controller leaves, lockstep does not wait for it and the spin-down names
the topic its commands came on, without a warning."""
import os
import sys
import threading
import time
import unittest

import genpy.dynamic
import rospkg
import rospy
import rostest
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log

import quadrotor_sim.msg
from quadrotor_sim import processes
from sim_test_util import Recorder, wait_until

# mav_msgs' MD5 sums (ethz-asl/mav_comm), which RotorS's nodes declare.
MAV_MSGS_MD5 = {
    "Actuators": "25741daf38ed25442e3a66a855ee8d9c",
    "AttitudeThrust": "7cee443b02735e42bda0ad5910302718",
    "RateThrust": "119c5bf883bef42350d52ce5a7927c7c",
    "RollPitchYawrateThrust": "10a56a30857affade0889a3662fc2bc9",
}
# One separator line of a message's full text (genmsg writes 80 '=').
SEPARATOR = "=" * 80 + "\n"

# Another node sending rotor commands (stamp 0: they answer no odometry).
ROGUE = """
import sys, time, rospy
from quadrotor_sim.msg import RotorSpeeds
rospy.init_node("rogue_commander")
pub = rospy.Publisher("command/rotor_speeds", RotorSpeeds, queue_size=10)
speeds = [float(s) for s in sys.argv[1:5]]
while not rospy.is_shutdown():
    pub.publish(RotorSpeeds(angular_velocities=speeds))
    time.sleep(0.05)
"""


def as_mav_msgs(name):
    """A class for mav_msgs/NAME made from this package's own msg/NAME.msg
    (and the definitions it uses): what a node built against mav_msgs has."""
    path = os.path.join(rospkg.RosPack().get_path("quadrotor_sim"), "msg", name + ".msg")
    with open(path) as f:
        text = f.read()
    ours = getattr(quadrotor_sim.msg, name)
    depends = ours._full_text.split(SEPARATOR, 1)
    full = text + ("\n" + SEPARATOR + depends[1] if len(depends) > 1 else "")
    return genpy.dynamic.generate_dynamic("mav_msgs/" + name, full)["mav_msgs/" + name]


MavActuators = as_mav_msgs("Actuators")


class RotorsController(object):
    """What RotorS's lee_position_controller_node does with its topics:
    answers each `odometry` with a mav_msgs/Actuators on
    command/motor_speed, stamped with the odometry's stamp."""

    def __init__(self, speeds):
        self.speeds = list(speeds)
        self.sent = 0
        self.last_stamp = None
        self.lock = threading.Lock()
        self._switch = None
        self.pub = rospy.Publisher("command/motor_speed", MavActuators, queue_size=100, tcp_nodelay=True)
        self.sub = rospy.Subscriber("odometry", Odometry, self._on_odom, queue_size=100, tcp_nodelay=True)

    def _on_odom(self, odom):
        with self.lock:
            if self.last_stamp is not None and odom.header.stamp < self.last_stamp:
                return
            self.last_stamp = odom.header.stamp
            if self._switch is not None:
                self.speeds, self._switch[1] = self._switch[0], odom.header.stamp.to_sec()
                self._switch = None
            msg = MavActuators()
            msg.header.stamp = odom.header.stamp
            msg.angular_velocities = list(self.speeds)
            self.pub.publish(msg)
            self.sent += 1

    def command_from_next_odometry(self, speeds):
        """Commands `speeds` from the next odometry on; returns its sim time."""
        switch = [list(speeds), None]
        with self.lock:
            self._switch = switch
        wait_until(lambda: switch[1] is not None, 30.0, "the next odometry")
        return switch[1]


class SimRotors(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_rotors")
        cls.logs = []
        cls.rosout = rospy.Subscriber("/rosout", Log, cls.logs.append, queue_size=1000)
        cls.rec = Recorder()
        cls.odometry = []
        cls.odometry_sub = rospy.Subscriber("odometry", Odometry, cls.odometry.append, queue_size=10000)
        cls.rec.wait_connected()
        wait_until(lambda: cls.odometry_sub.get_num_connections() > 0, 30.0, "odometry")
        # It starts at the hover speeds and holds sim time until a command comes.
        wait_until(lambda: cls.rec.rotors, 30.0, "the first rotor speeds")
        cls.hover = list(cls.rec.rotors[0].angular_velocities)
        cls.ctrl = RotorsController(cls.hover)

    def latest_status(self):
        n = len(self.rec.status)
        wait_until(lambda: len(self.rec.status) > n + 1, 30.0, "a new status")
        return self.rec.status[-1]

    def test_1_the_messages_have_mav_msgs_md5_sums(self):
        for name, md5 in sorted(MAV_MSGS_MD5.items()):
            theirs = as_mav_msgs(name)
            self.assertEqual(theirs._type, "mav_msgs/" + name)
            self.assertEqual(theirs._md5sum, getattr(quadrotor_sim.msg, name)._md5sum, name)
            self.assertEqual(theirs._md5sum, md5, name)

    def test_2_a_mav_msgs_publisher_on_motor_speed_commands_the_rotors(self):
        self.rec.until(self.rec.odom, 1.0)
        before = self.latest_status()
        self.assertEqual(self.ctrl.pub.get_num_connections(), 1)
        # Rotors 0 and 2 (front, back: cw) faster than 1 and 3 (left, right:
        # ccw), about the hover thrust: the body yaws ccw (+z), as in RotorS.
        commanded = [460.0, 446.0, 460.0, 446.0]
        t0 = self.ctrl.command_from_next_odometry(commanded)
        self.rec.until(self.rec.rotors, t0 + 0.6)
        # The rotors follow with their 0.0125 s lag: there after 0.3 s.
        settled = self.rec.between(self.rec.rotors, t0 + 0.3, t0 + 0.6)
        self.assertGreaterEqual(len(settled), 25)  # 0.3 s at 100 Hz: 30
        for m in settled:
            for got, want in zip(m.angular_velocities, commanded):
                self.assertAlmostEqual(got, want, delta=1e-6)
        self.rec.until(self.rec.odom, t0 + 0.6)  # odom and rotor_speeds arrive on their own connections
        odom = self.rec.between(self.rec.odom, t0 + 0.5, t0 + 0.6)[0]
        self.assertGreater(odom.twist.twist.angular.z, 0.05)
        self.assertLess(abs(odom.twist.twist.angular.x) + abs(odom.twist.twist.angular.y), 1e-6)
        after = self.latest_status()
        # Sim time moved only on these answers (lockstep): each was taken.
        self.assertGreaterEqual(after.commands_received - before.commands_received, 50)
        self.assertEqual(after.commands_rejected, 0)
        self.ctrl.command_from_next_odometry(self.hover)

    def test_3_odometry_is_odom_under_its_rotors_name(self):
        self.rec.until(self.rec.odom, 2.0)
        by_stamp = {m.header.stamp: m for m in self.rec.between(self.rec.odom, 0.0, 2.0)}
        compared = 0
        for m in list(self.odometry):
            o = by_stamp.get(m.header.stamp)
            if o is None or m.header.stamp.to_sec() > 2.0:
                continue
            self.assertEqual(m.header.frame_id, o.header.frame_id)
            self.assertEqual(m.child_frame_id, o.child_frame_id)
            self.assertEqual(m.pose, o.pose)
            self.assertEqual(m.twist, o.twist)
            compared += 1
        self.assertGreater(compared, 150)

    def test_4_a_second_commanding_node_is_named_in_a_warning(self):
        rogue = processes.start([sys.executable, "-c", ROGUE] + ["%.6f" % s for s in self.hover])
        try:
            def warned():
                return any(m.name == "/simulator" and m.level == Log.WARN and
                           m.msg.startswith("/simulator: rotor commands from 2 nodes mix") and
                           "/rogue_commander on /command/rotor_speeds" in m.msg and
                           rospy.get_name() + " on /command/motor_speed" in m.msg for m in list(self.logs))
            wait_until(warned, 30.0, "the warning naming both commanding nodes")
        finally:
            processes.stop(rogue)
        status = self.latest_status()
        self.assertEqual(status.commands_rejected, 0)

    def test_5_a_controller_that_leaves_is_not_waited_for_and_its_topic_is_named(self):
        self.rec.until(self.rec.odom, self.rec.odom[-1].header.stamp.to_sec() + 0.1)
        n_logs = len(self.logs)
        t_left = self.rec.odom[-1].header.stamp.to_sec()
        self.ctrl.sub.unregister()
        self.ctrl.pub.unregister()
        # Unpaced and no longer held for it: 2 s of sim time in well under the
        # 0.5 s of wall time that lockstep would otherwise wait per odometry.
        self.rec.until(self.rec.odom, t_left + 2.0, timeout=20.0)
        time.sleep(0.5)  # the log messages' own way here
        logs = [m for m in list(self.logs)[n_logs:] if m.name == "/simulator"]
        self.assertEqual([m.msg for m in logs if m.level >= Log.WARN], [])
        said = [m.msg for m in logs if "spinning the rotors down" in m.msg]
        self.assertEqual(said, ["/command/motor_speed: no command for 0.50 s since its last publisher left: "
                                "spinning the rotors down"])


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_rotors", SimRotors)
