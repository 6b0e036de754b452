"""Starting and stopping the ROS processes a test, a benchmark or a script
runs: each in its own process group, stopped with Ctrl-C (SIGINT) as a user
would, and killed only if it does not stop."""
import os
import signal
import subprocess


def start(args, **popen):
    """Popen in a new process group, quiet unless stdout/stderr are given."""
    popen.setdefault("stdout", subprocess.DEVNULL)
    popen.setdefault("stderr", subprocess.DEVNULL)
    return subprocess.Popen(args, preexec_fn=os.setsid, **popen)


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
