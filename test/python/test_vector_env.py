#!/usr/bin/env python3
"""quadrotor_sim.envs.VectorEnv in Gymnasium 1.x's vector shape: batched
and single spaces with their bounds, a seeded reset that repeats bit for
bit, each action level's zero a hover, a velocity policy that hovers and
flies the waypoints, next-step autoreset after a crash, truncation at the
episode's length, bad actions refused, and, with a Gymnasium installed, the
class a gymnasium.vector.VectorEnv and the tasks registered."""
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

import numpy as np
import rostest

from quadrotor_sim.envs import VectorEnv


def towards(obs, gain=0.5):
    """Velocity actions that close the position error (the first three
    state numbers), yaw 0."""
    a = np.zeros((len(obs), 4))
    a[:, 0:3] = np.clip(-gain * obs[:, 0:3], -1.0, 1.0)
    return a


def hover_zero_actions(env, steps):
    """Every vehicle level and at rest at the hover target (1.5 m up) on
    its hover speeds, then `steps` zero actions: the last step's result."""
    x = env.world.states()
    x[:, 0:3] = [0.0, 0.0, 1.5]
    x[:, 3:7] = [1.0, 0.0, 0.0, 0.0]
    x[:, 7:13] = 0.0
    env.world.place(x, rotor_speeds=env.hover)
    env.world.states(out=env.states)
    for _ in range(steps):
        result = env.step(np.zeros((env.num_envs, env.actions.size)))
    return result


class Spaces(unittest.TestCase):
    def test_batched_and_single_spaces(self):
        env = VectorEnv(task="hover", num_envs=5, action_level="rates", seed=0)
        self.assertEqual(env.single_action_space.shape, (4,))
        self.assertEqual(env.action_space.shape, (5, 4))
        np.testing.assert_array_equal(env.action_space.low, -1.0)
        np.testing.assert_array_equal(env.action_space.high, 1.0)
        self.assertEqual(env.single_observation_space.shape, (13,))
        self.assertEqual(env.observation_space.shape, (5, 13))
        self.assertEqual(env.metadata["autoreset_mode"], "next_step")
        rotors = VectorEnv(task="hover", num_envs=2, action_level="rotor_speeds")
        self.assertEqual(rotors.action_space.shape, (2, 4))
        waypoints = VectorEnv(task="waypoints", num_envs=2, action_level="velocity")
        self.assertEqual(waypoints.observation_space.shape, (2, 16))
        sample = env.action_space.sample()
        self.assertTrue(env.action_space.contains(sample))
        with self.assertRaisesRegex(ValueError, "task 'hoover' is not one of hover, waypoints, forest"):
            VectorEnv(task="hoover")
        with self.assertRaisesRegex(ValueError, "action_level 'thrust' is not one of rotor_speeds, rates"):
            VectorEnv(action_level="thrust")


