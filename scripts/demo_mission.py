#!/usr/bin/env python3
"""demo_mission: flies the drone through a short mission with the
controller's topics and services, then exits with a one-line summary.

Missions (~mission):
  square  take off, a 2 m square at 1.5 m facing the way it flies (yaw
          0, 90, 180, -90 deg), back, land.
  step    take off, hold, a step to (2, 1, 3) with yaw 90 deg, hold, land.
  path    take off, climb to the square's first corner, then the square
          as one path of waypoints (command/waypoints): its corners and
          points along its edges, each facing the way it flies. The
          controller plans a minimum-snap trajectory through them and flies
          it (rviz shows the planned path and the moving reference), land.
          Through the corners alone the planned path would swing about 1 m
          outside the square; the points along the edges keep it within a
          few centimetres of them, and slow it at the corners.

It waits for each waypoint to be reached (5 cm, nearly still; the first
corner 2 cm), so it works at any real-time factor. The summary: sim time
from take-off to touch-down; the largest tracking error, the distance of the
drone from the straight leg it was flying (path: from the reference moving
along the planned path); and for the square and the path, the largest
distance of the flown path (the odometry positions) from the square:
across, from its edges in the horizontal plane, and in height, from its
1.5 m. That is measured from the first odometry within 2 cm of the first
corner (the climb's end) to the first one settled there again (5 cm, under
0.1 m/s) after having been more than 0.5 m away. ~csv writes the flight (the
offline runner's columns plus x_ref, y_ref, z_ref, yaw_ref) for
plot_flight.py.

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

SQUARE = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)]  # corners, m, flown in this order
SQUARE_HEIGHT = 1.5  # m
MISSIONS = {
    "square": [(0.0, 0.0, 1.5, 0.0), (2.0, 0.0, 1.5, 0.0), (2.0, 2.0, 1.5, 90.0),
               (0.0, 2.0, 1.5, 180.0), (0.0, 0.0, 1.5, -90.0), (0.0, 0.0, 1.5, 0.0)],
    "step": [(0.0, 0.0, 1.0, 0.0), (2.0, 1.0, 3.0, 90.0)],
}
# Where the edges get points of their own, as fractions of their length.
EDGE_POINTS = (0.1, 0.5, 0.9)


def path_along_the_square():
    """The path mission's waypoints (x, y, z, yaw_deg) from the first corner
    round and back to it: on each edge the points at EDGE_POINTS, facing
    along the edge, then its end corner, facing halfway between the edge and
    the next (the last faces along the last edge: a path's waypoints may not
    repeat a place, so it ends with that yaw)."""
    corners = SQUARE + SQUARE[:1]
    headings = [math.degrees(math.atan2(b[1] - a[1], b[0] - a[0])) for a, b in zip(corners, corners[1:])]
    path = []
    for i, (a, b) in enumerate(zip(corners, corners[1:])):
        for f in EDGE_POINTS:
            path.append((a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), SQUARE_HEIGHT, headings[i]))
        if i + 1 < len(headings):
            turn = (headings[i + 1] - headings[i] + 180.0) % 360.0 - 180.0
            path.append((b[0], b[1], SQUARE_HEIGHT, headings[i] + turn / 2.0))
        else:
            path.append((b[0], b[1], SQUARE_HEIGHT, headings[i]))
    return path


MISSIONS["path"] = path_along_the_square()
HOLD = {"square": 0.0, "step": 8.0, "path": 0.0}  # s of sim time at each waypoint


def as_pose(odom):
    """The odometry's pose as a setpoint, for rows before the first one."""
    p = PoseStamped()
    p.header, p.pose = odom.header, odom.pose.pose
    return p


def segment_distance(p, a, b):
    n = len(p)
    ab = [b[i] - a[i] for i in range(n)]
    ap = [p[i] - a[i] for i in range(n)]
    n2 = sum(c * c for c in ab)
    s = 0.0 if n2 == 0 else max(0.0, min(1.0, sum(ap[i] * ab[i] for i in range(n)) / n2))
    return math.sqrt(sum((ap[i] - s * ab[i]) ** 2 for i in range(n)))


def distance_from_square(p):
    """(across, in height): the distance of the point p from the square's
    edges in the horizontal plane, and from its height."""
    corners = SQUARE + SQUARE[:1]
    across = min(segment_distance(p[:2], a, b) for a, b in zip(corners, corners[1:]))
    return across, abs(p[2] - SQUARE_HEIGHT)


class SquareWindow(object):
    """The largest distance from the square over the odometry from the first
    within AT_CORNER of its first corner to the first settled there again
    (5 cm, under 0.1 m/s) after having been more than 0.5 m away."""

    AT_CORNER = 0.02  # m

    def __init__(self):
        self.corner = SQUARE[0] + (SQUARE_HEIGHT,)
        self.phase = "before"  # then "on", "away" and "done"
        self.across = self.height = 0.0

    def add(self, p, speed):
        if self.phase == "done":
            return
        d = math.sqrt(sum((p[i] - self.corner[i]) ** 2 for i in range(3)))
        if self.phase == "before":
            if d >= self.AT_CORNER:
                return
            self.phase = "on"
        across, height = distance_from_square(p)
        self.across, self.height = max(self.across, across), max(self.height, height)
        if self.phase == "on" and d > 0.5:
            self.phase = "away"
        elif self.phase == "away" and d < 0.05 and speed < 0.1:
            self.phase = "done"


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
        self.square = None  # a SquareWindow once the climb to the first corner begins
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
            if self.square is not None:
                v = msg.twist.twist.linear
                self.square.add((p.x, p.y, p.z), math.sqrt(v.x ** 2 + v.y ** 2 + v.z ** 2))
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
        with self.lock:
            self.leg = None  # from now on the error is from the moving reference
        self.wait(lambda: self.path_pub.get_num_connections() > 0, "the controller's waypoints")
        self.path_pub.publish(msg)
        end = waypoints[-1][:3]
        far = lambda: math.sqrt(sum((a - b) ** 2 for a, b in zip(self.position(), end))) > 0.5  # noqa: E731
        self.wait(far, "the path to begin")
        self.on_path = True
        self.wait(lambda: self.settled_at(end), "the end of the path")
        self.on_path = False

    def fly_to(self, x, y, z, yaw_deg, tolerance=0.05):
        msg = self.pose(x, y, z, yaw_deg)
        with self.lock:
            self.leg = (self.position(), (x, y, z))
        self.pose_pub.publish(msg)
        self.wait(lambda: self.settled_at((x, y, z), tolerance), "waypoint (%.1f, %.1f, %.1f)" % (x, y, z))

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
        legs = MISSIONS[self.mission]
        if self.mission in ("square", "path"):
            # The climb to the first corner, settled closer than the other
            # waypoints: the square is flown (and measured) from there.
            with self.lock:
                self.square = SquareWindow()
            self.fly_to(*MISSIONS["square"][0], tolerance=SquareWindow.AT_CORNER)
            legs = MISSIONS["square"][1:]
        if self.mission == "path":
            self.fly_path(MISSIONS["path"])
        else:
            for wp in legs:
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
        line = "demo finished: %s, flight time %.1f s (sim), largest tracking error %.3f m" % (
            self.mission, flight_time, self.worst)
        if self.square is not None:
            if self.square.phase != "done":
                raise SystemExit("demo_mission: the flight did not go round the square and back to its first corner")
            line += ", largest distance from the square %.3f m across, %.3f m in height" % (
                self.square.across, self.square.height)
        line += ", wall time %.1f s" % (time.monotonic() - self.started)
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
