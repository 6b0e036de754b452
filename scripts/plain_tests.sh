#!/usr/bin/env bash
# Core and control without ROS: configures and builds them and their gtests
# with plain CMake (cmake/libraries: no catkin, no ROS package) in a fresh
# folder, runs the gtests with ctest, then checks that no ROS header or
# library got in (scripts/check_layers.py). scripts/run_tests.sh runs it.
#
#   bash scripts/plain_tests.sh [BUILD_DIR [RESULTS_DIR]]
#
# Writes JUnit XML into RESULTS_DIR for scripts/test_summary.py (a build that
# fails is a failed case there too) and exits non-zero if anything failed.
set -euo pipefail
source "$(dirname "$0")/common.sh"

build="${1:-${QS_WS}/plain_build}"
results="${2:-${QS_WS}/plain_test_results}"
rm -rf "${build}" "${results}"
mkdir -p "${build}" "${results}"
build="$(cd "${build}" && pwd)"
results="$(cd "${results}" && pwd)"

qs_log "plain CMake build of core and control in ${build}"
if ! { cmake -S "${QS_REPO}/cmake/libraries" -B "${build}" &&
       cmake --build "${build}" -j"${QS_JOBS}"; } >"${build}/build.log" 2>&1; then
  tail -n 40 "${build}/build.log"
  qs_log "the plain CMake build failed (log: ${build}/build.log)"
  # One failed case, so that the count says so.
  /usr/bin/python3 - "${results}/plain_build.xml" "${build}/build.log" <<'EOF'
import sys
import xml.etree.ElementTree as ET
out, log = sys.argv[1:]
tail = open(log, errors="replace").read().splitlines()[-40:]
suite = ET.Element("testsuite", name="plain_cmake", tests="1", failures="1")
case = ET.SubElement(suite, "testcase", classname="plain_cmake", name="build")
ET.SubElement(case, "failure", message="the plain CMake build of core and control failed").text = "\n".join(tail)
ET.ElementTree(suite).write(out, encoding="utf-8", xml_declaration=True)
EOF
  exit 1
fi

rc=0
qs_log "running the gtests of the plain build"
(cd "${build}" && ctest -j"${QS_JOBS}" --timeout 600 --no-tests=error \
    --output-junit "${results}/plain_ctest.xml") >"${build}/ctest.log" 2>&1 || rc=$?
grep -E "tests passed|tests failed" "${build}/ctest.log" || tail -n 20 "${build}/ctest.log"
if [ ! -s "${results}/plain_ctest.xml" ]; then
  tail -n 20 "${build}/ctest.log"
  qs_log "ctest wrote no results (log: ${build}/ctest.log)"
fi
/usr/bin/python3 "${QS_REPO}/scripts/check_layers.py" "${build}" --junit "${results}/layers.xml" || rc=1
exit "${rc}"
