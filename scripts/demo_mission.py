#!/usr/bin/env python3
"""demo_mission: flies the drone through a short mission with the
controller's topics and services, then exits with a one-line summary.

Missions (~mission):
  square  take off, a 2 m square at 1.5 m facing the way it flies (yaw
          0, 90, 180, -90 deg), back, land.
  step    take off, hold, a step to (2, 1, 3) with yaw 90 deg, hold, land.
  path    take off, the square's corners as one path of waypoints
          (command/waypoints): the controller plans a minimum-snap
          trajectory through them and flies it (rviz shows the planned path
          and the moving reference), land.

It waits for each waypoint to be reached (5 cm, nearly still), so it works
at any real-time factor. The summary: sim time from take-off to touch-down,
and the largest tracking error, the distance of the drone from the straight
leg it was flying (path: from the reference moving along the planned path). ~csv writes the flight (the offline runner's columns plus
x_ref, y_ref, z_ref, yaw_ref) for plot_flight.py.

Started by roslaunch (demo.launch), it ends the launch when the mission is
done the way Ctrl-C does: it sends SIGINT to that roslaunch, which stops every
node and exits 0. Otherwise (rostest, rosrun) it simply exits. A mission that
fails exits non-zero, and demo.launch, where the node is required, ends with
roslaunch's "REQUIRED process [demo_mission] has died!".
"""
import math
import os
import signal
import sys
import threading
import time

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path
from std_srvs.srv import Trigger

from quadrotor_sim import flight_log
from quadrotor_sim.msg import RotorSpeeds

MISSIONS = {
    "square": [(0.0, 0.0, 1.5, 0.0), (2.0, 0.0, 1.5, 0.0), (2.0, 2.0, 1.5, 90.0),
               (0.0, 2.0, 1.5, 180.0), (0.0, 0.0, 1.5, -90.0), (0.0, 0.0, 1.5, 0.0)],
    "step": [(0.0, 0.0, 1.0, 0.0), (2.0, 1.0, 3.0, 90.0)],
}
# The square's corners; the yaw turns on the way (a path's waypoints may
# not repeat a place, so the last yaw is the one it ends with).
MISSIONS["path"] = MISSIONS["square"][1:5]
HOLD = {"square": 0.0, "step": 8.0, "path": 0.0}  # s of sim time at each waypoint


def as_pose(odom):
    """The odometry's pose as a setpoint, for rows before the first one."""
    p = PoseStamped()
    p.header, p.pose = odom.header, odom.pose.pose
    return p


def segment_distance(p, a, b):
    ab = [b[i] - a[i] for i in range(3)]
    ap = [p[i] - a[i] for i in range(3)]
    n2 = sum(c * c for c in ab)
    s = 0.0 if n2 == 0 else max(0.0, min(1.0, sum(ap[i] * ab[i] for i in range(3)) / n2))
    return math.sqrt(sum((ap[i] - s * ab[i]) ** 2 for i in range(3)))


