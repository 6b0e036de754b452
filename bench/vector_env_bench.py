#!/usr/bin/env python3
"""quadrotor_sim.envs.VectorEnv's throughput: environment steps per wall
second (each a controller update and ten physics steps at 1 kHz, actions
at 100 Hz, rate-and-thrust actions on hummingbird_x.yaml, every core), at
M = 4,096 vehicles and at M = 1, and the share of the step's wall time
outside the action level's apply (its scaling and the controllers' update)
and the physics steps: the observations, the rewards and the autoreset
(whose World calls are counted in it), measured in the same run.

    bench/vector_env_bench.py [--quick]

Prints `name value` lines:
  vector_env_steps_per_second_m4096   environment steps per wall second, M = 4,096
  vector_env_steps_per_cpu_second_m4096  per CPU second of the process's threads (what
                                      the machine's other work does not change)
  vector_env_python_share_m4096       the share of that time outside apply and the physics steps
  vector_env_steps_per_second_m1      the same with one vehicle
  vector_env_steps_per_cpu_second_m1
  vector_env_python_share_m1
"""
import argparse
import time

import numpy as np

from quadrotor_sim.envs import VectorEnv


def measure(num_envs, seconds):
    """(environment steps per second, Python's share) of a hover flown with
    random rate actions (a crash, reset on the next step, comes now and then)."""
    env = VectorEnv(task="hover", num_envs=num_envs, action_level="rates", seed=0)
    rng = np.random.default_rng(0)
    actions = 0.1 * rng.uniform(-1.0, 1.0, (64, num_envs, 4))
    env.reset(seed=0)
    in_core = [0.0]
    apply, advance = env.actions.apply, env._advance

    def timed(f):
        def g(*args):
            t = time.perf_counter()
            f(*args)
            in_core[0] += time.perf_counter() - t
        return g

    env.actions.apply, env._advance = timed(apply), timed(advance)
    for k in range(3):  # warm
        env.step(actions[k])
    in_core[0] = 0.0
    steps, start, cpu = 0, time.perf_counter(), time.process_time()
    while time.perf_counter() - start < seconds:
        env.step(actions[steps % 64])
        steps += 1
    wall = time.perf_counter() - start
    cpu = time.process_time() - cpu  # every thread's
    return num_envs * steps / wall, 1.0 - in_core[0] / wall, num_envs * steps / cpu


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    seconds = 3.0 if args.quick else 10.0
    for m in (4096, 1):
        rate, share, per_cpu = measure(m, seconds)
        print("vector_env_steps_per_second_m%d %.0f" % (m, rate))
        print("vector_env_steps_per_cpu_second_m%d %.0f" % (m, per_cpu))
        print("vector_env_python_share_m%d %.3f" % (m, share))


if __name__ == "__main__":
    main()
