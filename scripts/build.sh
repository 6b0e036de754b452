#!/usr/bin/env bash
# Builds the catkin workspace (no installs). Extra arguments go to catkin_make.
set -euo pipefail
source "$(dirname "$0")/common.sh"
qs_build "$@"
