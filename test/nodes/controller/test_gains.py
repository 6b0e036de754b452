#!/usr/bin/env python3
"""The controller's gains on the parameter server and in dynamic_reconfigure
are those of its controller file, one parameter per value (the key with '_'
for '.', then the axis for a list), and retuning one axis leaves the others."""
import unittest

import rospy
import rostest
import yaml
from dynamic_reconfigure.client import Client

RPY = ("roll", "pitch", "yaw")
AXES = {"position": "xyz", "velocity": "xyz", "attitude": RPY, "rate": RPY, "limits": RPY, "geometric": "xyz",
        "geometric.k_R": RPY, "geometric.k_Omega": RPY}


def expected_values(path):
    """{parameter name: value} for every value of a controller file."""
    with open(path) as f:
        doc = yaml.safe_load(f)
    out = {}
    for section, value in doc.items():
        if not isinstance(value, dict):
            out[section] = value
            continue
        for key, v in value.items():
            name = section + "_" + key
            if isinstance(v, list):
                for axis, x in zip(AXES.get(section + "." + key, AXES[section]), v):
                    out[name + "_" + axis] = x
            else:
                out[name] = v
    return out


class Gains(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_gains")
        cls.expected = expected_values(rospy.get_param("~config"))
        cls.client = Client("/controller", timeout=30)

    def test_1_parameter_server_and_reconfigure_hold_the_file(self):
        config = self.client.get_configuration(timeout=10)
        self.assertEqual(len(self.expected), 57)
        for name, value in self.expected.items():
            self.assertAlmostEqual(rospy.get_param("/controller/" + name), value, places=9, msg=name)
            self.assertAlmostEqual(config[name], value, places=9, msg=name)
        self.assertNotEqual(config["velocity_p_y"], config["velocity_p_x"])
        self.assertNotEqual(config["rate_p_pitch"], config["rate_p_roll"])
        self.assertNotEqual(config["attitude_p_pitch"], config["attitude_p_roll"])

    def test_2_retuning_one_axis_leaves_the_others(self):
        config = self.client.update_configuration({"velocity_p_y": 4.25})
        self.assertAlmostEqual(config["velocity_p_y"], 4.25)
        self.assertAlmostEqual(config["velocity_p_x"], self.expected["velocity_p_x"])
        self.assertAlmostEqual(config["velocity_p_z"], self.expected["velocity_p_z"])
        self.assertAlmostEqual(rospy.get_param("/controller/velocity_p_y"), 4.25)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "gains", Gains)
