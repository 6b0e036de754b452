# Shared by the set-up scripts: paths, the Debian packages, and the build.
# Sourced, not run.

# Debian's python3 first: ROS 1's Python modules live there, and another
# python3 earlier on PATH would break catkin.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"

QS_REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The catkin workspace lives outside the checkout: ROS tools search a
# package's folder recursively and must not find a workspace inside it.
QS_WS="${QUADROTOR_SIM_WS:-${HOME}/quadrotor_sim_ws}"
QS_JOBS="${QUADROTOR_SIM_JOBS:-2}"

# Everything the package needs to build, run and test, from Debian 12.
QS_DEBIAN_PACKAGES=(
  build-essential cmake pybind11-dev python3-dev
  catkin ros-base-dev ros-message-generation ros-message-runtime
  libroscpp-dev libroslib-dev libstd-msgs-dev libstd-srvs-dev libgeometry-msgs-dev
  libnav-msgs-dev libsensor-msgs-dev libros-rosgraph-msgs-dev libtf2-ros-dev
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  libvisualization-msgs-dev libtrajectory-msgs-dev rviz python3-rosbag librosbag-dev xvfb imagemagick
  libnodeletlib-dev libnodeletlib-tools pluginlib-dev libtf2-msgs-dev
  libeigen3-dev libyaml-cpp-dev libgeographiclib-dev libgtest-dev
  # the world's obstacles (core/geometry): ray casting, meshes, octomaps
  libembree-dev libassimp-dev liboctomap-dev
  python3-rostest python3-rospy python3-tf2-ros python3-matplotlib python3-numpy
  ros-core rosbash python3-setuptools
  # the Python side of the messages (the -dev packages bring only C++)
  python3-std-msgs python3-std-srvs python3-geometry-msgs python3-nav-msgs
  python3-sensor-msgs python3-visualization-msgs python3-rosgraph-msgs python3-tf2-msgs python3-trajectory-msgs python3-genpy
  python3-nodelet
)

qs_log() { printf '[quadrotor_sim] %s\n' "$*"; }

qs_install() {
  if [ "$(id -u)" != 0 ]; then
    qs_log "not root: skipping apt-get (install these yourself: ${QS_DEBIAN_PACKAGES[*]})"
    return 0
  fi
  qs_log "installing Debian packages"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${QS_DEBIAN_PACKAGES[@]}" >/dev/null
}

qs_build() {
  qs_log "building in ${QS_WS}"
  mkdir -p "${QS_WS}/src"
  # The workspace sees this checkout through a link. Built from another
  # checkout before: start clean rather than mix the two.
  if [ -f "${QS_WS}/.quadrotor_sim_source" ] &&
     [ "$(cat "${QS_WS}/.quadrotor_sim_source")" != "${QS_REPO}" ]; then
    qs_log "the workspace was built from $(cat "${QS_WS}/.quadrotor_sim_source"): cleaning it"
    rm -rf "${QS_WS}/build" "${QS_WS}/devel" "${QS_WS}/install"
  fi
  printf '%s\n' "${QS_REPO}" >"${QS_WS}/.quadrotor_sim_source"
  ln -sfn "${QS_REPO}" "${QS_WS}/src/quadrotor_sim"
  local fresh=0
  [ -f "${QS_WS}/build/CMakeCache.txt" ] || fresh=1
  (cd "${QS_WS}" && catkin_make -j"${QS_JOBS}" \
      -DPYTHON_EXECUTABLE=/usr/bin/python3 "$@")
  if [ "${fresh}" = 1 ]; then
    # catkin caches the environment tests run in when it first configures,
    # before devel/ has its Python messages: configure once more so that the
    # rostests find them.
    (cd "${QS_WS}" && catkin_make --force-cmake -j"${QS_JOBS}" \
        -DPYTHON_EXECUTABLE=/usr/bin/python3 "$@") >/dev/null
  fi
}

qs_env() {
  # shellcheck disable=SC1091
  set +u
  source "${QS_WS}/devel/setup.bash"
  set -u
}
