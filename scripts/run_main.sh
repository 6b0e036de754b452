#!/usr/bin/env bash
# Installs what the package needs (as root, from Debian 12), builds the
# catkin workspace and runs the main job: the demo flight (with rviz when a
# display is there, headless and faster than real time otherwise), its plots,
# and the seed 001 experiments reproduced offline.
set -euo pipefail
source "$(dirname "$0")/common.sh"

qs_install
qs_build
qs_env

out="${QUADROTOR_SIM_OUT:-${QS_WS}/output}"
mkdir -p "${out}"

if [ -n "${DISPLAY:-}" ]; then
  qs_log "demo flight with rviz (close with Ctrl-C, or wait for the landing)"
  roslaunch quadrotor_sim demo.launch rviz:=true csv:="${out}/demo.csv"
else
  qs_log "no display: demo flight headless, as fast as possible"
  roslaunch quadrotor_sim demo.launch rviz:=false real_time_factor:=0 csv:="${out}/demo.csv" 2>&1 |
    grep -E "demo finished|ERROR|FATAL" || true
fi
rosrun quadrotor_sim plot_flight.py "${out}/demo.csv" --out-dir "${out}" --title "demo flight"

qs_log "seed 001 sections 4 and 5, offline"
rosrun quadrotor_sim reproduce_seed001.py --out-dir "${out}"
qs_log "done: plots and CSV in ${out}"
