#!/usr/bin/env python3
"""A normal start and Ctrl-C (SIGINT to the process group, as a terminal
sends it) of each launch file a user starts first, headless: nothing the
package's nodes print is a warning, an error, a traceback or a process
that died. Each run waits until its drones fly (or, for the demo, until it
ends by itself) before it is stopped."""
import os
import re
import signal
import subprocess
import threading
import time
import unittest

import rospy
import rostest

from quadrotor_sim import processes

NOISE = re.compile(r"\[ ?WARN\]|\[ERROR\]|\[FATAL\]|Traceback|has died")
# Not this package's: nodelet's own loader, stopped by the same Ctrl-C as its
# manager, sometimes finds the manager gone when it asks it to unload (a race
# of ROS 1's nodelet loader and roslaunch's parallel shutdown, seen on a
# loaded machine with 20 controller nodelets): its FATAL when the unload call
# fails, its WARN when the manager's unload service is already gone.
NODELET_UNLOAD_RACE = re.compile(r"\[FATAL\].*Failed to unload nodelet '[^']*` from manager `/controllers'"
                                 r"|\[ WARN\].*Couldn't find service /controllers/unload_nodelet, perhaps the "
                                 r"manager is already shut down")
FLYING = "at the take-off height"


class Run(object):
    def __init__(self, args):
        self.text = ""
        # Into a pipe, the nodes' output is read line by line only so.
        env = dict(os.environ, ROSCONSOLE_STDOUT_LINE_BUFFERED="1", PYTHONUNBUFFERED="1")
        self.proc = processes.start(["roslaunch", "quadrotor_sim"] + args + ["output:=screen"], env=env,
                                    stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        self._thread = threading.Thread(target=self._read, daemon=True)
        self._thread.start()

    def _read(self):
        for line in self.proc.stdout:
            self.text += line

    def wait_for(self, text, count, timeout):
        deadline = time.monotonic() + timeout
        while self.text.count(text) < count:
            if self.proc.poll() is not None or time.monotonic() > deadline:
                raise AssertionError("%d x '%s' not seen (%d):\n%s" % (count, text, self.text.count(text),
                                                                      self.text[-3000:]))
            time.sleep(0.1)

    def interrupt(self, timeout=40.0):
        """Ctrl-C: SIGINT to every process of the launch at once."""
        os.killpg(self.proc.pid, signal.SIGINT)
        try:
            self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            processes.kill(self.proc)
            raise AssertionError("the launch did not stop within %.0f s of Ctrl-C" % timeout)
        self._thread.join(5.0)

    def noise(self):
        return [line for line in self.text.splitlines()
                if NOISE.search(line) and not NODELET_UNLOAD_RACE.search(line)]


class QuietLogs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_quiet_logs")

    def quiet(self, args, ready, count=1, timeout=90.0, settle=2.0):
        run = Run(args)
        try:
            run.wait_for(ready, count, timeout)
            time.sleep(settle)
        finally:
            run.interrupt()
        self.assertEqual(run.noise(), [], " ".join(args))
        self.assertIn("done", run.text.splitlines()[-1] if run.text else "", run.text[-2000:])

    def test_sim(self):
        self.quiet(["sim.launch", "rviz:=false"], FLYING)

    def test_demo_headless_to_its_end(self):
        run = Run(["demo.launch", "rviz:=false", "real_time_factor:=0"])
        try:
            run.proc.wait(180.0)
            run._thread.join(5.0)
        finally:
            processes.stop(run.proc)
        self.assertIn("demo finished:", run.text)
        self.assertEqual(run.noise(), [])

    def test_demo_interrupted_mid_flight(self):
        self.quiet(["demo.launch", "rviz:=false"], FLYING)

    def test_multi(self):
        self.quiet(["multi.launch", "count:=3", "rviz:=false"], FLYING, 3)

    def test_swarm(self):
        self.quiet(["swarm.launch", "count:=20"], FLYING, 20, timeout=120.0)

    def test_swarm_in_two_shards_in_lockstep(self):
        self.quiet(["swarm.launch", "count:=20", "shards:=2", "lockstep:=true"], FLYING, 20, timeout=120.0)

    def test_forest(self):
        # Interrupted on its path between the trees.
        self.quiet(["forest.launch", "rviz:=false"], "forest_path: ", settle=5.0)

    def test_rotors_sim(self):
        self.quiet(["rotors_sim.launch"], "simulating base_link", settle=3.0)


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "quiet_logs", QuietLogs)