class Episodes(unittest.TestCase):
    def test_a_seeded_reset_repeats_and_another_seed_differs(self):
        a = VectorEnv(task="hover", num_envs=8, seed=1)
        b = VectorEnv(task="hover", num_envs=8, seed=1)
        oa, ob = a.reset(seed=7)[0], b.reset(seed=7)[0]
        np.testing.assert_array_equal(oa, ob)
        self.assertFalse(np.array_equal(oa, VectorEnv(task="hover", num_envs=8, seed=1).reset(seed=8)[0]))
        # Starts within 0.5 m of the target, each row a unit quaternion.
        self.assertTrue(np.all(np.abs(oa[:, 0:3]) <= 0.5))
        np.testing.assert_allclose(np.linalg.norm(oa[:, 3:7], axis=1), 1.0, atol=1e-12)
        for _ in range(20):
            ra = a.step(towards(oa))
            rb = b.step(towards(ob))
            oa, ob = ra[0], rb[0]
        np.testing.assert_array_equal(ra[1], rb[1])

    def test_every_levels_zero_action_holds_a_level_hover(self):
        """From level and at rest at the target, a zero action is a hover at
        every level: after 1 s the drone is within 1 mm of where it started."""
        for level in ("rates", "attitude", "velocity"):
            env = VectorEnv(task="hover", num_envs=2, action_level=level, seed=0)
            env.reset(seed=0)
            obs = hover_zero_actions(env, 100)
            obs, rewards, terminated, truncated, _ = obs
            self.assertFalse(np.any(terminated | truncated), level)
            np.testing.assert_allclose(obs[:, 0:3], 0.0, atol=1e-3, err_msg=level)
            np.testing.assert_allclose(rewards, 1.0, atol=5e-3, err_msg=level)

    def test_a_velocity_policy_hovers_at_the_target_until_truncated(self):
        env = VectorEnv(task="hover", num_envs=16, action_level="velocity", seed=2)
        obs, _ = env.reset(seed=2)
        self.assertEqual(env.max_steps, 500)  # 5 s at 100 Hz
        total = np.zeros(16)
        for k in range(500):
            obs, rewards, terminated, truncated, _ = env.step(towards(obs, gain=1.0))
            total += rewards
            self.assertFalse(np.any(terminated))
            if k < 499:
                self.assertFalse(np.any(truncated))
        self.assertTrue(np.all(truncated))
        np.testing.assert_array_less(np.linalg.norm(obs[:, 0:3], axis=1), 0.05)
        # 500 steps, the reward near 1 once there.
        self.assertGreater(total.mean(), 400.0)
        self.assertTrue(np.all(total > 350.0), total)
        # Next step: every vehicle starts again (reward 0, no flag).
        obs, rewards, terminated, truncated, _ = env.step(towards(obs))
        np.testing.assert_array_equal(rewards, 0.0)
        self.assertFalse(np.any(terminated | truncated))
        self.assertTrue(np.all(np.abs(obs[:, 0:3]) <= 0.5 + 0.05))

    def test_a_crash_ends_the_episode_and_the_next_step_starts_another(self):
        env = VectorEnv(task="hover", num_envs=3, action_level="rotor_speeds", seed=0)
        obs, _ = env.reset(seed=0)
        crashed_at = None
        for k in range(300):
            obs, rewards, terminated, truncated, infos = env.step(-np.ones((3, 4)))  # rotors at their least
            if terminated.any():
                crashed_at = k
                break
        self.assertIsNotNone(crashed_at)
        # Falling from about 1.5 m with no thrust: on the ground (below 5 cm) near sqrt(2 h / g) = 0.55 s.
        self.assertLess(crashed_at, 80)
        np.testing.assert_array_equal(rewards[terminated], -10.0)
        self.assertTrue(np.all(infos["crashed"][terminated]))
        ended = terminated.copy()
        obs, rewards, terminated, truncated, _ = env.step(np.zeros((3, 4)))
        np.testing.assert_array_equal(rewards[ended], 0.0)
        self.assertFalse(np.any(terminated[ended]))
        self.assertTrue(np.all(obs[ended, 2] > -0.6))  # back at the start, within 0.5 m of 1.5 m up

    def test_a_velocity_policy_flies_the_waypoints(self):
        env = VectorEnv(task="waypoints", num_envs=8, action_level="velocity", seed=4)
        obs, _ = env.reset(seed=4)
        finished = np.zeros(8, dtype=bool)
        for _ in range(env.max_steps):
            obs, rewards, terminated, truncated, infos = env.step(towards(obs, gain=1.0))
            finished |= infos["finished"]
            self.assertFalse(np.any(infos["crashed"]))
            if finished.all():
                break
        self.assertTrue(np.all(finished))

    def test_sensor_readings_follow_the_state_row(self):
        """sensors=("imu",): the IMU's six columns after the 13 of the state;
        hovering level they read about +g on the accelerometer's z."""
        env = VectorEnv(task="hover", num_envs=4, action_level="velocity", seed=3, sensors=("imu",))
        self.assertEqual(env.single_observation_space.shape, (19,))
        obs, _ = env.reset(seed=3)
        for _ in range(300):
            obs, _, terminated, truncated, _ = env.step(towards(obs, gain=1.0))
        self.assertEqual(obs.shape, (4, 19))
        np.testing.assert_allclose(obs[:, 15], 9.81, atol=0.5)  # az, m/s^2 (noisy)
        with self.assertRaisesRegex(ValueError, "sensors: no sensor lidar .*imu"):
            VectorEnv(sensors=("lidar",))

    def test_bad_actions_are_refused(self):
        env = VectorEnv(task="hover", num_envs=2, seed=0)
        env.reset()
        with self.assertRaisesRegex(ValueError, "row 1 is not"):
            env.step(np.array([[0.0] * 4, [0.0, np.nan, 0.0, 0.0]]))
        with self.assertRaises(ValueError):
            env.step(np.zeros((3, 4)))
        # A flat array of the right count, or rows of another width, are not M x 4 either.
        with self.assertRaisesRegex(ValueError, r"step: the actions must be 2 x 4, got \(8,\)"):
            env.step(np.zeros(8))
        with self.assertRaisesRegex(ValueError, r"step: the actions must be 2 x 4, got \(4, 2\)"):
            env.step(np.zeros((4, 2)))

    def test_the_forest_task_takes_an_airframe_path_relative_to_the_working_folder(self):
        here = os.getcwd()
        repo = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
        try:
            os.chdir(os.path.join(repo, "config"))
            env = VectorEnv(task="forest", num_envs=1, action_level="velocity", seed=0,
                            airframe=os.path.join("airframes", "hummingbird_x.yaml"))
        finally:
            os.chdir(here)
        obs, _ = env.reset(seed=0)
        self.assertEqual(obs["depth"].shape[0], 1)
        self.assertEqual(env.airframe.mass, 0.716)


