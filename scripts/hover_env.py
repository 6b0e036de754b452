#!/usr/bin/env python3
"""The vector environment quadrotor_sim.envs.VectorEnv flown by scripted
policies: M drones learn nothing here, they hover, and the script prints
each policy's mean return. numpy only; no learning library.

    rosrun quadrotor_sim hover_env.py [--envs M] [--seconds S] [--task hover|waypoints] [--seed N]

The task `hover` starts each drone within 0.5 m of a point 1.5 m up,
tilted up to 0.2 rad and moving, and rewards 1 - (|e| + 0.1 |v| + 0.05
|omega|) per control step (100 Hz) for 5 s; a crash (the ground, a tilt past
80 deg, 3 m away) gives -10 and ends the episode (quadrotor_sim/envs/tasks.py).
The policies, each at its own action level (quadrotor_sim/envs/actions.py):

  velocity  a proportional law on the position error: v = -e (saturated)
  rates     a PD law in numpy: the acceleration a = -k_p e - k_d v turned
            into a tilt of the thrust and body rates towards it, the thrust
            m (a + g) . z_body (the cascade's idea in a few lines)
  zero      every action 0: level hover thrust and no rates, whatever the
            start (a baseline)
"""
import argparse

import numpy as np

from quadrotor_sim.envs import VectorEnv
from quadrotor_sim.envs.tasks import rotate


def velocity_policy(env, obs):
    a = np.zeros((len(obs), 4))
    a[:, 0:3] = np.clip(-obs[:, 0:3], -1.0, 1.0)
    return a


def rates_policy(env, obs, k_p=4.0, k_d=3.0, k_att=6.0):
    """Body rates that turn the body z axis towards the wanted thrust
    direction, and the thrust that gives the wanted acceleration."""
    q, v_body = obs[:, 3:7], obs[:, 7:10]
    v = rotate(q, v_body)                        # world velocity
    acceleration = -k_p * obs[:, 0:3] - k_d * v + np.array([0.0, 0.0, env.airframe.gravity])
    z_wanted = acceleration / np.linalg.norm(acceleration, axis=1, keepdims=True)
    q_inverse = q * np.array([1.0, -1.0, -1.0, -1.0])
    z_wanted_body = rotate(q_inverse, z_wanted)  # in the body frame
    # The body z axis e_z turned towards it: omega = k (e_z x z_wanted).
    error = np.cross(np.array([0.0, 0.0, 1.0]), z_wanted_body)
    a = np.zeros((len(obs), 4))
    a[:, 0:2] = np.clip(k_att * error[:, 0:2] / env.actions.max_rate[0:2], -1.0, 1.0)
    thrust = env.airframe.mass * np.einsum("ij,ij->i", acceleration, rotate(q, np.tile([0.0, 0.0, 1.0],
                                                                                      (len(obs), 1))))
    a[:, 3] = np.clip(thrust / (env.airframe.mass * env.airframe.gravity) - 1.0, -1.0, 1.0)
    return a


def zero_policy(env, obs):
    return np.zeros((len(obs), 4))


def mean_return(env, policy, seconds, seed):
    """Mean return and count of the episodes that ended in `seconds` of sim time."""
    obs, _ = env.reset(seed=seed)
    total = np.zeros(env.num_envs)
    returns = []
    for _ in range(int(round(seconds / env.control_dt))):
        obs, rewards, terminated, truncated, _ = env.step(policy(env, obs))
        total += rewards
        for i in np.flatnonzero(terminated | truncated):
            returns.append(total[i])
            total[i] = 0.0
    return (float(np.mean(returns)) if returns else float("nan")), len(returns)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--envs", type=int, default=64)
    parser.add_argument("--seconds", type=float, default=20.0, help="sim seconds each policy flies")
    parser.add_argument("--task", default="hover", choices=("hover", "waypoints"))
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    for name, level, policy in (("velocity", "velocity", velocity_policy), ("rates", "rates", rates_policy),
                                ("zero", "rates", zero_policy)):
        env = VectorEnv(task=args.task, num_envs=args.envs, action_level=level, seed=args.seed)
        mean, episodes = mean_return(env, policy, args.seconds, args.seed)
        print("%-9s (%s) mean return %8.2f over %d episodes" % (name, level, mean, episodes))


if __name__ == "__main__":
    main()
