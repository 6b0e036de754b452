#!/usr/bin/env python3
"""Reproduces the experiments of seed 001 with quadrotor_sim_offline and
writes them as PNGs.

Section 4: a constant body rate of (0, 1, 0) rad/s from the Euler angles
(0.1, pi/4, 0) and (0.1, pi/2 - 0.1, 0), integrated once with Euler angles
(seed 001 eq. 1) and once with the quaternion (eq. 7), both by RK4 with 126
steps per turn. Near pitch 90 deg the Euler model goes wrong; the quaternion
one does not.

Section 5: the attitude model (eq. 11, 13) with the table 1 airframe and
squared rotor speeds (110, 110, 90, 90) and (110, 120, 90, 80).

    reproduce_seed001.py --out-dir DIR [--runner PATH] [--airframe FILE]
"""
import argparse
import csv
import io
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def find_runner():
    try:
        out = subprocess.run(
            ["catkin_find", "--first-only", "--libexec", "quadrotor_sim", "quadrotor_sim_offline"],
            check=True, capture_output=True, text=True).stdout.strip()
        if out:
            return out
    except (OSError, subprocess.CalledProcessError):
        pass
    raise SystemExit("reproduce_seed001.py: cannot find quadrotor_sim_offline "
                     "(source the workspace's devel/setup.bash or pass --runner)")


def find_airframe():
    try:
        import rospkg
        return os.path.join(rospkg.RosPack().get_path("quadrotor_sim"), "config", "airframes", "seed001.yaml")
    except Exception:  # rospkg missing or package not on ROS_PACKAGE_PATH
        here = os.path.dirname(os.path.abspath(__file__))
        return os.path.join(here, "..", "config", "airframes", "seed001.yaml")


def run(runner, args):
    result = subprocess.run([runner] + args, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit("quadrotor_sim_offline failed: %s" % result.stderr.strip())
    rows = list(csv.DictReader(io.StringIO(result.stdout)))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def section4(runner, airframe, out_dir):
    turn = 2 * math.pi
    h = turn / 126
    written = []
    for label, theta0 in (("pi4", math.pi / 4), ("near_pi2", math.pi / 2 - 0.1)):
        fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
        fig.suptitle("seed 001 section 4: body rate (0, 1, 0) rad/s from (0.1, %.4f, 0)" % theta0)
        for model, style in (("euler", "-"), ("quaternion", "--")):
            c = run(runner, ["--airframe", airframe, "--duration", repr(2 * turn), "--dt", repr(h),
                             "--attitude-only", "--attitude-model", model, "--rotor-speeds", "0,0,0,0",
                             "--initial-rpy", "0.1,%r,0" % theta0, "--initial-rates", "0,1,0"])
            for ax, k in zip(axes, ("roll", "pitch", "yaw")):
                ax.plot(c["t"], [math.degrees(a) for a in c[k]], style, label=model)
                ax.set_ylabel(k + " [deg]")
                ax.grid(True)
        axes[0].legend(loc="best")
        axes[-1].set_xlabel("t [s] (one turn = 2 pi s)")
        fig.tight_layout()
        path = os.path.join(out_dir, "seed001_section4_%s.png" % label)
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    return written


def section5(runner, airframe, out_dir):
    written = []
    for label, squares in (("1", "110,110,90,90"), ("2", "110,120,90,80")):
        c = run(runner, ["--airframe", airframe, "--duration", "40", "--dt", "0.001", "--every", "50",
                         "--attitude-only", "--rotor-speeds-squared", squares])
        fig, ax = plt.subplots(1, 1, figsize=(8, 3.5))
        for k in ("roll", "pitch", "yaw"):
            ax.plot(c["t"], [math.degrees(a) for a in c[k]], label=k)
        ax.set_title("seed 001 section 5: Omega^2 = (%s), quaternion model" % squares)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("angle [deg]")
        ax.grid(True)
        ax.legend(loc="best")
        fig.tight_layout()
        path = os.path.join(out_dir, "seed001_section5_%s.png" % label)
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out-dir", default=".")
    parser.add_argument("--runner", default=None)
    parser.add_argument("--airframe", default=None)
    args = parser.parse_args()
    runner = args.runner or find_runner()
    airframe = args.airframe or find_airframe()
    os.makedirs(args.out_dir, exist_ok=True)
    for path in section4(runner, airframe, args.out_dir) + section5(runner, airframe, args.out_dir):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
