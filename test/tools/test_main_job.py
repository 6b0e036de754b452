#!/usr/bin/env python3
"""The main job's steps that run without the demo: seed 001 reproduced offline
(reproduce_seed001.py on the shipped seed001.yaml and its 0.0499 s step)."""
import os
import subprocess
import tempfile
import unittest

import rostest

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


class MainJob(unittest.TestCase):
    def test_seed001_is_reproduced_into_four_figures(self):
        with tempfile.TemporaryDirectory() as out:
            result = subprocess.run(["rosrun", "quadrotor_sim", "reproduce_seed001.py", "--out-dir", out],
                                    capture_output=True, text=True, timeout=100)
            self.assertEqual(result.returncode, 0, result.stderr)
            listed = result.stdout.split()
            names = ["seed001_section4_pi4.png", "seed001_section4_near_pi2.png", "seed001_section5_1.png",
                     "seed001_section5_2.png"]
            self.assertEqual([os.path.basename(p) for p in listed], names)
            for path in listed:
                with open(path, "rb") as f:
                    head = f.read(8)
                self.assertEqual(head, PNG_MAGIC, path)
                self.assertGreater(os.path.getsize(path), 10000, path)  # a plot, not an empty canvas


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "main_job", MainJob)