class Randomised(unittest.TestCase):
    def airframe(self, directory):
        base = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "airframes",
                            "hummingbird_x.yaml")
        path = os.path.join(directory, "light_and_heavy.yaml")
        with open(path, "w") as f:
            f.write("base: %s\nmass: {value: 0.716, scale: [0.8, 1.2]}\n" % os.path.abspath(base))
        return path

    def test_each_episode_flies_a_new_draw_and_a_seed_repeats_them(self):
        with tempfile.TemporaryDirectory() as d:
            path = self.airframe(d)
            env = VectorEnv(task="hover", num_envs=6, action_level="rates", seed=11, airframe=path)
            twin = VectorEnv(task="hover", num_envs=6, action_level="rates", seed=11, airframe=path)

            def masses(e):
                return np.array([e.world.airframe_of(i).mass for i in range(e.num_envs)])
            env.reset(seed=2)
            twin.reset(seed=2)
            first = masses(env)
            np.testing.assert_array_equal(first, masses(twin))
            self.assertTrue(np.all((first >= 0.8 * 0.716) & (first <= 1.2 * 0.716)))
            self.assertGreater(np.ptp(first), 0.01)
            # Level at the target, a zero rate action's thrust is each drone's own weight: it hovers.
            obs = hover_zero_actions(env, 100)
            np.testing.assert_allclose(obs[0][:, 0:3], 0.0, atol=2e-3)
            # A new episode, a new draw.
            env.done[:] = True
            env.step(np.zeros((6, 4)))
            self.assertFalse(np.array_equal(masses(env), first))
            env.reset(seed=2)
            np.testing.assert_array_equal(masses(env), first)


class Gymnasium(unittest.TestCase):
    def test_with_gymnasium_installed_it_is_a_vector_env_and_registered(self):
        """A stand-in gymnasium package on the path (Debian has none): the
        class derives from its vector.VectorEnv, the spaces are its Box,
        and each task is registered with a vector entry point."""
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "gymnasium"))
            with open(os.path.join(d, "gymnasium", "__init__.py"), "w") as f:
                f.write(textwrap.dedent("""
                    import types
                    registry = {}
                    def register(id, vector_entry_point=None, kwargs=None, **rest):
                        registry[id] = (vector_entry_point, kwargs)
                    class VectorEnv: pass
                    vector = types.SimpleNamespace(VectorEnv=VectorEnv)
                    class Box:
                        def __init__(self, low, high, shape=None, dtype=None):
                            self.low, self.high, self.shape, self.dtype = low, high, shape, dtype
                        def seed(self, seed=None): pass
                    class Dict:
                        def __init__(self, spaces): self.spaces = spaces
                    spaces = types.SimpleNamespace(Box=Box, Dict=Dict)
                    import sys; sys.modules["gymnasium.spaces"] = spaces
                    """))
            code = textwrap.dedent("""
                import gymnasium
                from quadrotor_sim.envs import VectorEnv
                env = VectorEnv(task="hover", num_envs=3)
                assert isinstance(env, gymnasium.vector.VectorEnv)
                assert isinstance(env.action_space, gymnasium.Box), type(env.action_space)
                assert env.action_space.shape == (3, 4)
                for k in sorted(gymnasium.registry):
                    print(k, gymnasium.registry[k][0], gymnasium.registry[k][1]["task"])
                """)
            env = dict(os.environ, PYTHONPATH=d + os.pathsep + os.environ.get("PYTHONPATH", ""))
            out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertEqual(out.stdout.split("\n")[:3],
                             ["quadrotor_sim/Forest-v0 quadrotor_sim.envs:VectorEnv forest",
                              "quadrotor_sim/Hover-v0 quadrotor_sim.envs:VectorEnv hover",
                              "quadrotor_sim/Waypoints-v0 quadrotor_sim.envs:VectorEnv waypoints"])


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "vector_env", "__main__")  # every TestCase above
