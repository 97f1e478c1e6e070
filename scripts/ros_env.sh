# Sourced by the workspace scripts (from the workspace root): Debian's ROS python first on PATH,
# then the devel space. setup.bash reads unset variables, so it is sourced without -u.
export PATH=/usr/bin:$PATH
set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u
# Everything these scripts start talks over loopback: naming it keeps them independent of whether
# the machine's own hostname resolves (containers, chroots, fresh VMs often do not).
export ROS_HOSTNAME=${ROS_HOSTNAME:-localhost}
