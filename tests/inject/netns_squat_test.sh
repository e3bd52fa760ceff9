#!/usr/bin/env bash
# The squat on two hosts: wbc-sim (real time) and wbc-scenario attached to
# it in one network namespace, wbcd in another, joined by a veth pair, over
# UDP multicast with ttl=1 (one hop) and a multicast route on each side.
# Passes when squat_attached.yaml's checks pass. Exits 77 (ctest's
# SKIP_RETURN_CODE), saying why, where namespaces cannot be made or used: not
# root (or no CAP_NET_ADMIN), no `ip`, a kernel that refuses, or a chroot or
# container where `ip netns exec` cannot mount.
#
#   netns_squat_test.sh BUILD_DIR OUT_DIR [PORT]
#
# The namespaces are named after the driver's pid and always deleted at
# exit; every process is stopped within a bound (processes.sh).
set -euo pipefail

build=$1 out=$2 port=${3:-7799}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/processes.sh"

skip() {
  echo "SKIP: $*"
  exit 77
}
command -v ip >/dev/null || skip "no 'ip' command (Debian: apt-get install iproute2)"

robot_ns="wbc-robot-$$" controller_ns="wbc-controller-$$"
robot_if="wbcr$$" controller_if="wbcc$$"  # at most 15 characters
cleanup() {
  stop_all
  ip netns del "$robot_ns" 2>/dev/null || true
  ip netns del "$controller_ns" 2>/dev/null || true
  ip link del "$robot_if" 2>/dev/null || true  # still here if moving it failed
}
trap cleanup EXIT
trap 'exit 130' INT TERM

err=$(ip netns add "$robot_ns" 2>&1) ||
  skip "cannot create a network namespace (it needs root or CAP_NET_ADMIN; uid $(id -u)): $err"
ip netns add "$controller_ns"
# Running in one needs mounts of its own too (a chroot or a container
# without CAP_SYS_ADMIN refuses: "mount --make-rslave /" failed).
err=$(ip netns exec "$robot_ns" true 2>&1) ||
  skip "cannot run a program in a network namespace: $err"
err=$(ip link add "$robot_if" type veth peer name "$controller_if" 2>&1) ||
  skip "cannot create a veth pair: $err"
ip link set "$robot_if" netns "$robot_ns"
ip link set "$controller_if" netns "$controller_ns"
setup_side() {  # NAMESPACE INTERFACE ADDRESS
  ip -n "$1" link set lo up
  ip -n "$1" addr add "$3/24" dev "$2"
  ip -n "$1" link set "$2" multicast on
  ip -n "$1" link set "$2" up
  ip -n "$1" route add 224.0.0.0/4 dev "$2"
}
setup_side "$robot_ns" "$robot_if" 10.77.99.1
setup_side "$controller_ns" "$controller_if" 10.77.99.2
in_robot=(ip netns exec "$robot_ns")
in_controller=(ip netns exec "$controller_ns")

url="udpm://239.255.76.67:${port}?ttl=1"
rm -rf "$out" && mkdir -p "$out"
echo "load: $(uptime)"
echo "namespaces $robot_ns ($robot_if 10.77.99.1) and $controller_ns ($controller_if 10.77.99.2), $url"

start wbcd "$out/wbcd.log" "${in_controller[@]}" "$build/daemon/wbcd" \
  --stack "$here/../../controllers/config/coman_squat.yaml" --lcm-url "$url"
sleep 2  # wbcd loads the robot and listens before the first state
start sim "$out/sim.log" "${in_robot[@]}" "$build/sim/wbc-sim" --realtime --lcm-url "$url"
sleep 1
for p in wbcd sim; do
  running "$p" || { echo "FAIL: $p exited at start-up:"; cat "$out/$p.log"; exit 1; }
done

rc=0
run scenario "$out/scenario.log" 150 "${in_robot[@]}" "$build/scenario/wbc-scenario" run \
  "$here/squat_attached.yaml" --lcm-url "$url" --out "$out/scenario" || rc=$?
cat "$out/scenario.log"
echo "wbc-scenario exit status $rc"
python3 "$here/command_lag.py" "$out/scenario" with_torque_limits || true
echo "load after the run: $(uptime)"
stop sim || true
stop wbcd || true
echo "--- wbcd (stderr events, summary)"; tail -n 30 "$out/wbcd.log"
echo "--- wbc-sim"; tail -n 5 "$out/sim.log"
# What crossed the link: the veth's counters seen from the robot's side.
"${in_robot[@]}" ip -s link show "$robot_if" | sed 's/^/  /'
[ "$rc" -eq 0 ] && echo "PASS" || echo "FAIL (exit status $rc)"
exit "$rc"
