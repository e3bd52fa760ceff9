# Sourced by the fault tests' drivers (bash): processes started each in a
# process group of its own and always stopped, whatever happens to the
# driver (an error, SIGINT or SIGTERM from ctest, a process that hangs).
#
#   start NAME LOG CMD...   starts CMD in the background (after any prefix
#                           such as `ip netns exec NS`), logs to LOG; its pid
#                           in PIDS[NAME]
#   run NAME LOG SECONDS CMD...
#                           starts CMD as start does and waits for it, at most
#                           SECONDS (then stops it); returns its exit status,
#                           124 when it ran out of time
#   stop NAME [SIG]         SIG (TERM) to NAME's group, then KILL after
#                           $STOP_GRACE_S; returns its exit status
#   stop_all                stop every process still running (the EXIT trap)

declare -A PIDS=()
STOP_GRACE_S=${STOP_GRACE_S:-5}

start() {
  local name=$1 log=$2
  shift 2
  # setsid: a group of its own, so that stop reaches whatever it starts;
  # the driver's background job is not a group leader, so setsid execs in
  # place and $! is the program's pid (and its group's id).
  setsid "$@" >"$log" 2>&1 </dev/null &
  PIDS[$name]=$!
  echo "started $name (pid ${PIDS[$name]}): $*"
}

running() {
  local pid=${PIDS[$1]:-}
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null
}

# The driver waits in short sleeps rather than on the process, so that a
# SIGINT or SIGTERM to the driver runs its trap at once (bash runs a trap
# only once the foreground command has ended).
run() {
  local name=$1 log=$2 seconds=$3 rc=0
  shift 3
  start "$name" "$log" "$@"
  local pid=${PIDS[$name]} deadline=$((SECONDS + seconds))
  while kill -0 "$pid" 2>/dev/null; do
    if [ "$SECONDS" -ge "$deadline" ]; then
      echo "$name still running after $seconds s: stopped"
      stop "$name" || true
      return 124
    fi
    sleep 0.2
  done
  wait "$pid" 2>/dev/null || rc=$?
  unset "PIDS[$name]"
  return $rc
}

stop() {
  local name=$1 sig=${2:-TERM} pid=${PIDS[$1]:-} rc=0 waited=0
  [ -n "$pid" ] || return 0
  kill -"$sig" -- "-$pid" 2>/dev/null || true
  while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt $((STOP_GRACE_S * 10)) ]; do
    sleep 0.1
    waited=$((waited + 1))
  done
  if kill -0 "$pid" 2>/dev/null; then
    echo "$name ignored SIG$sig for ${STOP_GRACE_S} s: killed"
    kill -KILL -- "-$pid" 2>/dev/null || true
  fi
  wait "$pid" 2>/dev/null || rc=$?
  unset "PIDS[$name]"
  return $rc
}

stop_all() {
  local name
  for name in "${!PIDS[@]}"; do stop "$name" || true; done
}
