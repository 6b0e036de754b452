#!/usr/bin/env python3
"""A gym-style task on quadrotor_sim.core: M quadrotors learn to hover at a
point, stepped together in one World. numpy only; no learning library.

    rosrun quadrotor_sim hover_env.py [--envs M] [--episodes N] [--airframe FILE]

HoverEnv follows the gym vector-environment convention: reset() returns the
observations (M x 13), step(actions) returns (observations, rewards, dones,
info), and a vehicle whose episode ended starts a new one at once.

  observation  position error p - p* (world, m), attitude quaternion
               qw,qx,qy,qz (body -> world), body velocity (m/s), body rates (rad/s)
  action       one number per rotor in [-1, 1]: -1 the lowest rotor speed,
               +1 the highest (or, with level=..., a reference row of
               quadrotor_sim.core.REFERENCE_COLUMNS[level] for the cascade)
  reward       1 - (|p - p*| + 0.1 |v| + 0.05 |omega|) per control step (1
               for each step aloft at the point, at rest), -10 on a crash
               (below 5 cm, farther than 3 m from p*, or tilted more than 80
               degrees), which ends the episode

Run as a script, it flies a few episodes with two policies, the cascade
controller at position level (as a reference) and random rotor speeds, and
prints each policy's mean return, episode length and share of crashes.
"""
import argparse
import os

import numpy as np
import rospkg

from quadrotor_sim import core


class HoverEnv:
    def __init__(self, airframe_path, num_envs=16, target=(0.0, 0.0, 1.5), control_dt=0.01, episode_seconds=5.0,
                 level="rotor_speeds", controller_path=None, seed=0):
        self.airframe = core.load_airframe(airframe_path)
        self.num_envs = num_envs
        self.target = np.asarray(target, dtype=float)
        self.world = core.World(dt=0.001)
        self.world.add_vehicles(self.airframe, np.tile(self.target, (num_envs, 1)), start_at_hover=True,
                                sensors=False)
        self.steps_per_action = int(round(control_dt / self.world.dt))
        self.control_dt = self.steps_per_action * self.world.dt
        self.max_steps = int(round(episode_seconds / self.control_dt))
        self.level = level
        self.controllers = None
        if level != "rotor_speeds":
            self.controllers = core.Controllers(self.world, core.load_controller_params(controller_path))
        self.rng = np.random.default_rng(seed)
        self.elapsed = np.zeros(num_envs, dtype=int)
        self.states = np.empty((num_envs, len(core.STATE_COLUMNS)))
        self.lo, self.hi = self.airframe.min_speed, self.airframe.max_speed

    def _random_states(self, count):
        """Starts within 0.5 m of the target, tilted up to 0.2 rad, moving up to 0.5 m/s."""
        x = np.zeros((count, len(core.STATE_COLUMNS)))
        x[:, 0:3] = self.target + self.rng.uniform(-0.5, 0.5, (count, 3))
        axis = self.rng.normal(size=(count, 3))
        axis /= np.linalg.norm(axis, axis=1, keepdims=True)
        angle = self.rng.uniform(0.0, 0.2, (count, 1))
        x[:, 3:4] = np.cos(angle / 2.0)
        x[:, 4:7] = axis * np.sin(angle / 2.0)
        x[:, 7:10] = self.rng.uniform(-0.5, 0.5, (count, 3))
        return x

    def _observe(self):
        obs = self.states.copy()
        obs[:, 0:3] -= self.target
        return obs

    def reset(self, seed=None):
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self.world.reset()
        self.world.place(self._random_states(self.num_envs),
                         rotor_speeds=np.tile(self.airframe.hover_speeds(), (self.num_envs, 1)))
        if self.controllers is not None:
            self.controllers.reset()
        self.elapsed[:] = 0
        self.world.states(out=self.states)
        return self._observe()

    def step(self, actions):
        if self.controllers is None:
            a = np.clip(np.asarray(actions, dtype=float), -1.0, 1.0)
            self.world.command_rotor_speeds(self.lo + (a + 1.0) * 0.5 * (self.hi - self.lo))
        else:
            self.controllers.update(self.level, actions, self.control_dt)
        self.world.step(self.steps_per_action)
        self.world.states(out=self.states)
        self.elapsed += 1

        error = np.linalg.norm(self.states[:, 0:3] - self.target, axis=1)
        speed = np.linalg.norm(self.states[:, 7:10], axis=1)
        spin = np.linalg.norm(self.states[:, 10:13], axis=1)
        reward = 1.0 - (error + 0.1 * speed + 0.05 * spin)
        # The body z axis's vertical component, 1 - 2 (qx^2 + qy^2): cos of the tilt.
        up = 1.0 - 2.0 * (self.states[:, 4] ** 2 + self.states[:, 5] ** 2)
        low = self.states[:, 2] < self.airframe.ground_height + 0.05
        crashed = low | (error > 3.0) | (up < np.cos(np.radians(80)))
        crashed |= self.world.failed()
        reward[crashed] -= 10.0
        done = crashed | (self.elapsed >= self.max_steps)
        info = {"crashed": crashed, "position_error": error}
        if done.any():
            self._restart(done)
        return self._observe(), reward, done, info

    def _restart(self, done):
        """New episodes for the vehicles that are done; the others fly on as they are."""
        x = self.states.copy()
        x[done] = self._random_states(int(done.sum()))
        speeds = self.world.rotor_speeds()
        speeds[done] = self.airframe.hover_speeds()
        self.world.place(x, rotor_speeds=speeds)
        self.elapsed[done] = 0
        self.world.states(out=self.states)


