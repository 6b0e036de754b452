"""Flight logs as columns: the offline runner's CSV layout
(t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,u,v,w,p,q,r,rotor1..N,cmd1..N; cmdI the
command rotor I flies from that row's time on), optionally without the
commands and with the setpoint (x_ref,y_ref,z_ref,yaw_ref), from CSV files, from live messages
or from a rosbag of odom, rotor_speeds and reference."""
import csv
import math

STATE_COLUMNS = ["t", "x", "y", "z", "qw", "qx", "qy", "qz", "roll", "pitch", "yaw",
                 "u", "v", "w", "p", "q", "r"]
REFERENCE_COLUMNS = ["x_ref", "y_ref", "z_ref", "yaw_ref"]


def euler_from_quaternion(w, x, y, z):
    """z-y-x Euler angles (roll, pitch, yaw) of a unit quaternion, as the core's."""
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def header(rotor_count, with_reference, with_commands=False):
    cols = STATE_COLUMNS + ["rotor%d" % (i + 1) for i in range(rotor_count)]
    cols += ["cmd%d" % (i + 1) for i in range(rotor_count)] if with_commands else []
    return cols + (REFERENCE_COLUMNS if with_reference else [])


def row(odom, rotor_speeds, reference=None, commands=None):
    """One row from a nav_msgs/Odometry, the rotor speeds, the optional
    rotor commands and an optional geometry_msgs/PoseStamped setpoint."""
    p, q = odom.pose.pose.position, odom.pose.pose.orientation
    v, w = odom.twist.twist.linear, odom.twist.twist.angular
    values = [odom.header.stamp.to_sec(), p.x, p.y, p.z, q.w, q.x, q.y, q.z]
    values += list(euler_from_quaternion(q.w, q.x, q.y, q.z))
    values += [v.x, v.y, v.z, w.x, w.y, w.z] + list(rotor_speeds)
    if commands is not None:
        values += list(commands)
    if reference is not None:
        r, rq = reference.pose.position, reference.pose.orientation
        values += [r.x, r.y, r.z, euler_from_quaternion(rq.w, rq.x, rq.y, rq.z)[2]]
    return values


class StampPairs(object):
    """Pairs the messages of two topics by header stamp: each topic arrives
    in stamp order (one connection each), but one may fall any distance
    behind the other. A message waits until its partner comes, and is dropped
    only once the other topic has passed its stamp (the partner will not
    come), so no pair is lost however far apart the two run. A stamp that
    was paired before (a repeated message) pairs no more."""

    MAX_PENDING = 100000

    def __init__(self):
        self.pending = ({}, {})  # stamp -> message, in arrival (= stamp) order
        self.last = None

    def add(self, side, stamp, message):
        """Message of topic `side` (0 or 1); returns (stamp, first, second)
        when it completes a pair, else None."""
        mine, other = self.pending[side], self.pending[1 - side]
        # The other topic's messages before this stamp will never be paired.
        while other:
            oldest = next(iter(other))
            if oldest >= stamp:
                break
            del other[oldest]
        if stamp in other:
            partner = other.pop(stamp)
            if self.last is not None and stamp <= self.last:
                return None
            self.last = stamp
            return (stamp, message, partner) if side == 0 else (stamp, partner, message)
        mine[stamp] = message
        if len(mine) > self.MAX_PENDING:  # the other topic is not coming at all
            del mine[next(iter(mine))]
        return None


def write_csv(path, columns, rows):
    with open(path, "w") as f:
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join("%.9g" % v for v in r) + "\n")


def read_csv(path):
    """(header, {column: [values]})."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        names = next(reader)
        columns = {name: [] for name in names}
        for values in reader:
            for name, value in zip(names, values):
                columns[name].append(float(value))
    return names, columns


def read_bag(path, ns=""):
    """(header, {column: [values]}) from a bag with NS/odom, NS/rotor_speeds
    and (optional) NS/reference; one row per odometry message."""
    import rosbag  # only needed here

    prefix = ("/" + ns.strip("/") + "/") if ns.strip("/") else "/"
    rows, rotors, reference = [], None, None
    with rosbag.Bag(path) as bag:
        topics = [prefix + t for t in ("odom", "rotor_speeds", "reference")]
        for topic, msg, _ in bag.read_messages(topics=topics):
            if topic.endswith("rotor_speeds"):
                rotors = list(msg.angular_velocities)
            elif topic.endswith("reference"):
                reference = msg
            elif rotors is not None:
                rows.append(row(msg, rotors, reference))
    if not rows:
        raise ValueError("%s: no %sodom with %srotor_speeds" % (path, prefix, prefix))
    names = header(len(rotors), reference is not None)
    rows = [r for r in rows if len(r) == len(names)]
    return names, {name: [r[i] for r in rows] for i, name in enumerate(names)}
