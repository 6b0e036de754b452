#!/usr/bin/env python3
"""Randomised airframes from Python: World(seed=...) draws each vehicle's
airframe from the seed and its index, the same as Airframe.draw and bit for
bit the offline runner's drawn values on stderr; another seed another fleet;
reset(redraw=True) draws the next episode and episode=0 gives back the first;
the sensors' noise is the same whatever the world's seed; a draw refused
names the key."""
import os
import subprocess
import tempfile
import unittest

import numpy as np
import rospkg
import rostest

from quadrotor_sim import core, processes

REPO = rospkg.RosPack().get_path("quadrotor_sim")
BASE = os.path.join(REPO, "config", "airframes", "hummingbird_x.yaml")
DT = 0.001
# The simulator's test file: mass, two inertias and the thrust coefficient drawn.
RANDOMISED = os.path.join(REPO, "test", "config", "randomised_airframe.yaml")


def airframe_file(text):
    f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
    f.write(text)
    f.close()
    return f.name


def fleet(airframe, seed, m=4, **options):
    world = core.World(dt=DT, seed=seed)
    world.add_vehicles(airframe, np.zeros((m, 3)), sensors=False, **options)
    return world


class RandomisedAirframes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.path = RANDOMISED
        cls.airframe = core.load_airframe(cls.path)

    def test_the_loaded_airframe_holds_the_centres(self):
        a = self.airframe
        self.assertTrue(a.randomised)
        self.assertEqual(a.mass, 0.68)
        self.assertEqual(a.thrust_coefficient, 8.5e-6)
        self.assertAlmostEqual(a.inertia[0, 0], 0.007, places=15)
        self.assertEqual(a.drawn(), {})
        self.assertFalse(core.load_airframe(BASE).randomised)

    def test_each_vehicle_flies_its_draw_and_the_same_seed_gives_the_same_fleet(self):
        world = fleet(self.airframe, 21)
        again = fleet(self.airframe, 21)
        other = fleet(self.airframe, 22)
        keys = ["mass", "inertia[0]", "inertia[1]", "rotors.thrust_coefficient"]
        for i in range(4):
            drawn = world.airframe_of(i)
            self.assertFalse(drawn.randomised)
            self.assertEqual(list(drawn.drawn().keys()), keys)
            self.assertEqual(drawn.drawn(), self.airframe.draw(21, i).drawn())
            self.assertEqual(drawn.drawn(), again.airframe_of(i).drawn())
            self.assertNotEqual(drawn.drawn()["mass"], other.airframe_of(i).drawn()["mass"])
            self.assertEqual(drawn.mass, drawn.drawn()["mass"])
            self.assertEqual(drawn.inertia[1, 1], drawn.drawn()["inertia[1]"])
            self.assertEqual(drawn.thrust_coefficient, drawn.drawn()["rotors.thrust_coefficient"])
            self.assertTrue(0.6 <= drawn.mass <= 0.76)
            # The hover speeds are the draw's: k_f n Omega^2 = m g.
            omega = drawn.hover_speeds()
            self.assertAlmostEqual(4 * drawn.thrust_coefficient * omega[0] ** 2 / (drawn.mass * drawn.gravity), 1.0,
                                   places=12)
        self.assertNotEqual(world.airframe_of(0).mass, world.airframe_of(1).mass)
        # The default seed is 0.
        self.assertEqual(fleet(self.airframe, 0, m=1).airframe_of(0).drawn(), self.airframe.draw(0, 0).drawn())
        with self.assertRaises(IndexError):
            world.airframe_of(4)

    def test_the_runners_stderr_values_are_pythons_bit_for_bit(self):
        for seed in (0, 5):
            r = subprocess.run([processes.program("quadrotor_sim_offline"), "--airframe", self.path, "--duration",
                                "0.01", "--rotor-speeds", "0,0,0,0", "--seed", str(seed)],
                               check=True, capture_output=True, text=True)
            self.assertTrue(r.stdout.startswith("t,x,y,z,"))
            drawn = {}
            for line in r.stderr.splitlines():
                if line.startswith("quadrotor_sim_offline: drawn "):
                    key, value = line[len("quadrotor_sim_offline: drawn "):].split(" = ")
                    drawn[key] = float(value)
            self.assertEqual(drawn, fleet(self.airframe, seed, m=1).airframe_of(0).drawn())

    def test_a_redraw_draws_the_next_episode_and_episode_zero_the_first(self):
        world = fleet(self.airframe, 3, m=2)
        first = [world.airframe_of(i).drawn() for i in range(2)]
        world.command_rotor_speeds(np.full((2, 4), 800.0))
        world.step(100)
        world.reset(which=[1], redraw=True)
        self.assertEqual(world.airframe_of(0).drawn(), first[0])
        self.assertEqual(world.airframe_of(1).drawn(), self.airframe.draw(3, 1, 1).drawn())
        self.assertNotEqual(world.airframe_of(1).drawn(), first[1])
        np.testing.assert_array_equal(world.states()[1], [0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0])
        np.testing.assert_array_equal(world.rotor_speeds()[1], np.zeros(4))
        world.reset(redraw=True)
        self.assertEqual(world.airframe_of(0).drawn(), self.airframe.draw(3, 0, 1).drawn())
        self.assertEqual(world.airframe_of(1).drawn(), self.airframe.draw(3, 1, 2).drawn())
        world.reset(episode=0)
        self.assertEqual([world.airframe_of(i).drawn() for i in range(2)], first)
        # The same seed and the same resets: the same airframes.
        twin = fleet(self.airframe, 3, m=2)
        twin.reset(which=[1], redraw=True)
        twin.reset(redraw=True)
        twin.reset(episode=0)
        self.assertEqual([twin.airframe_of(i).drawn() for i in range(2)], first)
        world.step(10)  # flies on
        self.assertEqual(world.rotor_speeds().shape, (2, 4))
        with self.assertRaises(ValueError):
            world.reset(episode=-1)

    def test_the_sensors_noise_is_its_own_stream(self):
        # A drawn time constant does not move a vehicle at rest: its IMU's
        # noise is the same whatever the world's seed.
        path = airframe_file("base: %s\nrotors: {time_constant: {uniform: [0.01, 0.03]}}\n"
                             "sensors: {imu: {enabled: true, rate: 100.0}}\n" % BASE)
        readings = []
        for seed in (1, 2):
            world = core.World(dt=DT, seed=seed)
            world.add_vehicles(core.load_airframe(path), np.zeros((1, 3)))
            rows = []
            for _ in range(50):
                world.step(10)
                rows.append(world.sensor("imu")[0].copy())
            readings.append((world.airframe_of(0).time_constant, np.array(rows)))
        self.assertNotEqual(readings[0][0], readings[1][0])
        np.testing.assert_array_equal(readings[0][1], readings[1][1])
        self.assertGreater(np.std(readings[0][1][:, 3]), 0.0)  # noisy

    def test_a_draw_that_always_breaks_a_rule_is_refused_naming_the_key(self):
        path = airframe_file("base: %s\ninertia: [0.007, {uniform: [-0.001, 0.001]}, 0, 0, 0.007, 0, 0, 0, 0.012]\n"
                             % BASE)
        a = core.load_airframe(path)
        world = core.World(dt=DT)
        with self.assertRaisesRegex(ValueError, "key 'inertia': must be symmetric .*each of 100 draws"):
            world.add_vehicles(a, np.zeros((1, 3)), sensors=False)
        self.assertEqual(len(world), 0)
        with self.assertRaisesRegex(ValueError, "key 'mass.uniform': low 2 is above high 1"):
            core.parse_airframe("base: %s\nmass: {uniform: [2, 1]}\n" % BASE, "bad.yaml")


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "random_airframes", RandomisedAirframes)
