#!/usr/bin/env bash
# Tries the workspace on a fresh machine: a `debootstrap --variant=minbase` chroot of the given
# Debian with only make, git and ca-certificates, a clean clone of this repository's HEAD (and a
# read-only copy of ../shared beside it, as CI has), then `CI=true bash .ci/run` inside, exactly
# as CI runs it. Run it before changing the install, the build flags or the C++ standard.
#
# Usage: sudo scripts/fresh_machine.sh bookworm|trixie [--keep]
#   TIME_LIMIT_S   bound on the whole run inside the chroot (default 5400 s, CI's limit)
#   MIRROR         Debian mirror for debootstrap (default: the one this machine's apt uses)
#   WORK_DIR       where the chroot goes (default /var/tmp); --keep leaves it there afterwards
#   REF            the commit to clone (default HEAD), e.g. an older one to measure its install
#   INSTALL_ONLY=1 stop after scripts/install_deps.sh (time and package counts only)
# Prints, and writes to fresh_machine_<dist>.txt in the current directory: the time of each
# step, the packages in the chroot before and after the install, and the test totals.
set -euo pipefail

dist=${1:-}
keep=0
[ "${2:-}" = "--keep" ] && keep=1
case "$dist" in
  bookworm|trixie) ;;
  *) echo "usage: $0 bookworm|trixie [--keep]" >&2; exit 2 ;;
esac
[ "$(id -u)" -eq 0 ] || { echo "$0: must run as root (debootstrap, chroot, mounts)" >&2; exit 2; }

repo=$(cd "$(dirname "$0")/.." && pwd)
shared=$(cd "$repo/.." && pwd)/shared
time_limit=${TIME_LIMIT_S:-5400}
report=$PWD/fresh_machine_$dist.txt

host_mirror() {
  # The first Debian archive URI this machine's apt is configured with, in either sources format.
  { grep -hE '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null | awk '{print $2}' || true
    grep -hE '^deb ' /etc/apt/sources.list 2>/dev/null | awk '{print $2}' || true; } |
    grep -v -e security -e '^$' | head -n 1 || true
}
mirror=${MIRROR:-$(host_mirror)}
[ -n "$mirror" ] || { echo "$0: no Debian mirror found in /etc/apt; set MIRROR" >&2; exit 2; }

command -v debootstrap >/dev/null || {
  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends debootstrap
}

root=$(mktemp -d "${WORK_DIR:-/var/tmp}/scd_fresh_${dist}_XXXX")
# mktemp makes it 0700: inside the chroot that is "/", which an unprivileged user (the fault tests
# run writers as nobody) could then not even traverse. A real machine's / is 0755.
chmod 0755 "$root"
mounts=()
cleanup() {
  local i
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do
    umount -l "${mounts[$i]}" 2>/dev/null || true
  done
  if [ "$keep" -eq 0 ]; then
    # Only delete when nothing is mounted below the chroot any more, or rm would reach the host.
    if ! grep -q " $root/" /proc/mounts; then rm -rf "$root"; else echo "left $root (still mounted)" >&2; fi
  else
    echo "chroot kept in $root"
  fi
}
trap cleanup EXIT INT TERM

bind() {  # bind SRC DST [ro]
  mkdir -p "$2"
  mount --bind "$1" "$2"
  mounts+=("$2")
  [ "${3:-}" = "ro" ] && mount -o remount,bind,ro "$2"
  return 0
}

now() { date +%s; }
t0=$(now)
echo "== debootstrap --variant=minbase $dist ($mirror) into $root"
debootstrap --variant=minbase --include=make,git,ca-certificates "$dist" "$root" "$mirror" \
  >"$root.debootstrap.log" 2>&1 || { tail -n 20 "$root.debootstrap.log"; exit 1; }
mv "$root.debootstrap.log" "$root/debootstrap.log"
t_boot=$(( $(now) - t0 ))

mount -t proc proc "$root/proc"; mounts+=("$root/proc")
mount -t sysfs sys "$root/sys"; mounts+=("$root/sys")
bind /dev "$root/dev"
bind /dev/pts "$root/dev/pts"
mount -t tmpfs tmpfs "$root/dev/shm"; mounts+=("$root/dev/shm")
cp /etc/resolv.conf "$root/etc/resolv.conf"
# Every installed Debian has /etc/hosts (the installer writes it); bookworm's debootstrap does not,
# and without it "localhost" does not resolve, which every ROS master URI here uses.
[ -e "$root/etc/hosts" ] || printf '127.0.0.1\tlocalhost\n::1\tlocalhost ip6-localhost ip6-loopback\n' >"$root/etc/hosts"

ref=$(git -C "$repo" rev-parse --short "${REF:-HEAD}")
echo "== clean clone of $ref"
git clone -q --no-local "$repo" "$root/root/ci/main"
git -C "$root/root/ci/main" checkout -q "$ref"
[ -d "$shared" ] && bind "$shared" "$root/root/ci/shared" ro

packages_before=$(chroot "$root" dpkg-query -f '${Status}\n' -W | grep -c 'install ok installed')

in_chroot() {  # the environment CI gives .ci/run: CI=true, no stdin, a plain PATH
  timeout --kill-after=30 "$time_limit" chroot "$root" /usr/bin/env -i HOME=/root CI=true \
    TERM=dumb LANG=C.UTF-8 PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    bash -c "cd /root/ci/main && $1" </dev/null
}

t1=$(now)
echo "== scripts/install_deps.sh"
in_chroot "scripts/install_deps.sh" >"$root/install.log" 2>&1 || { tail -n 30 "$root/install.log"; exit 1; }
t_install=$(( $(now) - t1 ))
packages_after=$(chroot "$root" dpkg-query -f '${Status}\n' -W | grep -c 'install ok installed')
if [ "${INSTALL_ONLY:-0}" = "1" ]; then
  echo "install only, commit $ref: debootstrap ${t_boot} s; install_deps.sh ${t_install} s;" \
       "packages $packages_before -> $packages_after ($((packages_after - packages_before)) installed)" | tee "$report"
  exit 0
fi

t2=$(now)
echo "== CI=true bash .ci/run (bounded to ${time_limit} s)"
ci_rc=0
in_chroot "bash .ci/run" >"$root/ci.log" 2>&1 || ci_rc=$?
t_ci=$(( $(now) - t2 ))
totals=$(grep -E '^[0-9]+ passed, [0-9]+ failed' "$root/ci.log" | tail -n 1 || true)
[ "$ci_rc" -eq 0 ] || tail -n 40 "$root/ci.log"

# shellcheck disable=SC1091
os=$(. "$root/etc/os-release" && echo "$PRETTY_NAME, $(cat "$root/etc/debian_version")")
{
  echo "fresh machine: $os, minbase + make git ca-certificates, commit $ref"
  echo "debootstrap: ${t_boot} s; packages before install: $packages_before"
  echo "install_deps.sh: ${t_install} s; packages after: $packages_after ($((packages_after - packages_before)) installed)"
  echo ".ci/run (build + tests): ${t_ci} s, exit $ci_rc; ${totals:-no totals line}"
} | tee "$report"
[ "$keep" -eq 1 ] && cp "$root/ci.log" "$root/install.log" "$(dirname "$report")/" 2>/dev/null || true
exit "$ci_rc"
