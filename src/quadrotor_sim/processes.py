"""Starting and stopping the ROS processes a test, a benchmark or a script
runs: each in its own process group, stopped with Ctrl-C (SIGINT) as a user
would, and killed only if it does not stop."""
import os
import signal
import socket
import subprocess
import time


def start(args, **popen):
    """Popen in a new process group, quiet unless stdout/stderr are given."""
    popen.setdefault("stdout", subprocess.DEVNULL)
    popen.setdefault("stderr", subprocess.DEVNULL)
    return subprocess.Popen(args, preexec_fn=os.setsid, **popen)


def program(name):
    """The path of one of the package's programs (devel or install space)."""
    out = subprocess.run(["catkin_find", "--first-only", "--libexec", "quadrotor_sim", name],
                         stdout=subprocess.PIPE, universal_newlines=True, check=True)
    return out.stdout.strip()


def start_roscore(timeout=30.0):
    """roscore on a free port, for runs that must not meet another master.
    Points ROS_MASTER_URI of this process (and what it starts) at it and
    returns the process once the master answers."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    os.environ["ROS_MASTER_URI"] = "http://localhost:%d" % port
    core = start(["roscore", "-p", str(port)])
    deadline = time.monotonic() + timeout
    while subprocess.run(["rosparam", "list"], capture_output=True).returncode != 0:
        if core.poll() is not None or time.monotonic() > deadline:
            stop(core)
            raise RuntimeError("roscore did not start on port %d" % port)
        time.sleep(0.2)
    return core


def kill(proc):
    """SIGKILL the whole group: a crash, not a shutdown."""
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()


def stop(proc, timeout=10.0):
    """SIGINT the group, wait, SIGKILL if it does not stop. Returns the exit code."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            kill(proc)
    return proc.returncode
