#!/usr/bin/env bash
# Installs what the package needs (as root, from Debian 12), builds core and
# control alone with plain CMake and runs their gtests and the check that
# they have no ROS in them (scripts/plain_tests.sh), then builds the catkin
# workspace and runs every test: gtest and rostest. Ends with one line
# `N passed, N failed` counting all of them and a non-zero exit code if
# anything failed or nothing ran.
set -euo pipefail
source "$(dirname "$0")/common.sh"

qs_install

plain_results="${QS_WS}/plain_test_results"
plain_rc=0
bash "${QS_REPO}/scripts/plain_tests.sh" "${QS_WS}/plain_build" "${plain_results}" || plain_rc=$?

qs_build
qs_env

results="${QS_WS}/build/test_results"
rm -rf "${results}"
qs_log "running the tests"
# Build the tests in parallel, run them one at a time (the rostests measure
# rates and time). run_tests goes on past a failing test (the summary counts
# it); it stops only when a test does not build, and then the run has failed.
build_rc=0
(cd "${QS_WS}" && catkin_make -j"${QS_JOBS}" tests -DPYTHON_EXECUTABLE=/usr/bin/python3 &&
   catkin_make -j1 run_tests -DPYTHON_EXECUTABLE=/usr/bin/python3) \
  >"${QS_WS}/run_tests.log" 2>&1 || build_rc=$?
if [ "${build_rc}" != 0 ]; then
  tail -n 40 "${QS_WS}/run_tests.log"
  qs_log "building or running the tests failed (log: ${QS_WS}/run_tests.log)"
fi
summary_rc=0
/usr/bin/python3 "${QS_REPO}/scripts/test_summary.py" "${plain_results}" "${results}" || summary_rc=$?
[ "${plain_rc}" = 0 ] && [ "${build_rc}" = 0 ] && [ "${summary_rc}" = 0 ]