class Mission(object):
    def __init__(self):
        self.mission = rospy.get_param("~mission", "square")
        if self.mission not in MISSIONS:
            raise SystemExit("demo_mission: ~mission must be one of %s" % ", ".join(sorted(MISSIONS)))
        self.wall_timeout = rospy.get_param("~wall_timeout", 600.0)
        self.lock = threading.Lock()
        self.odom = None
        self.rotors = None
        self.reference = None
        self.rows = []
        self.rows_by_stamp = flight_log.StampPairs()  # odometry and rotor speeds
        self.last_pair = None
        self.leg = None
        self.on_path = False  # the error is then the distance from the moving reference
        self.refs_by_stamp = flight_log.StampPairs()  # odometry positions and references
        self.worst = 0.0
        self.csv_path = rospy.get_param("~csv", "")
        self.pose_pub = rospy.Publisher("command/pose", PoseStamped, queue_size=10, latch=True)
        self.path_pub = rospy.Publisher("command/waypoints", Path, queue_size=10, latch=True)
        # No queue limit: rospy reads every message waiting on a connection at
        # once and keeps only the newest queue_size of them, which dropped a
        # stretch of the recorded flight when this node fell behind.
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=None)
        rospy.Subscriber("rotor_speeds", RotorSpeeds, self.on_rotors, queue_size=None)
        rospy.Subscriber("reference", PoseStamped, self.on_reference, queue_size=None)
        self.started = time.monotonic()

    def on_rotors(self, msg):
        with self.lock:
            self.rotors = list(msg.angular_velocities)
            self.record(self.rows_by_stamp.add(1, msg.header.stamp, self.rotors))

    def record(self, pair):
        """A row for each odometry and the rotor speeds of its stamp."""
        if pair is None:
            return
        _, odom, rotors = pair
        self.last_pair = (odom, rotors)
        if self.csv_path:
            self.rows.append(flight_log.row(odom, rotors, self.reference or as_pose(odom)))

    def on_reference(self, msg):
        with self.lock:
            self.reference = msg
            self.path_error(self.refs_by_stamp.add(1, msg.header.stamp, msg.pose.position))

    def path_error(self, pair):
        """On a path: the distance of the drone from the reference of the
        same stamp (the two topics may arrive in either order)."""
        if pair is not None and self.on_path:
            _, p, r = pair
            self.worst = max(self.worst, math.sqrt((p.x - r.x) ** 2 + (p.y - r.y) ** 2 + (p.z - r.z) ** 2))

    def on_odom(self, msg):
        with self.lock:
            self.odom = msg
            self.record(self.rows_by_stamp.add(0, msg.header.stamp, msg))
            p = msg.pose.pose.position
            if self.leg is not None:
                self.worst = max(self.worst, segment_distance((p.x, p.y, p.z), *self.leg))
            self.path_error(self.refs_by_stamp.add(0, msg.header.stamp, p))

    def wait(self, predicate, what):
        while not predicate():
            if rospy.is_shutdown():
                raise SystemExit(1)
            if time.monotonic() - self.started > self.wall_timeout:
                raise SystemExit("demo_mission: gave up waiting for %s after %.0f s (wall)" % (what, self.wall_timeout))
            time.sleep(0.002)

    def now(self):
        return self.odom.header.stamp.to_sec()

    def position(self):
        p = self.odom.pose.pose.position
        return (p.x, p.y, p.z)

    def settled_at(self, target, tolerance=0.05):
        o = self.odom
        p, v = o.pose.pose.position, o.twist.twist.linear
        d = math.sqrt((p.x - target[0]) ** 2 + (p.y - target[1]) ** 2 + (p.z - target[2]) ** 2)
        return d < tolerance and math.sqrt(v.x ** 2 + v.y ** 2 + v.z ** 2) < 0.1

    @staticmethod
    def pose(x, y, z, yaw_deg):
        msg = PoseStamped()
        msg.header.frame_id = "world"
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = x, y, z
        yaw = math.radians(yaw_deg)
        msg.pose.orientation.z, msg.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        return msg

    def fly_path(self, waypoints):
        """All waypoints in one nav_msgs/Path; waits until the last is reached."""
        msg = Path()
        msg.header.frame_id = "world"
        msg.poses = [self.pose(*wp) for wp in waypoints]
        self.wait(lambda: self.path_pub.get_num_connections() > 0, "the controller's waypoints")
        self.path_pub.publish(msg)
        end = waypoints[-1][:3]
        far = lambda: math.sqrt(sum((a - b) ** 2 for a, b in zip(self.position(), end))) > 0.5  # noqa: E731
        self.wait(far, "the path to begin")
        self.on_path = True
        self.wait(lambda: self.settled_at(end), "the end of the path")
        self.on_path = False

    def fly_to(self, x, y, z, yaw_deg):
        msg = self.pose(x, y, z, yaw_deg)
        with self.lock:
            self.leg = (self.position(), (x, y, z))
        self.pose_pub.publish(msg)
        self.wait(lambda: self.settled_at((x, y, z)), "waypoint (%.1f, %.1f, %.1f)" % (x, y, z))

    def hold(self, seconds):
        t0 = self.now()
        self.wait(lambda: self.now() >= t0 + seconds, "the hold")

    def run(self):
        self.wait(lambda: self.odom is not None, "odometry")
        self.wait(lambda: self.pose_pub.get_num_connections() > 0, "the controller")
        t_start = self.now()
        rospy.loginfo("demo_mission: %s: waiting for the take-off", self.mission)
        self.wait(lambda: self.now() > t_start + 0.5 and self.settled_at((self.position()[0], self.position()[1], 1.0), 0.05),
                  "the take-off")
        if self.mission == "path":
            self.fly_path(MISSIONS["path"])
        else:
            for wp in MISSIONS[self.mission]:
                self.fly_to(*wp)
                self.hold(HOLD[self.mission])
        with self.lock:
            self.leg = None
        rospy.wait_for_service("land", 30.0)
        res = rospy.ServiceProxy("land", Trigger)()
        if not res.success:
            raise SystemExit("demo_mission: land refused: " + res.message)
        self.wait(lambda: self.last_pair is not None and max(self.last_pair[1]) < 1.0 and
                  self.last_pair[0].twist.twist.linear.z == 0.0, "the landing")
        flight_time = self.now() - t_start
        if self.csv_path:
            self.write_csv()
        line = "demo finished: %s, flight time %.1f s (sim), largest tracking error %.3f m, wall time %.1f s" % (
            self.mission, flight_time, self.worst, time.monotonic() - self.started)
        # Printed once, without a log prefix (a rospy.loginfo of it as well
        # printed it twice on the screen of a node with output="screen").
        print(line)
        sys.stdout.flush()

    def write_csv(self):
        columns = flight_log.header(len(self.rotors), True)
        with self.lock:
            rows = sorted((r for r in self.rows if len(r) == len(columns)), key=lambda r: r[0])
            flight_log.write_csv(self.csv_path, columns, rows)
        rospy.loginfo("demo_mission: flight written to %s", self.csv_path)


def parent_roslaunch():
    """The pid of the roslaunch that started this process, or None (rosrun,
    rostest, a shell)."""
    ppid = os.getppid()
    try:
        with open("/proc/%d/cmdline" % ppid, "rb") as f:
            argv = [a.decode("utf-8", "replace") for a in f.read().split(b"\0") if a]
    except OSError:
        return None
    # "/usr/bin/python3 /usr/bin/roslaunch ...", or roslaunch itself
    return ppid if "roslaunch" in (os.path.basename(a) for a in argv[:2]) else None


def end_the_launch(wall_timeout=20.0):
    """Asks the roslaunch that started the demo to shut down, as Ctrl-C
    does, and waits until it stops this node too."""
    launcher = parent_roslaunch()
    if launcher is None:
        return
    os.kill(launcher, signal.SIGINT)
    deadline = time.monotonic() + wall_timeout
    while not rospy.is_shutdown() and time.monotonic() < deadline:
        time.sleep(0.01)


def main():
    rospy.init_node("demo_mission")
    Mission().run()
    end_the_launch()


if __name__ == "__main__":
    main()
