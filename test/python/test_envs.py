#!/usr/bin/env python3
"""The gym-style examples. scripts/hover_env.py: its scripted policies on
VectorEnv hover (a mean return near the 500 of a perfect 5 s hover) where
a zero action, which holds the start's tilt, crashes. scripts/forest_env.py: its observations have the
shapes and ranges its docstring gives, a finished vehicle starts again on
its next step (Gymnasium's next-step autoreset), and steering on the depth
images does better than flying straight (a higher mean return, fewer
contacts per episode) over the same seeded starts."""
import importlib.util
import os
import unittest

import numpy as np
import rospkg
import rostest

REPO = rospkg.RosPack().get_path("quadrotor_sim")


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(REPO, "scripts", name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


forest_env = load("forest_env")
hover_env = load("hover_env")


class HoverEnv(unittest.TestCase):
    def test_the_scripted_policies_hover_and_the_zero_action_does_not(self):
        from quadrotor_sim.envs import VectorEnv
        returns = {}
        for name, level, policy in (("velocity", "velocity", hover_env.velocity_policy),
                                    ("rates", "rates", hover_env.rates_policy),
                                    ("zero", "rates", hover_env.zero_policy)):
            env = VectorEnv(task="hover", num_envs=32, action_level=level, seed=5)
            returns[name], episodes = hover_env.mean_return(env, policy, 10.0, 5)
            self.assertGreaterEqual(episodes, 32, name)
        self.assertGreater(returns["velocity"], 380.0, returns)
        self.assertGreater(returns["rates"], 380.0, returns)
        self.assertLess(returns["zero"], 0.0, returns)


class ForestEnv(unittest.TestCase):
    def test_observations_and_the_next_step_autoreset(self):
        env = forest_env.ForestEnv(num_envs=4, seed=3, episode_seconds=4.0)
        obs, infos = env.reset(seed=3)
        self.assertEqual(infos, {})
        self.assertEqual((obs["depth"].shape, obs["depth"].dtype), ((4, 48, 64), np.float32))
        self.assertTrue(np.all((obs["depth"] >= 0.0) & (obs["depth"] <= 10.0)))
        self.assertEqual(obs["state"].shape, (4, 6))
        np.testing.assert_allclose(obs["state"][:, 1], 0.0, atol=0.01)          # at z*
        np.testing.assert_allclose(obs["state"][:, 5], env.goal_x, atol=0.01)   # from x = 0
        ends = 0
        for _ in range(400):
            before = obs
            obs, rewards, terminated, truncated, infos = env.step(forest_env.straight(obs))
            self.assertTrue(np.all(np.isfinite(rewards)))
            finished = terminated | truncated
            if finished.any():
                ends += int(np.count_nonzero(finished))
                # Next step: those start again at x = 0 and fly one control step from there (no reward).
                obs, rewards, terminated, truncated, _ = env.step(forest_env.straight(obs))
                np.testing.assert_array_equal(rewards[finished], 0.0)
                self.assertTrue(np.all(obs["state"][finished, 5] > env.goal_x - 0.2))
                self.assertFalse(np.any(terminated[finished] | truncated[finished]))
        self.assertGreater(ends, 4)
        # 4 s episodes at 2 m/s: truncated ones got about 8 m along x.
        self.assertEqual(env.max_steps, 200)

    def test_steering_on_depth_beats_flying_straight(self):
        env = forest_env.ForestEnv(num_envs=8, seed=0)
        straight = forest_env.evaluate(env, forest_env.straight, 20.0, 0)
        steering = forest_env.evaluate(env, forest_env.gap_steering, 20.0, 0)
        self.assertGreater(steering["mean_return"], straight["mean_return"] + 3.0, (straight, steering))
        self.assertLess(steering["contacts"] / max(steering["episodes"], 1),
                        straight["contacts"] / max(straight["episodes"], 1), (straight, steering))


if __name__ == "__main__":
    rostest.rosrun("quadrotor_sim", "envs", "__main__")  # every TestCase above
