#!/usr/bin/env bash
# Installs everything the workspace needs to build, run, test, benchmark and show RViz under Xvfb,
# from Debian's own ROS 1 packages (bookworm and trixie ship them; they install to /usr).
# Idempotent: when every package is already installed it only verifies and returns.
# Usage: scripts/install_deps.sh            (FORCE=1 re-runs apt-get even if all are present)
set -euo pipefail

PACKAGES=(
  # build
  build-essential cmake catkin catkin-lint ros-message-generation
  # ros-core-dev: roscpp, rosbag, rostest and the common message packages (C++ side); ros-core:
  # roslaunch, rosbag, rosparam and the other command-line tools; rosbash: rosrun
  ros-core-dev ros-core rosbash
  # tf2_ros's static_transform_publisher (and tf2_tools' echo, view_frames)
  tf2-tools
  # python modules the nodes and tests import
  python3-rospy python3-rostest python3-rosunit python3-tf2-ros python3-tf2-msgs
  python3-std-msgs python3-std-srvs python3-geometry-msgs python3-sensor-msgs
  python3-visualization-msgs python3-diagnostic-msgs python3-dynamic-reconfigure
  python3-interactive-markers python3-catkin-pkg
  # libraries the C++ code links against
  liboctomap-dev octomap-tools libpcl-dev libyaml-cpp-dev
  libdynamic-reconfigure-config-init-mutex-dev libtf2-ros-dev
  libnodeletlib-dev libnodeletlib-tools libdepth-image-proc-dev libopenni2-dev
  libimage-transport-dev libcamera-info-manager-dev
  # python side
  python3-numpy python3-yaml python3-scipy python3-matplotlib python3-tqdm python3-pytest
  python3-jsonschema
  # tests; fuzzing (scripts/fuzz.sh): clang, plus libFuzzer and the sanitizer runtimes of its
  # version (added in main: the version differs between Debian 12 and 13)
  googletest libgtest-dev python3-hypothesis clang
  # RViz under a virtual screen, and screenshots of it: Mesa's software GL driver and a font
  # are recommends of rviz, so they are named here
  rviz xvfb imagemagick x11-utils libgl1-mesa-dri libglx-mesa0 fonts-dejavu-core
)

die() { echo "install_deps.sh: ERROR: $*" >&2; exit 1; }

check_distribution() {
  [ -r /etc/os-release ] || die "cannot read /etc/os-release; this script supports Debian 12/13."
  # shellcheck disable=SC1091
  . /etc/os-release
  case "${ID:-}:${VERSION_CODENAME:-}" in
    debian:bookworm|debian:trixie) ;;
    *) echo "install_deps.sh: WARNING: ${PRETTY_NAME:-unknown} is untested; Debian 12 (bookworm)" \
            "and 13 (trixie) ship the ROS 1 packages this workspace uses." >&2 ;;
  esac
}

missing_packages() {
  local pkg
  for pkg in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}\n' "$pkg" 2>/dev/null | grep -q '^install ok installed$' || echo "$pkg"
  done
}

install_packages() {
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  local unavailable=()
  local pkg
  for pkg in "$@"; do
    apt-cache show "$pkg" >/dev/null 2>&1 || unavailable+=("$pkg")
  done
  if [ "${#unavailable[@]}" -gt 0 ]; then
    die "these packages are not in this distribution's archive: ${unavailable[*]}." \
        "Debian's ROS 1 packages (catkin, ros-base-dev, ...) exist in Debian 12 and 13 only."
  fi
  # Without recommends: they pull in about 1,000 packages (a Java runtime among them); what the
  # workspace needs of them is named in PACKAGES.
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "$@"
}

verify() {
  local failed=0
  command -v catkin_make >/dev/null || { echo "catkin_make not found" >&2; failed=1; }
  command -v rosrun >/dev/null || { echo "rosrun not found" >&2; failed=1; }
  /usr/bin/python3 -c 'import rospy, rosbag, rostest, dynamic_reconfigure, tf2_ros, numpy, yaml' \
    || { echo "/usr/bin/python3 cannot import the ROS python modules" >&2; failed=1; }
  [ -f /usr/share/octomap/octomap-config.cmake ] || [ -n "$(find /usr/lib /usr/share -name 'octomap-config.cmake' -print -quit 2>/dev/null)" ] \
    || { echo "liboctomap-dev cmake config missing" >&2; failed=1; }
  command -v Xvfb >/dev/null || { echo "Xvfb not found" >&2; failed=1; }
  command -v rviz >/dev/null || { echo "rviz not found" >&2; failed=1; }
  [ "$failed" -eq 0 ] || die "installed packages did not verify (see above)."
  echo "install_deps.sh: all dependencies present and verified."
}

# clang's major version in this release, whose libFuzzer and sanitizer runtime packages match it.
# The runtimes (libclang-rt-N-dev) are only a recommend of clang, so they are named.
fuzzer_packages() {
  # shellcheck disable=SC1091
  local codename
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
  case "$codename" in
    bookworm) echo "libfuzzer-14-dev libclang-rt-14-dev" ;;
    trixie) echo "libfuzzer-19-dev libclang-rt-19-dev" ;;
    *) echo "install_deps.sh: WARNING: no libFuzzer package known for '$codename'; make fuzz will not build" >&2 ;;
  esac
}

main() {
  check_distribution
  # shellcheck disable=SC2207
  PACKAGES+=($(fuzzer_packages))
  mapfile -t missing < <(missing_packages)
  if [ "${#missing[@]}" -gt 0 ] || [ "${FORCE:-0}" = "1" ]; then
    echo "install_deps.sh: installing ${#missing[@]} missing package(s): ${missing[*]:-}"
    install_packages "${PACKAGES[@]}"
  fi
  verify
}

main "$@"
