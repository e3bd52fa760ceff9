#!/usr/bin/env bash
# The squat over a lossy link: wbc-sim (real time) on bus A, wbcd on bus B,
# wbc-relay between them dropping a fraction of the states and commands at
# random, and wbc-scenario attached on bus A running squat_attached.yaml
# (the squat's with_torque_limits run). Passes when the scenario's checks
# pass (the legs within 20 N m among them) and the relay's summary shows
# the fraction asked, within 2 points, dropped of STATE and of COMMAND.
#
#   relay_squat_test.sh BUILD_DIR OUT_DIR [DROP] [PORT_A] [PORT_B]
#
# Every process is stopped by the driver within a bound: the scenario after
# 150 s, the others by SIGTERM then SIGKILL (processes.sh), also when
# the driver is interrupted.
set -euo pipefail

build=$1 out=$2 drop=${3:-0.1} port_a=${4:-7795} port_b=${5:-7796}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/processes.sh"
trap stop_all EXIT
trap 'exit 130' INT TERM

url_a="udpm://239.255.76.67:${port_a}?ttl=0"
url_b="udpm://239.255.76.67:${port_b}?ttl=0"
rm -rf "$out" && mkdir -p "$out"
echo "load: $(uptime)"
t0=$(date +%s.%N)

start wbcd "$out/wbcd.log" "$build/daemon/wbcd" \
  --stack "$here/../../controllers/config/coman_squat.yaml" --lcm-url "$url_b"
start relay "$out/relay.log" "$build/inject/wbc-relay" --robot-url "$url_a" \
  --controller-url "$url_b" --drop "$drop" --drop-channels STATE,COMMAND --seed 1
sleep 2  # wbcd loads the robot and listens before the first state
start sim "$out/sim.log" "$build/sim/wbc-sim" --realtime --lcm-url "$url_a"
sleep 1
for p in wbcd relay sim; do
  running "$p" || { echo "FAIL: $p exited at start-up:"; cat "$out/$p.log"; exit 1; }
done

rc=0
run scenario "$out/scenario.log" 150 "$build/scenario/wbc-scenario" run \
  "$here/squat_attached.yaml" --lcm-url "$url_a" --out "$out/scenario" || rc=$?
cat "$out/scenario.log"
echo "wbc-scenario exit status $rc"
python3 "$here/command_lag.py" "$out/scenario" with_torque_limits || true
echo "load after the run: $(uptime)"

# The sim first, so that the relay's and wbcd's summaries count the same
# states (wbcd's one stale period in its summary is this stop).
stop sim || true
# Its memory does not grow with the traffic: the peak resident size.
grep -h VmHWM "/proc/${PIDS[relay]}/status" | sed 's/^/wbc-relay /' || true
stop relay || true
stop wbcd || true
echo "--- wbc-relay"; cat "$out/relay.log"
echo "--- wbcd (stderr events, summary)"; tail -n 30 "$out/wbcd.log"
echo "--- wbc-sim"; tail -n 5 "$out/sim.log"
echo "wall time $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"

# The fraction dropped of each drop channel, within 0.02 of the asked one
# (binomial over thousands of messages: a standard deviation of about 0.004).
for channel in WBC_STATE WBC_COMMAND; do
  line=$(grep "^wbc-relay: $channel " "$out/relay.log" || true)
  fraction=$(sed -n 's/.*dropped_fraction=\([0-9.]*\).*/\1/p' <<<"$line")
  if [ -z "$fraction" ]; then
    echo "FAIL: no summary line for $channel"
    rc=1
  elif ! awk -v f="$fraction" -v d="$drop" 'BEGIN { exit !(f >= d - 0.02 && f <= d + 0.02) }'; then
    echo "FAIL: $channel dropped fraction $fraction, asked $drop"
    rc=1
  fi
done
[ "$rc" -eq 0 ] && echo "PASS" || echo "FAIL (exit status $rc)"
exit "$rc"
