#!/usr/bin/env python3
"""rviz for multi.launch: writes rviz/multi.rviz with one 2D Nav Goal tool
for each of COUNT drones, in order (the k-th sends /uavk/goal; rviz names
them all "2D Nav Goal", and its Tool Properties panel shows each one's
topic), the view centred on the drones, and starts rviz on it.

  multi_rviz.py COUNT [ROS remappings]   (as multi.launch runs it)
  multi_rviz.py COUNT --write FILE       (only write the configuration)
"""
import os
import sys

import rospkg
import yaml

GOAL_TOOL = "rviz/SetGoal"
SPACING = 1.5  # m between the drones along x (multi.launch)


def configuration(count, template):
    """The template with `count` goal tools and a view of every drone."""
    with open(template) as f:
        config = yaml.safe_load(f)
    manager = config["Visualization Manager"]
    tools = [t for t in manager["Tools"] if t.get("Class") != GOAL_TOOL]
    tools += [{"Class": GOAL_TOOL, "Topic": "/uav%d/goal" % k} for k in range(1, count + 1)]
    manager["Tools"] = tools
    # Every goal tool's topic in sight in the Tool Properties panel.
    for panel in config["Panels"]:
        if panel.get("Class") == "rviz/Tool Properties":
            panel["Expanded"] = ["/2D Nav Goal%d" % k for k in range(1, count + 1)]
    view = manager["Views"]["Current"]
    view["Focal Point"]["X"] = SPACING * (count - 1) / 2.0
    view["Distance"] = max(7.0, SPACING * count + 3.0)
    return config


def main(argv):
    args = [a for a in argv[1:] if ":=" not in a]  # roslaunch adds __name:=..., __log:=...
    remaps = [a for a in argv[1:] if ":=" in a]
    if not args or not args[0].isdigit() or int(args[0]) < 1:
        sys.exit("usage: multi_rviz.py COUNT [--write FILE]: COUNT must be a whole number >= 1, got %s" %
                 (args[0] if args else "nothing"))
    count = int(args[0])
    template = os.path.join(rospkg.RosPack().get_path("quadrotor_sim"), "rviz", "multi.rviz")
    config = configuration(count, template)
    if len(args) == 3 and args[1] == "--write":
        out = args[2]
    else:
        out = os.path.join(rospkg.get_ros_home(), "quadrotor_sim", "multi_%d.rviz" % count)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out, "w") as f:
        f.write("# quadrotor_sim: multi.launch with %d drones, written by multi_rviz.py from rviz/multi.rviz.\n"
                % count)
        yaml.safe_dump(config, f, default_flow_style=False, sort_keys=False)
    if len(args) == 3 and args[1] == "--write":
        return
    os.execvp("rosrun", ["rosrun", "rviz", "rviz", "-d", out] + remaps)


if __name__ == "__main__":
    main(sys.argv)
