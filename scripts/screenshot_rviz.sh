#!/usr/bin/env bash
# Starts the demo under a virtual X display (Xvfb, software OpenGL), takes a
# screenshot of rviz mid-flight and writes it to docs/ (or the first
# argument). Needs the workspace built (scripts/build.sh). The default
# mission, path, shows the planned path and the reference moving along it.
# MISSION `multi` takes multi.launch count:=5 instead, uav4 and uav5 sent to
# goals as their 2D Nav Goal tools would (docs/multi_rviz.png). MISSION
# `forest` takes forest.launch: the drone on its path through the trees
# (docs/forest_rviz.png).
#   scripts/screenshot_rviz.sh [OUT.png] [SECONDS_INTO_THE_FLIGHT] [MISSION]
set -euo pipefail
source "$(dirname "$0")/common.sh"
qs_env

out="${1:-${QS_REPO}/docs/rviz_demo.png}"
wait_s="${2:-12}"
mission="${3:-path}"
display=":$(( (RANDOM % 400) + 100 ))"
port=$(( (RANDOM % 20000) + 20000 ))
log_dir="$(mktemp -d)"

Xvfb "${display}" -screen 0 1200x800x24 -nolisten tcp >"${log_dir}/xvfb.log" 2>&1 &
xvfb_pid=$!
export DISPLAY="${display}" LIBGL_ALWAYS_SOFTWARE=1
export ROS_MASTER_URI="http://localhost:${port}"
if [ "${mission}" = multi ]; then
  roslaunch -p "${port}" quadrotor_sim multi.launch count:=5 >"${log_dir}/multi.log" 2>&1 &
elif [ "${mission}" = forest ]; then
  roslaunch -p "${port}" quadrotor_sim forest.launch >"${log_dir}/forest.log" 2>&1 &
else
  roslaunch -p "${port}" quadrotor_sim demo.launch rviz:=true mission:="${mission}" >"${log_dir}/demo.log" 2>&1 &
fi
launch_pid=$!
cleanup() {
  kill -INT "${launch_pid}" 2>/dev/null || true
  wait "${launch_pid}" 2>/dev/null || true
  kill "${xvfb_pid}" 2>/dev/null || true
  wait "${xvfb_pid}" 2>/dev/null || true
}
trap cleanup EXIT

if [ "${mission}" = multi ]; then
  sleep 8
  rostopic pub -1 /uav4/goal geometry_msgs/PoseStamped \
    '{header: {frame_id: world}, pose: {position: {x: 4.5, y: 2.0}, orientation: {w: 1}}}' >/dev/null
  rostopic pub -1 /uav5/goal geometry_msgs/PoseStamped \
    '{header: {frame_id: world}, pose: {position: {x: 6.0, y: -2.0}, orientation: {z: 0.7071, w: 0.7071}}}' >/dev/null
fi
sleep "${wait_s}"
mkdir -p "$(dirname "${out}")"
import -display "${display}" -window root "${out}"
qs_log "screenshot: ${out}"
