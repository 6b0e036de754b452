"""Helpers for the simulator's rostests: record what the simulator sends,
answer its odometry with commands (lockstep), wait on the wall clock."""
import math
import threading
import time

import rospy
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu

from quadrotor_sim.msg import RotorSpeeds, SimulatorStatus

G = 9.81


def wait_until(predicate, timeout, what):
    """Waits on the wall clock (sim time may run at any speed)."""
    deadline = time.monotonic() + timeout
    while not predicate():
        if rospy.is_shutdown():
            raise AssertionError("shut down while waiting for " + what)
        if time.monotonic() > deadline:
            raise AssertionError("timed out after %.0f s (wall) waiting for %s" % (timeout, what))
        time.sleep(0.005)


class Recorder(object):
    """Keeps every odometry, IMU, rotor-speed and status message, in order."""

    def __init__(self, ns=""):
        self.lock = threading.Lock()
        self.odom, self.imu, self.rotors, self.status = [], [], [], []
        prefix = ns + "/" if ns else ""
        self._subs = [
            rospy.Subscriber(prefix + "odom", Odometry, self._add, self.odom, queue_size=10000),
            rospy.Subscriber(prefix + "imu", Imu, self._add, self.imu, queue_size=10000),
            rospy.Subscriber(prefix + "rotor_speeds", RotorSpeeds, self._add, self.rotors, queue_size=10000),
            rospy.Subscriber(prefix + "status", SimulatorStatus, self._add, self.status, queue_size=10000),
        ]

    def wait_connected(self, timeout=30.0):
        """Until every topic has a publisher connected."""
        wait_until(lambda: all(s.get_num_connections() > 0 for s in self._subs), timeout,
                   "the simulator's topics")

    def _add(self, msg, store):
        with self.lock:
            store.append(msg)

    def until(self, store, sim_time, timeout=60.0):
        """Waits until `store` has a message stamped at or after sim_time."""
        wait_until(lambda: store and store[-1].header.stamp.to_sec() >= sim_time - 1e-9,
                   timeout, "a message at t >= %.3f s" % sim_time)

    def between(self, store, t0, t1):
        with self.lock:
            return [m for m in store if t0 - 1e-9 <= m.header.stamp.to_sec() <= t1 + 1e-9]

    def at(self, store, t):
        with self.lock:
            for m in store:
                if abs(m.header.stamp.to_sec() - t) < 1e-6:
                    return m
        raise AssertionError("no message stamped %.3f s" % t)

    def unregister(self):
        for s in self._subs:
            s.unregister()


class LockstepController(object):
    """Answers each odometry with a command stamped like it: `law(odom)`
    returns the rotor speeds. Deterministic when the law is."""

    def __init__(self, law, ns=""):
        prefix = ns + "/" if ns else ""
        self.law = law
        self.last_stamp = None
        self.enabled = True
        self._before = None
        self.pub = rospy.Publisher(prefix + "command/rotor_speeds", RotorSpeeds, queue_size=100, tcp_nodelay=True)
        self.sub = rospy.Subscriber(prefix + "odom", Odometry, self._on_odom, queue_size=100, tcp_nodelay=True)

    def _on_odom(self, odom):
        if not self.enabled:
            return
        # Before the first command the simulator sends its odometry again until
        # an answer arrives: answer every copy, but never an older stamp.
        if self.last_stamp is not None and odom.header.stamp < self.last_stamp:
            return
        self.last_stamp = odom.header.stamp
        if self._before is not None:
            # The simulator is holding at this stamp until it has a command:
            # what is done now takes effect exactly at this sim time.
            action, self._before = self._before, None
            action(odom)
            time.sleep(0.05)
        msg = RotorSpeeds()
        msg.header.stamp = odom.header.stamp
        msg.angular_velocities = list(self.law(odom))
        self.pub.publish(msg)

    def before_next_answer(self, action):
        """Runs action(odom) at the next odometry, before answering it."""
        done = threading.Event()
        result = {}

        def run(odom):
            result["odom"] = odom
            result["value"] = action(odom)
            done.set()

        self._before = run
        wait_until(done.is_set, 30.0, "the next lockstep period")
        return result["odom"], result["value"]

    def stop(self):
        self.enabled = False
        self.sub.unregister()


def distance(odom, p):
    """How far the odometry's position is from the point p = (x, y, z)."""
    q = odom.pose.pose.position
    return math.sqrt((q.x - p[0]) ** 2 + (q.y - p[1]) ** 2 + (q.z - p[2]) ** 2)
