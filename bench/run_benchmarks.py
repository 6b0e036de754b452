#!/usr/bin/env python3
"""Runs the benchmarks and prints each figure on its own line, `name value`.

    bench/run_benchmarks.py [--quick] [--only PARTS] [--csv DRONES.csv] [--plot DRONES.png]

PARTS, comma-separated (default: all): core, world, python, envs, transport,
closed_loop, latency, drones, threads, shards; `--only world` runs the
forest's figures alone (ray casting, the depth camera, drones with depth).

Needs the workspace built and sourced (bench/run_benchmarks.sh does both).
Starts its own roscore on a free port and stops everything it started.

  core_rk4_steps_per_second       quadrotor_sim_bench, the default airframe's frozen drag-free copy
                                  (test/config/airframes), dt 1 ms, sensors off
  core_aero_rk4_steps_per_second  the same with every aerodynamic term on (hummingbird_x_aero),
                                  alternating with the default airframe in the same run
  core_aero_speed_ratio           the aero figure over the first
  core_raycast_rays_per_second    (world) quadrotor_sim_bench --raycast: rays one thread casts a second
  core_raycast_rays_per_cpu_second  in config/worlds/forest.yaml (with the ground), random directions,
                                  30 m of range, batches of 1,024; per wall and per CPU second
  core_raycast_rays_per_cpu_second_widest_isa  the same rays through a scene on Embree's widest
                                  kernels for the CPU (SceneOptions::max_isa ""), passes alternating
  core_raycast_isa_ratio          the default (AVX2 at most) per CPU second over the widest
  depth_640x480_frames_per_second_one_core  (world) quadrotor_sim_world_bench depth: frames a second
  depth_640x480_frames_per_cpu_second_one_core  of a 640x480 depth camera (horizontal_fov 1.5 rad,
                                  0.1 to 10 m, noise on) of a drone hovering inside the forest, the
                                  World on one thread sampling it every step; per wall and CPU second
  drones_with_depth_rtf_100       (world) quadrotor_sim_world_bench drones: real-time factor (sim s
                                  per wall s) of 100 hummingbird_x hovering 1.5 m up spread over the
                                  forest, each with a 64x48 depth camera at 30 Hz (its other sensors
                                  off), 1 kHz physics, the core World on as many threads as cores
                                  (best of three runs of 5 s of sim time)
  drones_with_depth_cpu_seconds_per_sim_second_100  the CPU seconds of that run's process per sim
                                  second (what other processes' load does not change; it counts the
                                  threads' spinning while they wait for each other)
  drones_realtime_with_depth      the largest count of those found at a factor of 1 or more (best
                                  of two runs): from 100 f, down a tenth at a time
  transport_round_trip_us         a bare RotorSpeeds -> Odometry ping-pong between two processes
  closed_loop_transport_limit     the lockstep loop's ceiling that round trip sets: one
                                  round trip per 4 ms control period
  closed_loop_rtf_nodes           simulator and controller processes, lockstep, unpaced,
                                  1 kHz physics, 250 Hz control, 60 s of hover and a step
  closed_loop_rtf_nodelets        the same as nodelets in one manager
  command_to_odom_latency_us_p50  wall time from a command to the odometry that reflects
  command_to_odom_latency_us_p99  it (lockstep, so the next odometry does), sensors off
  command_to_odom_latency_nodelets_us_p50  the same with the probe as a nodelet in the
  command_to_odom_latency_nodelets_us_p99  simulator's manager, served in its thread
  command_to_odom_latency_nodelets_p99_over_p50  their ratio
  drones_realtime                 drones one simulator process steps at 1 kHz in real time,
                                  publishing odometry and TF for each at 50 Hz, on as many
                                  threads as cores (~threads), sensors off
  drones_realtime_one_thread      the same on one thread (~threads 1), in the same run
  drones_realtime_thread_speedup  their ratio (the paced search only with --only drones; the whole
                                  run prints drones_realtime_estimate*, the unpaced estimate, instead)
  drones_unpaced_rtf_1600         real-time factor of 1,600 such drones unpaced, on as many threads
  drones_unpaced_rtf_1600_one_thread  as cores and on one, two pairs in turns (medians), with
  drones_unpaced_thread_speedup   the median of the pairs' ratios (--only threads: minutes, where
                                  the paced search of drones_realtime takes half an hour)
  python_batch_vehicle_steps_per_second_m1     bench/python_batch_bench.py: vehicle-steps per
  python_batch_vehicle_steps_per_second_m1000  second from Python (quadrotor_sim.core), 1 and
                                               1,000 vehicles, commands and states as numpy arrays
  core_batch_vehicle_steps_per_second_m1000    the same 1,000 flights stepped by the C++ World
                                               (quadrotor_sim_batch_bench), in the same run
  python_batch_share_of_core_m1000             the Python figure at 1,000 over the C++ one
  vector_env_steps_per_second_m4096  bench/vector_env_bench.py: quadrotor_sim.envs.VectorEnv's
  vector_env_steps_per_second_m1     environment steps per second (a controller update and ten
  vector_env_python_share_m4096      1 kHz physics steps each, rate actions at 100 Hz, every core)
  vector_env_python_share_m1         at 4,096 vehicles and at one; the share outside apply and the physics
  swarm_rtf_shards_1              real-time factor of a swarm of 400 drones in one shard (one
                                  simulator process, ~threads 1), the shard barrier on, unpaced,
                                  1 kHz physics, odometry and TF at 50 Hz, sensors off
  swarm_rtf_shards_2              the same swarm in two shards (two processes, one thread each),
                                  measured in turns with the first in the same run (medians)
  swarm_shard_speedup             their ratio
  swarm_shard_cpu_speedup         one shard's CPU seconds per sim second over the busier of two's:
                                  the speedup a core per shard gives, whatever else the machine runs
  shard_barrier_overhead_us       the wall time a window costs more in two shards than in one,
                                  for a swarm of two (one drone a shard): the barrier's exchange
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import time

import rospy
from nodelet.srv import NodeletLoad

from quadrotor_sim import processes
from quadrotor_sim.msg import SimulatorStatus

PROCS = []
# What --only selects from, in the order they run.
PARTS = ("core", "world", "python", "envs", "transport", "closed_loop", "latency", "drones", "threads", "shards")


def start(args, **kw):
    p = processes.start(args, **kw)
    PROCS.append(p)
    return p


def stop(p):
    processes.stop(p, 15.0)
    if p in PROCS:
        PROCS.remove(p)


def figure(name, value, fmt="%.0f"):
    print(("%s " + fmt) % (name, value))
    sys.stdout.flush()


def output_of(args, timeout=600):
    return subprocess.run(args, check=True, capture_output=True, text=True, timeout=timeout).stdout


def value(text, key):
    for line in text.splitlines():
        if line.startswith(key + " "):
            return float(line.split()[1])
    raise RuntimeError("no '%s' in: %s" % (key, text))


def clean_params():
    """Forget the parameters of the previous run's nodes."""
    for ns in ("/simulator", "/controller", "/visualizer", "/manager", "/latency_probe", "/swarm", "/swarm_shard0",
               "/swarm_shard1"):
        subprocess.run(["rosparam", "delete", ns], capture_output=True)
    subprocess.run(["rosparam", "set", "/use_sim_time", "true"], check=True)


