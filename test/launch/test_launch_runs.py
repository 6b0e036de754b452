#!/usr/bin/env python3
"""sim.launch passes its arguments on and starts clean: `odom_rate:=abc`
is refused with a message naming the parameter and the value given,
`dt:=0.002` steps at 2 ms (the parameter, and /clock's steps), and a
parameter left on the master by an earlier launch does not break the next."""
import subprocess
import threading
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock

from quadrotor_sim import processes


def wait_until(predicate, timeout, what):
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError("timed out after %.0f s (wall) waiting for %s" % (timeout, what))
        time.sleep(0.01)


class Output(object):
    """A process's output, read as it comes."""

    def __init__(self, proc):
        self.text = ""
        self._thread = threading.Thread(target=self._read, args=(proc,), daemon=True)
        self._thread.start()

    def _read(self, proc):
        for line in proc.stdout:
            self.text += line


class LaunchRuns(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_launch_runs")

    def launch(self, *args):
        return processes.start(["roslaunch", "quadrotor_sim", "sim.launch", "rviz:=false", "output:=screen"] +
                               list(args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               universal_newlines=True)

    def test_1_a_wrong_odom_rate_is_refused_naming_it_and_the_value(self):
        proc = self.launch("odom_rate:=abc")
        out = Output(proc)
        try:
            said = "parameter ~odom_rate must be a finite number, got a string 'abc'"
            wait_until(lambda: said in out.text, 60.0, "the refusal: " + said)
            wait_until(lambda: proc.poll() is not None, 30.0, "roslaunch to end (the simulator is required)")
        finally:
            processes.stop(proc)

    def test_2_dt_is_passed_on(self):
        ticks = []
        sub = rospy.Subscriber("/clock", Clock, lambda m: ticks.append(m.clock.to_nsec()), queue_size=10000)
        # The airframe's 200 Hz IMU does not divide 500 Hz: on the step grid.
        proc = self.launch("dt:=0.002", "visualizer:=false")
        out = Output(proc)
        try:
            wait_until(lambda: len(ticks) > 400, 60.0, "400 /clock messages")
            self.assertEqual(rospy.get_param("/simulator/dt"), 0.002)
        finally:
            sub.unregister()
            processes.stop(proc)
        steps = [b - a for a, b in zip(ticks[10:400], ticks[11:401]) if b != a]
        self.assertGreater(len(steps), 300, out.text[-2000:])
        # Every tick of sim time a whole number of 2 ms steps, most one step.
        for s in steps:
            self.assertEqual(s % 2000000, 0, s)
        self.assertEqual(min(steps), 2000000)
        self.assertIn("dt 0.002 s", out.text)

    def test_3_a_parameter_left_by_an_earlier_launch_does_not_break_the_next(self):
        rospy.set_param("/simulator/imu_rate", "fast")
        rospy.set_param("/simulator/odom_rat", 50)
        rospy.set_param("/controller/takeof_height", 2.0)
        odom = []
        sub = rospy.Subscriber("/odom", Odometry, odom.append, queue_size=100)
        proc = self.launch("visualizer:=false")
        out = Output(proc)
        try:
            wait_until(lambda: len(odom) > 50, 60.0, "odometry")
            time.sleep(1.0)
            self.assertIsNone(proc.poll(), out.text[-2000:])
            self.assertFalse(rospy.has_param("/simulator/imu_rate"))
            self.assertFalse(rospy.has_param("/controller/takeof_height"))
        finally:
            sub.unregister()
            processes.stop(proc)
        self.assertNotIn("fast", out.text)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "launch_runs", LaunchRuns)
