#!/usr/bin/env bash
# Installs what the package needs (as root, from Debian 12), builds the
# catkin workspace and runs the main job: the physics core, offline, on the
# seed 001 experiments and a climb of the default airframe, as CSV and PNGs.
set -euo pipefail
source "$(dirname "$0")/common.sh"

qs_install
qs_build
qs_env

out="${QUADROTOR_SIM_OUT:-${QS_WS}/output}"
mkdir -p "${out}"
airframes="${QS_REPO}/config/airframes"

qs_log "seed 001 sections 4 and 5 -> ${out}"
rosrun quadrotor_sim reproduce_seed001.py --out-dir "${out}"

qs_log "default airframe: 3 s from the ground at 460 rad/s (hover is 441.7 rad/s)"
rosrun quadrotor_sim quadrotor_sim_offline --airframe "${airframes}/hummingbird_x.yaml" \
  --duration 3 --every 10 --rotor-speeds 460,460,460,460 --output "${out}/climb.csv"
rosrun quadrotor_sim plot_flight.py "${out}/climb.csv" --out-dir "${out}" --title "hummingbird_x climb"
qs_log "done: plots and CSV in ${out}"
