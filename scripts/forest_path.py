#!/usr/bin/env python3
"""forest_path: a path of waypoints through the world's trees, for
forest.launch.

It reads the trees from the simulator's latched `world/markers` (the
world file's cylinders: each trunk's axis x, y and radius), so the path
fits the world the simulator loaded, and plans a lane that weaves between
them: waypoints every ~station_spacing m of x from ~start_x to ~end_x at
~altitude, each at a y on a 0.25 m grid within +-~max_y, chosen by dynamic
programming so that every straight leg between two waypoints passes every
trunk's surface at ~clearance or more (the vehicle's collision sphere and a
margin for the smooth path that bends between them), turns at most
~max_step m of y a leg, and the sum of the legs' y changes is least. Each
waypoint faces the way it flies. Once the vehicle hovers after its take-off,
it publishes the waypoints as one nav_msgs/Path on `command/waypoints`
(latched); the controller flies a minimum-snap trajectory through them.

The straight legs are what is checked: the controller's minimum-snap path
bends between the waypoints, within a few tens of centimetres of the legs at
these spacings; ~clearance leaves room for that. A world without cylinders
gives the straight lane y = 0; a forest with no clear lane is an error
naming the station where none is left.
"""
import math

import numpy as np
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path
from visualization_msgs.msg import Marker, MarkerArray

GRID = 0.25  # m between the y a waypoint may take


def trees_of(markers):
    """The cylinders of a world/markers array: rows of x, y, radius."""
    rows = [(m.pose.position.x, m.pose.position.y, 0.5 * m.scale.x)
            for m in markers.markers if m.type == Marker.CYLINDER]
    return np.array(rows, dtype=float).reshape(-1, 3)


def leg_clearance(a, b, trees):
    """The least distance from the segment a -> b (x, y) to a trunk's
    surface: the point-segment distance minus the radius."""
    if len(trees) == 0:
        return math.inf
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b - a
    p = trees[:, :2] - a
    s = np.clip(p @ d / max(d @ d, 1e-12), 0.0, 1.0)
    return float(np.min(np.linalg.norm(p - np.outer(s, d), axis=1) - trees[:, 2]))


def plan(trees, start_x, end_x, station_spacing, max_y, max_step, clearance):
    """The waypoints (x, y) from (start_x, 0) to end_x, every leg clear of
    every trunk by `clearance` (module docstring). Raises ValueError naming
    the x where no lane is left."""
    n = max(1, int(round((end_x - start_x) / station_spacing)))
    xs = [start_x + (end_x - start_x) * k / n for k in range(n + 1)]
    ys = np.arange(-max_y, max_y + 1e-9, GRID)
    # cost[j]: the least sum of |dy| reaching y = ys[j] at the station; inf: unreachable
    cost = np.where(np.abs(ys) < 1e-9, 0.0, math.inf)
    back = []
    for k in range(1, n + 1):
        x0, x1 = xs[k - 1], xs[k]
        reach = clearance + max_step + 1.0
        near = trees[(trees[:, 0] > x0 - reach) & (trees[:, 0] < x1 + reach)] if len(trees) else trees
        new = np.full(len(ys), math.inf)
        came = np.full(len(ys), -1)
        for i in np.flatnonzero(np.isfinite(cost)):
            for j in range(len(ys)):
                dy = abs(ys[j] - ys[i])
                if dy > max_step + 1e-9 or cost[i] + dy >= new[j]:
                    continue
                if leg_clearance((x0, ys[i]), (x1, ys[j]), near) >= clearance:
                    new[j], came[j] = cost[i] + dy, i
        if not np.isfinite(new).any():
            raise ValueError("no lane clear of the trees by %.2f m from x = %.1f m to x = %.1f m" % (clearance, x0, x1))
        cost = new
        back.append(came)
    j = int(np.argmin(cost))
    path = [(xs[n], float(ys[j]))]
    for k in range(n - 1, -1, -1):
        j = int(back[k][j])
        path.append((xs[k], float(ys[j])))
    return path[::-1]


