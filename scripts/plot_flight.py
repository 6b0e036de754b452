#!/usr/bin/env python3
"""Plots a flight from a CSV file or a rosbag as PNGs.

The CSV is what quadrotor_sim_offline writes (t,x,y,z,qw,qx,qy,qz,roll,pitch,
yaw,u,v,w,p,q,r,rotor1..N,cmd1..N), or what demo_mission records, with the setpoint
columns x_ref, y_ref, z_ref and yaw_ref drawn dashed. A .bag file is read for
its odom, rotor_speeds and reference topics (in namespace --ns).

    plot_flight.py flight.csv|flight.bag --out-dir plots [--prefix NAME] [--title TEXT] [--ns NS]

writes NAME_position.png, NAME_attitude.png, NAME_rates.png, NAME_rotors.png.
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from quadrotor_sim.flight_log import read_bag, read_csv  # noqa: E402


def figure(title, rows):
    fig, axes = plt.subplots(rows, 1, figsize=(8, 2.2 * rows + 0.6), sharex=True, squeeze=False)
    fig.suptitle(title)
    return fig, [a[0] for a in axes]


def save(fig, out_dir, prefix, name):
    fig.tight_layout()
    path = os.path.join(out_dir, "%s_%s.png" % (prefix, name))
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plot(path, out_dir, prefix, title, ns=""):
    header, c = read_bag(path, ns) if path.endswith(".bag") else read_csv(path)
    for needed in ("t", "x", "y", "z", "roll", "pitch", "yaw", "p", "q", "r"):
        if needed not in c:
            raise SystemExit("%s: no column '%s' (header: %s)" % (path, needed, ",".join(header)))
    t = c["t"]
    written = []

    fig, axes = figure(title + ": position (world ENU)", 3)
    for ax, k in zip(axes, ("x", "y", "z")):
        ax.plot(t, c[k], label=k)
        if k + "_ref" in c:
            ax.plot(t, c[k + "_ref"], "--", label=k + " setpoint")
        ax.set_ylabel(k + " [m]")
        ax.grid(True)
        ax.legend(loc="best")
    axes[-1].set_xlabel("t [s]")
    written.append(save(fig, out_dir, prefix, "position"))

    fig, axes = figure(title + ": attitude (z-y-x Euler angles)", 3)
    for ax, k in zip(axes, ("roll", "pitch", "yaw")):
        ax.plot(t, [math.degrees(a) for a in c[k]], label=k)
        if k + "_ref" in c:
            ax.plot(t, [math.degrees(a) for a in c[k + "_ref"]], "--", label=k + " setpoint")
        ax.set_ylabel(k + " [deg]")
        ax.grid(True)
    axes[-1].set_xlabel("t [s]")
    written.append(save(fig, out_dir, prefix, "attitude"))

    def one_panel(what, keys, ylabel, name):
        fig, axes = figure(title + ": " + what, 1)
        for k in keys:
            axes[0].plot(t, c[k], label=k)
        axes[0].set_ylabel(ylabel)
        axes[0].set_xlabel("t [s]")
        axes[0].grid(True)
        axes[0].legend(loc="best")
        written.append(save(fig, out_dir, prefix, name))

    one_panel("body rates (FLU)", ("p", "q", "r"), "rate [rad/s]", "rates")
    rotors = [h for h in header if h.startswith("rotor") or h.startswith("cmd")]
    if rotors:
        one_panel("rotor speeds", rotors, "speed [rad/s]", "rotors")
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", help="a .csv or a .bag file")
    parser.add_argument("--out-dir", default=".")
    parser.add_argument("--prefix", default=None)
    parser.add_argument("--title", default=None)
    parser.add_argument("--ns", default="", help="namespace of the topics in a bag")
    args = parser.parse_args()
    if not os.path.isfile(args.csv):
        print("plot_flight.py: no such file: %s" % args.csv, file=sys.stderr)
        return 2
    os.makedirs(args.out_dir, exist_ok=True)
    prefix = args.prefix or os.path.splitext(os.path.basename(args.csv))[0]
    for path in plot(args.csv, args.out_dir, prefix, args.title or prefix, args.ns):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
