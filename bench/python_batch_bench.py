#!/usr/bin/env python3
"""Vehicle-steps per second of batch flights from Python (quadrotor_sim.core)
against the C++ World (quadrotor_sim_batch_bench), in one run:

    bench/python_batch_bench.py [--quick] [--airframe FILE]

Each step of the Python loop commands every vehicle from one (M x 4) numpy
array, steps the World and reads every state into one preallocated (M x 13)
array; the C++ loop commands every vehicle and steps, the same flights
(hover speeds x 1.02, rotor 1 a little faster, vehicles 2 m apart, sensors
off). Their runs alternate, best of 3 each. Prints

  python_batch_vehicle_steps_per_second_m1
  python_batch_vehicle_steps_per_second_m1000
  core_batch_vehicle_steps_per_second_m1000
  python_batch_share_of_core_m1000   the second over the third
"""
import argparse
import os
import subprocess
import sys
import time

import numpy as np
import rospkg

from quadrotor_sim import core, processes

M_LARGE = 1000


def flights(airframe, m):
    """The World of the C++ benchmark, from Python, and its commands."""
    world = core.World(dt=0.001)
    i = np.arange(m)
    positions = np.column_stack([2.0 * (i % 32), 2.0 * (i // 32), np.ones(m)])
    world.add_vehicles(airframe, positions, restart_on_failure=False, sensors=False)
    u = np.tile(airframe.hover_speeds() * 1.02, (m, 1))
    u[:, 0] *= 1.0 + 1e-3 * (1 + i % 7)
    return world, u


def python_rate(airframe, m, steps):
    world, u = flights(airframe, m)
    states = np.empty((m, len(core.STATE_COLUMNS)))
    start = time.perf_counter()
    for _ in range(steps):
        world.command_rotor_speeds(u)
        world.step()
        world.states(out=states)
    seconds = time.perf_counter() - start
    if world.failed().any():
        raise RuntimeError("a flight failed")
    return m * steps / seconds


def core_rate(airframe_path, m, steps):
    out = subprocess.run([processes.program("quadrotor_sim_batch_bench"), airframe_path, str(m), str(steps), "1"],
                         check=True, capture_output=True, text=True).stdout
    key = "core_batch_vehicle_steps_per_second_m%d" % m
    for line in out.splitlines():
        if line.startswith(key + " "):
            return float(line.split()[1])
    raise RuntimeError("no %s in: %s" % (key, out))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="shorter runs")
    parser.add_argument("--airframe", default=os.path.join(rospkg.RosPack().get_path("quadrotor_sim"), "test", "config",
                                                           "airframes", "hummingbird_x_drag_free.yaml"))
    args = parser.parse_args()
    airframe = core.load_airframe(args.airframe)
    steps_one, steps_large = (50000, 500) if args.quick else (200000, 2000)
    best = {"m1": 0.0, "m1000": 0.0, "core": 0.0}
    for _ in range(3):
        best["m1"] = max(best["m1"], python_rate(airframe, 1, steps_one))
        best["m1000"] = max(best["m1000"], python_rate(airframe, M_LARGE, steps_large))
        best["core"] = max(best["core"], core_rate(args.airframe, M_LARGE, steps_large))
    print("python_batch_vehicle_steps_per_second_m1 %.0f" % best["m1"])
    print("python_batch_vehicle_steps_per_second_m1000 %.0f" % best["m1000"])
    print("core_batch_vehicle_steps_per_second_m1000 %.0f" % best["core"])
    print("python_batch_share_of_core_m1000 %.2f" % (best["m1000"] / best["core"]))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
