#!/usr/bin/env python3
"""A long flight, not part of the tests: the simulator and the controller in
lockstep, unpaced, flying random waypoints for --hours of sim time. At the end
it prints a report: NaN seen, worst quaternion norm error, odometry period,
resident memory of both nodes at the start and the end.

    long_run.py [--hours 1.0] [--seed 1] [--real-time-factor 0] [--airframe FILE.yaml]

Needs the workspace sourced (scripts/build.sh, devel/setup.bash). Starts its
own roscore on a free port and stops what it started. If sim.launch stops,
or no odometry comes for a while (the simulator gone), it ends at once with
"long run: FAILED" and the reason.
"""
import argparse
import math
import random
import subprocess
import sys
import threading
import time

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry

from quadrotor_sim import processes


def rss_kib(pattern):
    pids = subprocess.run(["pgrep", "-f", pattern], capture_output=True, text=True).stdout.split()
    total = 0
    for pid in pids:
        try:
            with open("/proc/%s/status" % pid) as f:
                total += next(int(l.split()[1]) for l in f if l.startswith("VmRSS:"))
        except (OSError, StopIteration):
            pass
    return total


class Monitor(object):
    def __init__(self):
        self.lock = threading.Lock()
        self.count = 0
        self.nan = 0
        self.worst_norm = 0.0
        self.periods = {}
        self.last = None
        self.t = 0.0
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=100000, tcp_nodelay=True)

    def on_odom(self, m):
        p, q, v, w = m.pose.pose.position, m.pose.pose.orientation, m.twist.twist.linear, m.twist.twist.angular
        values = (p.x, p.y, p.z, q.w, q.x, q.y, q.z, v.x, v.y, v.z, w.x, w.y, w.z)
        t = m.header.stamp.to_sec()
        with self.lock:
            self.count += 1
            if not all(math.isfinite(x) for x in values):
                self.nan += 1
            self.worst_norm = max(self.worst_norm, abs(math.sqrt(q.w ** 2 + q.x ** 2 + q.y ** 2 + q.z ** 2) - 1.0))
            if self.last is not None and t > self.last:
                period = round(t - self.last, 6)
                self.periods[period] = self.periods.get(period, 0) + 1
            self.last = max(t, self.last or t)
            self.t = t


class Stopped(Exception):
    """The flight cannot go on: sim.launch ended or the odometry stopped."""


class Watchdog(object):
    """Raises Stopped from check() once `launch` has exited, or when the
    odometry's sim time has not moved for `stall` wall seconds."""

    def __init__(self, launch, monitor, stall):
        self.launch, self.monitor, self.stall = launch, monitor, stall
        self.last = (monitor.count, time.monotonic())

    def check(self):
        if self.launch.poll() is not None:
            raise Stopped("sim.launch stopped with exit code %d" % self.launch.returncode)
        now = time.monotonic()
        if self.monitor.count != self.last[0]:
            self.last = (self.monitor.count, now)
        elif now - self.last[1] > self.stall:
            raise Stopped("no odometry for %.0f s of wall time (the simulator stopped?)" % self.stall)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--hours", type=float, default=1.0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--real-time-factor", type=float, default=0.0)
    parser.add_argument("--airframe", help="the airframe file (default: sim.launch's)")
    parser.add_argument("--stall", type=float, default=45.0,
                        help="wall seconds without odometry after which the run is given up (default 45)")
    args = parser.parse_args()

    procs = [processes.start_roscore()]
    try:
        launch_args = ["lockstep:=true", "rviz:=false", "visualizer:=false",
                       "real_time_factor:=%g" % args.real_time_factor, "output:=log"]
        if args.airframe:
            launch_args.append("airframe:=" + args.airframe)
        procs.append(processes.start(["roslaunch", "quadrotor_sim", "sim.launch"] + launch_args))
        rospy.init_node("long_run", disable_signals=True)
        monitor = Monitor()
        watchdog = Watchdog(procs[-1], monitor, args.stall)
        return fly(args, monitor, watchdog)
    except Stopped as e:
        print("long run: FAILED (%s)" % e)
        return 1
    finally:
        for p in reversed(procs):
            processes.stop(p, 15.0)


def fly(args, monitor, watchdog):
    """The flight and its report; the exit code."""
    pose = rospy.Publisher("command/pose", PoseStamped, queue_size=10, latch=True)
    while monitor.count == 0:
        watchdog.check()
        time.sleep(0.1)
    time.sleep(5.0)
    rss0 = {n: rss_kib(n + "_node") for n in ("simulator", "controller")}
    rng = random.Random(args.seed)
    end = args.hours * 3600.0
    next_waypoint = 10.0
    wall0, sim0 = time.monotonic(), monitor.t
    while monitor.t < end:
        if monitor.t >= next_waypoint:
            msg = PoseStamped()
            msg.header.frame_id = "world"
            msg.pose.position.x, msg.pose.position.y = rng.uniform(-5, 5), rng.uniform(-5, 5)
            msg.pose.position.z = rng.uniform(0.5, 4.0)
            yaw = rng.uniform(-math.pi, math.pi)
            msg.pose.orientation.z, msg.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            pose.publish(msg)
            next_waypoint += 10.0
        watchdog.check()
        time.sleep(0.01)
    wall = time.monotonic() - wall0
    rss1 = {n: rss_kib(n + "_node") for n in ("simulator", "controller")}
    with monitor.lock:
        common = max(monitor.periods, key=monitor.periods.get)
        share = monitor.periods[common] / float(sum(monitor.periods.values()))
        print("long run: %.2f h of sim time, the last %.0f s of it in %.0f s of wall time (%.0f x real time), seed %d"
              % (monitor.t / 3600.0, monitor.t - sim0, wall, (monitor.t - sim0) / wall, args.seed))
        print("odometry messages %d, non-finite %d, worst |q| - 1 %.1e" % (monitor.count, monitor.nan,
                                                                          monitor.worst_norm))
        print("odometry period %.3f s in %.2f %% of the gaps received" % (common, 100.0 * share))
        for n in ("simulator", "controller"):
            print("%s resident memory: %d KiB -> %d KiB (%+.1f %%)" % (
                n, rss0[n], rss1[n], 100.0 * (rss1[n] - rss0[n]) / max(1, rss0[n])))
        ok = monitor.nan == 0 and monitor.worst_norm < 1e-9 and all(
            rss1[n] <= 1.05 * rss0[n] for n in rss0)
        print("long run: %s" % ("OK" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
