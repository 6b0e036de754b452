#!/usr/bin/env python3
"""Every node refuses, naming it, a private parameter of the wrong type or
range, an unknown private parameter, and an airframe or controller file with
a misspelt or repeated key: it stops with exit code 1 and one message."""
import os
import subprocess
import tempfile
import unittest

import rospy
import rostest

from quadrotor_sim import processes


def package_file(relative):
    out = subprocess.run(["rospack", "find", "quadrotor_sim"], stdout=subprocess.PIPE, universal_newlines=True,
                         check=True)
    return os.path.join(out.stdout.strip(), relative)


def written(text, suffix=".yaml"):
    f = tempfile.NamedTemporaryFile("w", suffix=suffix, delete=False)
    f.write(text)
    f.close()
    return f.name


class StrictParams(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_strict_params")
        with open(package_file("config/airframes/hummingbird_x.yaml")) as f:
            airframe = f.read()
        with open(package_file("config/controller.yaml")) as f:
            controller = f.read()
        cls.misspelt = written(airframe + "darg: {linear: [0.1, 0.1, 0.1]}\n")
        cls.twice = written(airframe + "mass: 0.7\n")
        cls.bad_controller = written(controller.replace("max_speed_z:", "max_sped_z:"))
        cls.runs = 0

    def refused(self, node, params, says):
        StrictParams.runs += 1
        ns = "run%d" % StrictParams.runs
        args = ["rosrun", "quadrotor_sim", node, "__name:=node", "__ns:=" + ns] + \
               ["_%s:=%s" % p for p in params]
        proc = processes.start(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        try:
            out, _ = proc.communicate(timeout=30)
        finally:
            processes.stop(proc)
        self.assertEqual(proc.returncode, 1, "%s %s: %s" % (node, params, out))
        self.assertIn(says, out, "%s %s" % (node, params))

    def test_simulator_parameters_of_the_wrong_type_or_range(self):
        self.refused("simulator_node", [("real_time_factor", "fast")],
                     "parameter ~real_time_factor must be a finite number, got a string 'fast'")
        self.refused("simulator_node", [("odom_rate", "abc")],
                     "parameter ~odom_rate must be a finite number, got a string 'abc'")
        self.refused("simulator_node", [("dt", "-0.001")], "parameter ~dt must be > 0")
        self.refused("simulator_node", [("lockstep", "1")], "parameter ~lockstep must be true or false, got an integer")
        self.refused("simulator_node", [("initial_position", "[0,0]")],
                     "parameter ~initial_position must be a list of 3 finite numbers")

    def test_a_rate_above_the_physics_rate(self):
        self.refused("simulator_node", [("odom_rate", "3000")],
                     "parameter ~odom_rate: 3000 Hz is above the physics rate 1000 Hz (dt 0.001 s): "
                     "lower odom_rate to at most 1000 Hz, or make dt at most 0.000333333 s")
        self.refused("simulator_node", [("imu_rate", "600"), ("dt", "0.002")],
                     "parameter ~imu_rate: 600 Hz is above the physics rate 500 Hz")

    def test_unknown_parameters(self):
        self.refused("simulator_node", [("odom_rat", "50")], "unknown parameter: ~odom_rat (did you mean ~odom_rate?)")
        self.refused("simulator_node", [("wind", "{turbulence: {intensity: [1, 1, 1], sed: 3}}")],
                     "parameter ~wind: key 'turbulence.sed': unknown key; did you mean 'seed'?")
        self.refused("controller_node", [("takeof_height", "2.0")],
                     "unknown parameter: ~takeof_height (did you mean ~takeoff_height?)")

    def test_controller_parameters_of_the_wrong_type(self):
        self.refused("controller_node", [("takeoff_height", "high")],
                     "parameter ~takeoff_height must be a finite number, got a string 'high'")
        self.refused("controller_node", [("land_speed", "-1")], "parameter ~land_speed must be > 0")
        self.refused("controller_node", [("auto_takeoff", "yes")], "parameter ~auto_takeoff must be true or false")

    def test_misspelt_and_repeated_keys_in_files(self):
        for node in ("simulator_node", "controller_node"):
            self.refused(node, [("airframe", self.misspelt)], "key 'darg': unknown key; did you mean 'drag'?")
            self.refused(node, [("airframe", self.twice)], "key 'mass': given twice")
        self.refused("controller_node", [("config", self.bad_controller)],
                     "key 'limits.max_sped_z': unknown key; did you mean 'max_speed_z'?")


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "strict_params", StrictParams)
