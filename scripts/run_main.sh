#!/usr/bin/env bash
# Installs what the package needs (as root, from Debian 12), builds the
# catkin workspace and runs the main job: the demo flight (with rviz when a
# display is there, headless and faster than real time otherwise), its plots,
# and the seed 001 experiments reproduced offline. Any step that fails fails
# the job; the last line says what it produced and where.
set -euo pipefail
source "$(dirname "$0")/common.sh"

qs_install
qs_build
qs_env

out="${QUADROTOR_SIM_OUT:-${QS_WS}/output}"
mkdir -p "${out}"
rm -f "${out}/demo.csv" "${out}/demo.log"

if [ -n "${DISPLAY:-}" ]; then
  qs_log "demo flight with rviz (close with Ctrl-C, or wait for the landing)"
  roslaunch quadrotor_sim demo.launch rviz:=true csv:="${out}/demo.csv" 2>&1 | tee "${out}/demo.log"
else
  qs_log "no display: demo flight headless, as fast as possible (log: ${out}/demo.log)"
  roslaunch quadrotor_sim demo.launch rviz:=false real_time_factor:=0 csv:="${out}/demo.csv" \
    >"${out}/demo.log" 2>&1 || true
  grep -E "demo finished|ERROR|FATAL|Traceback" "${out}/demo.log" || true
fi
# roslaunch ends with 0 even when its required node failed: the demo's own
# summary line and its CSV say whether it flew.
if ! grep -q "demo finished" "${out}/demo.log" || [ ! -s "${out}/demo.csv" ]; then
  tail -n 30 "${out}/demo.log"
  qs_log "the demo flight failed (log: ${out}/demo.log)"
  exit 1
fi
rosrun quadrotor_sim plot_flight.py "${out}/demo.csv" --out-dir "${out}" --title "demo flight"

qs_log "seed 001 sections 4 and 5, offline"
rosrun quadrotor_sim reproduce_seed001.py --out-dir "${out}"
qs_log "main job done: the demo flight (demo.csv, its plots) and seed 001's figures are in ${out}"
