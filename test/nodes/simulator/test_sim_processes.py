#!/usr/bin/env python3
"""Simulators started as processes by the test: unpaced sim time runs far
faster than real time, lockstep makes two runs with the same inputs give
identical odometry, namespaces give each drone its own topics and frame, and
an airframe that does not load stops the node with the loader's message."""
import math
import os
import subprocess
import tempfile
import time
import unittest

import rospy
import rostest

from quadrotor_sim import processes
from quadrotor_sim.processes import stop
from sim_test_util import LockstepController, Recorder, wait_until


def start_simulator(ns, *params, **popen):
    args = ["rosrun", "quadrotor_sim", "simulator_node", "__name:=simulator", "__ns:=" + ns]
    return processes.start(args + ["_%s:=%s" % p for p in params], **popen)


def law(odom):
    """A deterministic, stateless command: altitude hold around 1.5 m with a
    roll and a yaw perturbation, so every axis moves."""
    z, w = odom.pose.pose.position.z, odom.twist.twist.linear.z
    t = odom.header.stamp.to_sec()
    base = 453.2 + 60.0 * (1.5 - z) - 30.0 * w
    roll = 8.0 if int(t * 2) % 2 == 0 else -8.0
    return [base - roll + 3.0, base + roll - 3.0, base + roll + 3.0, base - roll - 3.0]


class SimProcesses(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_processes")

    def test_1_unpaced_runs_at_least_ten_times_real_time(self):
        proc = start_simulator("fast", ("real_time_factor", "0.0"), ("initial_position", "[0,0,1]"))
        try:
            rec = Recorder("fast")
            wait_until(lambda: rec.status, 30.0, "a status from the simulator")
            wall0, sim0 = time.monotonic(), rec.status[-1].sim_time
            time.sleep(3.0)
            wall1, sim1 = time.monotonic(), rec.status[-1].sim_time
            factor = (sim1 - sim0) / (wall1 - wall0)
            print("measured real-time factor, unpaced: %.1f" % factor)
            self.assertGreater(factor, 10.0)
            self.assertGreater(rec.status[-1].real_time_factor, 10.0)
            rec.unregister()
        finally:
            self.assertEqual(stop(proc), 0)

    def run_lockstep(self, ns):
        proc = start_simulator(ns, ("lockstep", "true"), ("real_time_factor", "0.0"),
                               ("initial_position", "[0,0,1]"), ("start_at_hover", "true"))
        try:
            rec = Recorder(ns)
            rec.wait_connected()  # before the controller lets time run
            ctrl = LockstepController(law, ns)
            rec.until(rec.odom, 3.0)
            ctrl.stop()
            self.assertEqual(rec.odom[-1].child_frame_id, ns + "/base_link")
            self.assertEqual(rec.odom[-1].header.frame_id, "world")
            return [(m.header.stamp.to_nsec(), m.pose.pose.position.x, m.pose.pose.position.y,
                     m.pose.pose.position.z, m.pose.pose.orientation.x, m.pose.pose.orientation.w,
                     m.twist.twist.angular.x, m.twist.twist.angular.z)
                    for m in rec.between(rec.odom, 0.0, 3.0)]
        finally:
            stop(proc)

    def test_2_lockstep_twice_gives_identical_odometry(self):
        first = self.run_lockstep("run_a")
        second = self.run_lockstep("run_b")
        # Deduplicate the first odometry, which may have been sent again.
        self.assertEqual(sorted(set(first)), sorted(set(second)))
        self.assertEqual(len(set(first)), 300)
        # And the flight was not trivial: it rolled and climbed.
        self.assertGreater(max(abs(s[6]) for s in first), 0.1)
        self.assertGreater(max(s[3] for s in first), 1.2)

    def test_3_an_airframe_that_does_not_load_stops_the_node(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("mass: -1\ninertia: [1, 1, 1]\n")
            bad = f.name
        proc = start_simulator("bad", ("airframe", bad), stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, universal_newlines=True)
        out, _ = proc.communicate(timeout=30)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("key 'gravity': missing", out)
        self.assertIn(bad, out)
        os.unlink(bad)

    def test_4_a_vehicle_list_takes_whole_numbers_and_names_what_is_wrong(self):
        # YAML reads 1 and 2 as integers: they are numbers all the same.
        # (A list cannot be given as _vehicles:= on the command line.)
        subprocess.run(["rosparam", "set", "/listed/simulator/vehicles",
                        "[{ns: a, initial_yaw: 1, initial_position: [2, 0, 0]}]"], check=True)
        proc = start_simulator("listed", ("real_time_factor", "1.0"))
        try:
            rec = Recorder("listed/a")
            wait_until(lambda: rec.odom, 30.0, "odometry of listed/a")
            o = rec.odom[0]
            self.assertAlmostEqual(o.pose.pose.position.x, 2.0, delta=1e-9)
            # yaw 1 rad: q = (cos 0.5, 0, 0, sin 0.5)
            self.assertAlmostEqual(o.pose.pose.orientation.z, math.sin(0.5), delta=1e-9)
            self.assertAlmostEqual(o.pose.pose.orientation.w, math.cos(0.5), delta=1e-9)
            rec.unregister()
        finally:
            self.assertEqual(stop(proc), 0)
        # Not a number: the node stops with a message naming the entry.
        subprocess.run(["rosparam", "set", "/listed_bad/simulator/vehicles", "[{ns: a, initial_yaw: north}]"],
                       check=True)
        proc = start_simulator("listed_bad", stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        out, _ = proc.communicate(timeout=30)
        self.assertEqual(proc.returncode, 1, out)
        self.assertIn("~vehicles[0].initial_yaw must be a number", out)

    def test_5_a_long_run_whose_simulator_stops_ends_and_says_so(self):
        # The long-run script starts its own master and sim.launch; with an
        # airframe that does not load, the simulator (required) stops and
        # the script must end with a failure instead of waiting for ever.
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("mass: -1\ninertia: [1, 1, 1]\n")
            bad = f.name
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts", "long_run.py")
        env = dict(os.environ)
        start = time.monotonic()
        proc = processes.start([script, "--hours", "0.01", "--airframe", bad], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, universal_newlines=True, env=env)
        try:
            out, _ = proc.communicate(timeout=90)
        except subprocess.TimeoutExpired:
            processes.kill(proc)
            self.fail("long_run.py still waiting 90 s after its simulator stopped")
        finally:
            os.unlink(bad)
        self.assertNotEqual(proc.returncode, 0, out)
        self.assertIn("long run: FAILED", out)
        self.assertIn("stopped", out)
        self.assertLess(time.monotonic() - start, 90.0)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "sim_processes", SimProcesses)