def as_path(points, altitude, frame):
    msg = Path()
    msg.header.frame_id = frame
    for k, (x, y) in enumerate(points):
        a, b = points[max(k - 1, 0)], points[min(k + 1, len(points) - 1)]
        yaw = math.atan2(b[1] - a[1], b[0] - a[0])  # along the lane there
        p = PoseStamped()
        p.header.frame_id = frame
        p.pose.position.x, p.pose.position.y, p.pose.position.z = x, y, altitude
        p.pose.orientation.z, p.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        msg.poses.append(p)
    return msg


# ~parameter: (default, least value or None, whether the least is excluded)
PARAMETERS = {
    "altitude": (1.75, 0.0, True),
    "start_x": (1.0, None, False),
    "end_x": (34.0, None, False),
    "station_spacing": (1.5, 0.0, True),
    "max_y": (6.0, 0.0, True),
    "max_step": (1.0, 0.0, True),
    "clearance": (0.6, 0.0, False),
}


def read_parameters():
    """The private parameters, each a finite number in its range; a wrong
    one or an unknown key ends the node with a message naming it."""
    ns = rospy.get_name() + "/"
    unknown = sorted(n[len(ns):] for n in rospy.get_param_names()
                     if n.startswith(ns) and n[len(ns):] not in PARAMETERS and n[len(ns):] != "frame")
    if unknown:
        raise ValueError("unknown parameter ~%s (known: %s)" % (unknown[0], ", ".join(sorted(PARAMETERS) + ["frame"])))
    out = {}
    for name, (default, least, strict) in PARAMETERS.items():
        v = rospy.get_param("~" + name, default)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ValueError("parameter ~%s must be a finite number, got %r" % (name, v))
        if least is not None and (v <= least if strict else v < least):
            raise ValueError("parameter ~%s must be %s %g, got %g" % (name, ">" if strict else ">=", least, v))
        out[name] = float(v)
    if out["end_x"] <= out["start_x"]:
        raise ValueError("parameter ~end_x must be above ~start_x, got %g <= %g" % (out["end_x"], out["start_x"]))
    frame = rospy.get_param("~frame", "world")
    if not isinstance(frame, str) or not frame:
        raise ValueError("parameter ~frame must be a frame name, got %r" % (frame,))
    return out, frame


def main():
    rospy.init_node("forest_path")
    try:
        p, frame = read_parameters()
    except ValueError as e:
        rospy.logfatal("forest_path: %s", e)
        raise SystemExit(1)
    altitude, start_x, end_x = p["altitude"], p["start_x"], p["end_x"]
    spacing, max_y, max_step, clearance = p["station_spacing"], p["max_y"], p["max_step"], p["clearance"]
    pub = rospy.Publisher("command/waypoints", Path, queue_size=1, latch=True)

    markers = rospy.wait_for_message("world/markers", MarkerArray)
    trees = trees_of(markers)
    try:
        points = plan(trees, start_x, end_x, spacing, max_y, max_step, clearance)
    except ValueError as e:
        rospy.logfatal("forest_path: %s", e)
        raise SystemExit(1)
    worst = min(leg_clearance(a, b, trees) for a, b in zip(points, points[1:]))
    rospy.loginfo("forest_path: %d waypoints from x = %.1f m to %.1f m through %d trees, legs at least %.2f m "
                  "from a trunk", len(points), start_x, end_x, len(trees), worst)

    # After the take-off: the controller then flies the path from its hover.
    rospy.wait_for_message("odom", Odometry)
    while not rospy.is_shutdown():
        odom = rospy.wait_for_message("odom", Odometry)
        if odom.pose.pose.position.z > 0.8 and abs(odom.twist.twist.linear.z) < 0.1:
            break
    while not rospy.is_shutdown() and pub.get_num_connections() == 0:
        rospy.sleep(0.1)
    pub.publish(as_path(points, altitude, frame))
    rospy.spin()


if __name__ == "__main__":
    try:
        main()
    except rospy.ROSInterruptException:  # shut down before the path went out
        pass
