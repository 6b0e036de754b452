#!/usr/bin/env bash
# Builds the workspace and runs every benchmark; prints `name value` lines.
# Extra arguments go to bench/run_benchmarks.py (--quick, --csv, --plot).
set -euo pipefail
source "$(dirname "$0")/../scripts/common.sh"
qs_build >/dev/null
qs_env
exec /usr/bin/python3 "${QS_REPO}/bench/run_benchmarks.py" "$@"