def closed_loop(launch, seconds):
    clean_params()
    p = start(["roslaunch", "quadrotor_sim", launch, "lockstep:=true", "real_time_factor:=0",
               "output:=log"] + (["rviz:=false", "visualizer:=false"] if launch == "sim.launch" else []))
    try:
        # The probe reads only the status messages' sim time, against the
        # wall clock: started without sim time it does not subscribe to
        # /clock, which would be one more receiver of thousands of messages a
        # second. The nodes read /use_sim_time when they started.
        wait_for_topic("/status")
        subprocess.run(["rosparam", "set", "/use_sim_time", "false"], check=True)
        return value(output_of(["rosrun", "quadrotor_sim", "closed_loop_probe", "rtf", str(seconds)]),
                     "sim_seconds_per_wall_second")
    finally:
        stop(p)


def round_trip_us():
    pong = start(["rosrun", "quadrotor_sim", "transport_pingpong", "pong"])
    try:
        return value(output_of(["rosrun", "quadrotor_sim", "transport_pingpong", "ping", "5000"]),
                     "round_trip_us_p50")
    finally:
        stop(pong)


def median(values):
    v = sorted(values)
    return v[len(v) // 2]


def wait_for_topic(topic, timeout=60.0):
    deadline = time.monotonic() + timeout
    while topic not in subprocess.run(["rostopic", "list"], capture_output=True, text=True).stdout.split():
        if time.monotonic() > deadline:
            raise RuntimeError("no %s after %.0f s" % (topic, timeout))
        time.sleep(0.2)
    time.sleep(1.0)


def latency(periods):
    clean_params()
    p = start(["rosrun", "quadrotor_sim", "simulator_node", "__name:=simulator", "_lockstep:=true",
               "_real_time_factor:=0", "_odom_rate:=250", "_start_at_hover:=true", "_initial_position:=[0,0,1]",
               "_sensors:=false"])
    try:
        wait_for_topic("/status")
        subprocess.run(["rosparam", "set", "/use_sim_time", "false"], check=True)
        out = output_of(["rosrun", "quadrotor_sim", "closed_loop_probe", "latency", str(periods)])
        return value(out, "latency_us_p50"), value(out, "latency_us_p99")
    finally:
        stop(p)


def latency_nodelets(periods):
    """The same probe as a nodelet in the simulator's manager, its callbacks
    served in the simulator's thread (~shared_queue, as sim_nodelets.launch
    serves the controller's). Both are loaded through the manager's
    load_nodelet service, so that nothing but the manager runs: a `nodelet
    load` process, which roslaunch keeps for each nodelet, is a ROS node on
    sim time like any other, and so one more subscriber to the 1,000 /clock
    ticks a wall second (docs/benchmarks.md)."""
    clean_params()
    out = os.path.join(tempfile.mkdtemp(), "latency.txt")
    manager = start(["rosrun", "nodelet", "nodelet", "manager", "__name:=manager"])
    try:
        rospy.wait_for_service("/manager/load_nodelet", 60.0)
        load = rospy.ServiceProxy("/manager/load_nodelet", NodeletLoad)
        rospy.set_param("/simulator", {
            "lockstep": True, "publish_clock": True, "real_time_factor": 0.0, "odom_rate": 250.0,
            "start_at_hover": True, "initial_position": [0.0, 0.0, 1.0], "shared_queue": True,
            # the periods that sample GPS, magnetometer and barometer are the
            # slow tail with sensors on (docs/benchmarks.md)
            "sensors": False})
        if not load("/simulator", "quadrotor_sim/Simulator", [], [], [], "").success:
            raise RuntimeError("the manager did not load the simulator")
        wait_for_topic("/status")
        rospy.set_param("/latency_probe", {"periods": periods, "output": out, "shared_queue": True})
        if not load("/latency_probe", "quadrotor_sim/LatencyProbe", [], [], [], "").success:
            raise RuntimeError("the manager did not load the latency probe")
        deadline = time.monotonic() + 300.0
        while not os.path.exists(out) or "latency_us_max" not in open(out).read():
            if time.monotonic() > deadline or manager.poll() is not None:
                raise RuntimeError("the latency probe nodelet wrote no figures")
            time.sleep(0.2)
        text = open(out).read()
        return value(text, "latency_us_p50"), value(text, "latency_us_p99")
    finally:
        stop(manager)


# How long a swarm's first status is waited for, at most (s). Its process
# advertises every drone's topics and services first, and that start-up
# grows much faster than the drone count: on the build machine 14 s for
# 1,000, 33 s for 2,000 and 410 s for 6,840 (an allowance of 60 + n / 20 s,
# 402 s there, counted that swarm as not keeping up). One cause: ROS 1's
# master checks each new registration against a list of the node's others
# (rosmaster/registrations.py, NodeRef.add). So it is waited for as long as
# its process lives, up to this.
START_UP_CAP = 1800.0


def status_rtf(n, settle, paced=False, alive=lambda: True, receive=None, clock=time.monotonic):
    """The real-time factor in /uav1/status once it settles (paced: the
    worst of the last three windows; unpaced: their median). The simulator
    measures it over windows of at least 1 s of wall time and repeats a
    window's value in every status until the next one ends: each window
    counts once, and the first, which holds the start-up, not at all (at 800
    drones it read 1.0 where the next ones read 6.6). The first status is
    awaited while alive() holds, up to START_UP_CAP; receive(timeout) gives
    the next status or raises rospy.ROSException."""
    if receive is None:
        def receive(timeout):
            return rospy.wait_for_message("/uav1/status", SimulatorStatus, timeout=timeout)
    windows = []
    start = clock()
    deadline = None  # from the first status on, a window takes a few wall seconds at most
    while len(windows) < settle + 1:
        now = clock()
        if deadline is None:
            if not alive() or now - start >= START_UP_CAP:
                break
            timeout = min(30.0, START_UP_CAP - (now - start))
        else:
            if now > deadline:
                break
            timeout = deadline - now
        try:
            s = receive(timeout)
        except rospy.ROSInterruptException:
            break  # rospy is shutting down: no status will come
        except rospy.ROSException:
            if deadline is None:
                continue  # still starting, if it lives
            break
        if deadline is None:
            deadline = clock() + 60.0 + 5.0 * settle
        if s.real_time_factor > 0.0 and (not windows or s.real_time_factor != windows[-1]):
            windows.append(s.real_time_factor)
    samples = windows[1:]
    if not samples:
        raise RuntimeError("no status from a swarm of %d" % n)
    last = sorted(samples[-3:])
    return last[0] if paced else last[len(last) // 2]


def cpu_seconds(pid):
    """User and system CPU time of a process so far (rosrun execs the node)."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / float(os.sysconf("SC_CLK_TCK"))


def shard_rtf(n, shards, settle=6):
    """Measured real-time factor of a swarm of n in `shards` simulator
    processes, one thread each, and the CPU seconds the busiest of them
    spends per second of sim time (what it would take on a core of its own,
    whatever else the machine runs)."""
    clean_params()
    procs = [start(["rosrun", "quadrotor_sim", "simulator_node", "__name:=swarm_shard%d" % s,
                    "_swarm_count:=%d" % n, "_shard_count:=%d" % shards, "_shard_index:=%d" % s,
                    "_real_time_factor:=0", "_odom_rate:=50", "_sensors:=false", "_status_rate:=1",
                    "_start_at_hover:=true", "_command_timeout:=1000", "_threads:=1"]) for s in range(shards)]
    try:
        rtf = status_rtf(n, settle, alive=lambda: all(p.poll() is None for p in procs))
        marks = []
        for _ in range(2):
            s = rospy.wait_for_message("/uav1/status", SimulatorStatus, timeout=60.0)
            marks.append((s.sim_time, [cpu_seconds(p.pid) for p in procs]))
            if not marks[1:]:
                time.sleep(3.0)
        (t0, c0), (t1, c1) = marks
        return rtf, max(b - a for a, b in zip(c0, c1)) / (t1 - t0)
    finally:
        for p in procs:
            stop(p)


def shards(args):
    """The swarm in one shard and in two, in turns; the barrier's cost per window."""
    n, odom_rate = 400, 50.0
    ones, twos = [], []
    for _ in range(1 if args.quick else 2):
        ones.append(shard_rtf(n, 1))
        twos.append(shard_rtf(n, 2))
        print("# %d drones: one shard %.2f (%.3f CPU s per sim s), two shards %.2f (%.3f for the busier)"
              % (n, ones[-1][0], ones[-1][1], twos[-1][0], twos[-1][1]), file=sys.stderr)
    figure("swarm_rtf_shards_1", median([r for r, _ in ones]), "%.2f")
    figure("swarm_rtf_shards_2", median([r for r, _ in twos]), "%.2f")
    figure("swarm_shard_speedup", median([b[0] / a[0] for a, b in zip(ones, twos)]), "%.2f")
    # Free of the machine's other load: one shard's CPU time per sim second
    # over that of the busier of two, the speedup with a core each.
    figure("swarm_shard_cpu_speedup", median([a[1] / b[1] for a, b in zip(ones, twos)]), "%.2f")
    # A window is 1 / odom_rate s of sim time; at factor f it takes
    # 1 / (f odom_rate) s of wall time.
    small_one, small_two = shard_rtf(2, 1)[0], shard_rtf(2, 2)[0]
    print("# 2 drones: one shard %.1f, two shards %.1f" % (small_one, small_two), file=sys.stderr)
    figure("shard_barrier_overhead_us", 1e6 * (1.0 / small_two - 1.0 / small_one) / odom_rate)


def swarm_rtf(n, paced, settle, threads):
    """Measured real-time factor of one simulator stepping n drones on `threads` threads."""
    clean_params()
    p = start(["rosrun", "quadrotor_sim", "simulator_node", "__name:=swarm", "_swarm_count:=%d" % n,
               "_real_time_factor:=%s" % ("1.0" if paced else "0"), "_odom_rate:=50", "_sensors:=false",
               "_status_rate:=1", "_start_at_hover:=true", "_threads:=%d" % threads,
               # Its own sim time: without /use_sim_time (this master has none) and
               # without ~publish_clock the simulator runs on wall time, paced at
               # real time whatever ~real_time_factor says, so "unpaced" read 1.0.
               "_publish_clock:=true",
               # /clock at the odometry's 50 Hz, as swarm.launch's shards have it: each
               # message published wakes roscpp's poll thread, which then walks every
               # publication of the process (1,000 a second took a fifth of a core
               # with 1,600 drones)
               "_clock_rate:=50"])
    try:
        return status_rtf(n, settle, paced, alive=lambda: p.poll() is None)
    finally:
        stop(p)


def threads_unpaced(n=1600, turns=2):
    """The same swarm unpaced on every core and on one thread, in turns."""
    cores = os.cpu_count() or 1
    pairs = []
    for _ in range(turns):
        pairs.append((swarm_rtf(n, paced=False, settle=6, threads=cores),
                      swarm_rtf(n, paced=False, settle=6, threads=1)))
        print("# %d drones unpaced: %d threads %.2f, one thread %.2f" % (n, cores, pairs[-1][0], pairs[-1][1]),
              file=sys.stderr)
    figure("drones_unpaced_rtf_%d" % n, median([a for a, _ in pairs]), "%.2f")
    figure("drones_unpaced_rtf_%d_one_thread" % n, median([b for _, b in pairs]), "%.2f")
    figure("drones_unpaced_thread_speedup", median([a / b for a, b in pairs]), "%.2f")


def realtime_estimate(points):
    """Drones one process would hold at real time, from unpaced (count,
    factor) points. Where one count runs at real time or faster and the next
    slower, the count between them where the factor is 1, the factor taken
    as a power of the count between the two (log-log). Otherwise from the
    largest count at real time or faster, N drones at factor f ~ N f drones
    at 1 (a drone costs more the more there are, so a small count
    overestimates: 400 at 16.75 would say 6,700 where 4,800 ran at 1.10);
    without such a count, from the first point."""
    pairs = [(a, b) for a, b in zip(points, points[1:]) if a[1] >= 1.0 > b[1]]
    if pairs:
        (n1, f1), (n2, f2) = pairs[-1]
        share = math.log(f1) / (math.log(f1) - math.log(f2))  # of the way from n1 to n2, in log n
        return int(math.exp(math.log(n1) + share * (math.log(n2) - math.log(n1))) // 10 * 10)
    above = [(n, f) for n, f in points if f >= 1.0]
    n, f = max(above) if above else points[0]
    return int(n * f // 10 * 10)


def paced_search(estimate, held_at, probes=4):
    """The count that holds real time when paced, from the estimate down a
    tenth a probe, at most `probes` probes (each a launch of the swarm: the
    search's cost); held_at(n) gives a paced run's factor. The last count
    tried if none held (reported as such on stderr)."""
    n = estimate
    for _ in range(probes):
        if n <= 10:
            break
        held = held_at(n)
        print("# %d drones paced: real-time factor %.3f" % (n, held), file=sys.stderr)
        if held >= 0.98:
            return n
        n = int(n * 0.9 // 10 * 10)
    print("# no paced count held real time in %d probes; %d is the last tried" % (probes, n), file=sys.stderr)
    return n


def paced_rtf(n, threads, swarm=None):
    """The real-time factor of n drones paced at real time; 0 for a swarm
    that never reported a whole window (it did not keep up)."""
    try:
        return (swarm or swarm_rtf)(n, paced=True, settle=5, threads=threads)
    except RuntimeError as e:
        print("# %d drones paced: %s" % (n, e), file=sys.stderr)
        return 0.0


# The unpaced counts of the drones search: the plotted curve's (--csv,
# --plot), and a coarser ladder otherwise, each a launch of the swarm (tens
# of seconds at thousands of drones: the whole benchmark run's budget).
CURVE_COUNTS = [100, 200, 400, 800, 1200, 1600, 2400, 3200, 4800]
LADDER_COUNTS = [400, 1600, 3200, 4800]


def drones(args, threads, record, paced=True):
    """Drones one process holds at real time on `threads` threads: unpaced
    counts up to the first below real time, the estimate between the two
    around it and, if `paced`, the paced search from there."""
    counts = CURVE_COUNTS if record and (args.csv or args.plot) else LADDER_COUNTS
    points = []
    for n in counts:
        rtf = swarm_rtf(n, paced=False, settle=4 if args.quick else 6, threads=threads)
        points.append((n, rtf))
        print("# %d drones unpaced: real-time factor %.2f" % (n, rtf), file=sys.stderr)
        if rtf < 1.0:
            break
    n = realtime_estimate(points)
    if paced:
        # Check it paced at real time, stepping down 10 % until it holds.
        n = paced_search(n, lambda count: paced_rtf(count, threads))
    if args.csv and record:
        with open(args.csv, "w") as f:
            f.write("drones,real_time_factor\n")
            for count, rtf in points:
                f.write("%d,%.3f\n" % (count, rtf))
    if args.plot and record:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.loglog([c for c, _ in points], [r for _, r in points], "o-", label="one simulator process, unpaced")
        ax.axhline(1.0, color="grey", linestyle="--", label="real time")
        ax.axvline(n, color="green", linestyle=":", label="drones_realtime = %d" % n)
        ax.set_xlabel("drones (1 kHz physics, odometry and TF at 50 Hz each)")
        ax.set_ylabel("real-time factor")
        ax.grid(True, which="both")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot, dpi=100)
    return n


def world(args):
    """The forest: rays on one thread, a 640 x 480 depth camera on one
    thread, and drones with 64 x 48 depth cameras on every core."""
    share = output_of(["rospack", "find", "quadrotor_sim"]).strip()
    forest = os.path.join(share, "config", "worlds", "forest.yaml")
    airframe = os.path.join(share, "config", "airframes", "hummingbird_x.yaml")
    out = output_of(["rosrun", "quadrotor_sim", "quadrotor_sim_bench", "--raycast", forest,
                     "300000" if args.quick else "1000000"])
    figure("core_raycast_rays_per_second", value(out, "raycast_rays_per_second"))
    figure("core_raycast_rays_per_cpu_second", value(out, "raycast_rays_per_cpu_second"))
    widest = value(out, "raycast_rays_per_cpu_second_widest_isa")
    figure("core_raycast_rays_per_cpu_second_widest_isa", widest)
    figure("core_raycast_isa_ratio", value(out, "raycast_rays_per_cpu_second") / widest, "%.3f")
    out = output_of(["rosrun", "quadrotor_sim", "quadrotor_sim_world_bench", "depth", forest, airframe,
                     "30" if args.quick else "60"])
    figure("depth_640x480_frames_per_second_one_core", value(out, "depth_frames_per_second"), "%.1f")
    figure("depth_640x480_frames_per_cpu_second_one_core", value(out, "depth_frames_per_cpu_second"), "%.1f")
    seconds = "3" if args.quick else "5"

    def run(n, repeats):
        """The best real-time factor of `repeats` runs of n drones (other
        processes on the machine only ever slow a run down), and the CPU
        seconds per sim second of that run."""
        best = (0.0, 0.0)
        for _ in range(repeats):
            out = output_of(["rosrun", "quadrotor_sim", "quadrotor_sim_world_bench", "drones", forest, airframe,
                             str(n), seconds])
            f, cpu = value(out, "drones_with_depth_rtf"), value(out, "drones_with_depth_cpu_seconds_per_sim_second")
            print("# %d drones with depth: real-time factor %.3f, %.3f CPU s per sim s" % (n, f, cpu), file=sys.stderr)
            best = max(best, (f, cpu))
        return best

    at_100, cpu_100 = run(100, 3)
    figure("drones_with_depth_rtf_100", at_100, "%.2f")
    figure("drones_with_depth_cpu_seconds_per_sim_second_100", cpu_100, "%.2f")
    figure("drones_realtime_with_depth", realtime_with_depth(at_100, lambda n: run(n, 2)[0]))


def realtime_with_depth(at_100, rtf_of):
    """Drones with depth that keep up, from 100 at factor at_100: 100 f at
    1 (a frame's rays cost the same whatever the count), then a tenth fewer
    at a time until rtf_of(n) is 1 or more; 0 if none above 10 does."""
    n = int(100 * at_100 // 10 * 10)
    while n > 10:
        if rtf_of(n) >= 1.0:
            return n
        n = int(n * 0.9 // 10 * 10)
    return 0


def parts(only):
    """The parts --only names (all of them for None), in PARTS' order;
    ValueError naming any other."""
    names = only.split(",") if only else list(PARTS)
    unknown = sorted(set(names) - set(PARTS))
    if unknown:
        raise ValueError("--only: no part %s (the parts: %s)" % (", ".join(unknown), ", ".join(PARTS)))
    return [p for p in PARTS if p in names]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="shorter runs")
    parser.add_argument("--csv", help="write the drones / real-time factor points here")
    parser.add_argument("--plot", help="plot real-time factor against drone count here")
    parser.add_argument("--only",
                        help="comma-separated: " + ",".join(PARTS))
    args = parser.parse_args()
    try:
        only = parts(args.only)
    except ValueError as e:
        parser.error(str(e))

    core = processes.start_roscore()
    try:
        rospy.init_node("run_benchmarks", anonymous=True, disable_signals=True)

        if "core" in only:
            share = output_of(["rospack", "find", "quadrotor_sim"]).strip()
            airframes = os.path.join(share, "config", "airframes")
            # The drag-free copy kept with the tests: its figures stay
            # comparable whatever config/airframes becomes.
            out = output_of(["rosrun", "quadrotor_sim", "quadrotor_sim_bench",
                             os.path.join(share, "test", "config", "airframes", "hummingbird_x_drag_free.yaml"),
                             "2000000" if args.quick else "5000000",
                             os.path.join(airframes, "hummingbird_x_aero.yaml")])
            figure("core_rk4_steps_per_second", value(out, "rk4_steps_per_second"))
            figure("core_aero_rk4_steps_per_second", value(out, "aero_rk4_steps_per_second"))
            figure("core_aero_speed_ratio", value(out, "aero_speed_ratio"), "%.2f")

        if "world" in only:
            world(args)

        if "python" in only:
            bench = os.path.join(os.path.dirname(os.path.abspath(__file__)), "python_batch_bench.py")
            out = output_of([sys.executable, bench] + (["--quick"] if args.quick else []))
            for name in ("python_batch_vehicle_steps_per_second_m1", "python_batch_vehicle_steps_per_second_m1000",
                         "core_batch_vehicle_steps_per_second_m1000"):
                figure(name, value(out, name))
            figure("python_batch_share_of_core_m1000", value(out, "python_batch_share_of_core_m1000"), "%.2f")

        if "envs" in only:
            bench = os.path.join(os.path.dirname(os.path.abspath(__file__)), "vector_env_bench.py")
            out = output_of([sys.executable, bench] + (["--quick"] if args.quick else []))
            for m in (4096, 1):
                figure("vector_env_steps_per_second_m%d" % m, value(out, "vector_env_steps_per_second_m%d" % m))
                figure("vector_env_steps_per_cpu_second_m%d" % m, value(out, "vector_env_steps_per_cpu_second_m%d" % m))
                figure("vector_env_python_share_m%d" % m, value(out, "vector_env_python_share_m%d" % m), "%.3f")

        if "transport" in only or "closed_loop" in only:
            # The machine's speed drifts: measure the limit and the loop in
            # pairs, one right after the other, and report the medians.
            pairs = []
            for _ in range(1 if args.quick or "closed_loop" not in only else 3):
                limit = 4000.0 / round_trip_us()
                nodes = closed_loop("sim.launch", 20 if args.quick else 60) if "closed_loop" in only else 0.0
                pairs.append((limit, nodes))
                print("# limit %.1f, nodes %.1f" % (limit, nodes), file=sys.stderr)
            limit = median([p[0] for p in pairs])
            figure("transport_round_trip_us", 4000.0 / limit)
            figure("closed_loop_transport_limit", limit, "%.1f")
            if "closed_loop" in only:
                figure("closed_loop_rtf_nodes", median([p[1] for p in pairs]), "%.1f")
                figure("closed_loop_rtf_nodes_share_of_limit", median([p[1] / p[0] for p in pairs]), "%.2f")
                figure("closed_loop_rtf_nodelets", closed_loop("sim_nodelets.launch", 20 if args.quick else 60), "%.1f")

        if "latency" in only:
            p50, p99 = latency(2000 if args.quick else 5000)
            figure("command_to_odom_latency_us_p50", p50)
            figure("command_to_odom_latency_us_p99", p99)
            p50, p99 = latency_nodelets(2000 if args.quick else 5000)
            figure("command_to_odom_latency_nodelets_us_p50", p50, "%.1f")
            figure("command_to_odom_latency_nodelets_us_p99", p99, "%.1f")
            figure("command_to_odom_latency_nodelets_p99_over_p50", p99 / p50, "%.2f")

        if "drones" in only:
            # Side by side in one run: every core, then one thread. The paced
            # search launches swarms of thousands, each minutes of start-up
            # (their topics' registrations): only when asked for by name; the
            # whole run reports the unpaced estimate.
            paced = bool(args.only)  # drones named in --only (the whole run names none)
            cores = os.cpu_count() or 1
            all_cores = drones(args, cores, True, paced)
            one = drones(args, 1, False, paced)
            name = "drones_realtime" if paced else "drones_realtime_estimate"
            figure(name, all_cores)
            figure(name + "_one_thread", one)
            figure(name + "_thread_speedup", all_cores / float(one), "%.2f")

        if "threads" in only:
            threads_unpaced(turns=1 if args.quick else 2)

        if "shards" in only:
            shards(args)
    finally:
        for p in list(PROCS):
            stop(p)
        processes.stop(core)


if __name__ == "__main__":
    main()