def evaluate(env, policy, episodes):
    """Mean return, length (control steps) and share of crashes over the
    first `episodes` episodes of every vehicle."""
    obs = env.reset(seed=1)
    total = np.zeros(env.num_envs)
    length = np.zeros(env.num_envs, dtype=int)
    finished = np.zeros(env.num_envs, dtype=int)
    ended = []
    while len(ended) < episodes * env.num_envs:
        obs, reward, done, info = env.step(policy(obs))
        total += reward
        length += 1
        for i in np.flatnonzero(done):
            if finished[i] < episodes:
                ended.append((total[i], length[i], info["crashed"][i]))
                finished[i] += 1
            total[i], length[i] = 0.0, 0
    returns, lengths, crashes = np.array(ended, dtype=float).T
    return returns.mean(), lengths.mean(), crashes.mean()


def scale(figures):
    """(return, length, crash share) with the share in per cent."""
    return figures[0], figures[1], 100.0 * figures[2]


def main():
    share = rospkg.RosPack().get_path("quadrotor_sim")
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--envs", type=int, default=16)
    parser.add_argument("--episodes", type=int, default=2)
    parser.add_argument("--airframe", default=os.path.join(share, "config", "airframes", "hummingbird_x.yaml"))
    parser.add_argument("--controller", default=os.path.join(share, "config", "controller.yaml"))
    args = parser.parse_args()

    # The cascade at position level: the action is the target itself (yaw 0).
    env = HoverEnv(args.airframe, args.envs, level="position", controller_path=args.controller)
    hold = np.tile(np.append(env.target, 0.0), (args.envs, 1))
    report = "%s: mean return %.1f, episode %.0f steps, %.0f %% crashed"
    print(report % (("cascade at position level",) + scale(evaluate(env, lambda obs: hold, args.episodes))))

    env = HoverEnv(args.airframe, args.envs)
    rng = np.random.default_rng(2)
    random_policy = lambda obs: rng.uniform(-1.0, 1.0, (args.envs, env.airframe.rotor_count))  # noqa: E731
    print(report % (("random rotor speeds",) + scale(evaluate(env, random_policy, args.episodes))))


if __name__ == "__main__":
    main()
