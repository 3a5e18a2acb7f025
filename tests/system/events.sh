#!/usr/bin/env bash
# What the multi-host scripts (multihost.sh, mission_hosts.sh) record: a
# timestamped events file, and whether each process ended by itself. Source it
# after setting `out` (the output directory; events go to $out/events.txt).

# events_begin: makes $out and an empty $out/events.txt.
events_begin() {
  mkdir -p "$out" && : >"$out/events.txt"
}

events_now() { date +%s.%N | cut -c1-14; }

# event TEXT...: one line "TIME TEXT" on stdout and in $out/events.txt.
event() { echo "$(events_now) $*" | tee -a "$out/events.txt"; }

# await_end PID NAME SECONDS AFTER: waits up to SECONDS for PID (a child of
# this shell) to end by itself, then records "NAME exited STATUS" and leaves
# STATUS in $ended_status. A process still running then is recorded as such
# ("... s after AFTER ended"), stopped with SIGTERM and the call returns 1.
await_end() {
  local pid=$1 name=$2 seconds=$3 after=$4 k left=0
  for ((k = 0; k < seconds * 10; k++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$pid" 2>/dev/null; then
    event "$name still running $seconds s after $after ended: stopped"
    kill -TERM "$pid" 2>/dev/null
    left=1
  fi
  wait "$pid"
  ended_status=$?
  event "$name exited $ended_status"
  return $left
}

# log_tails FILE...: the last lines of each log on stderr (a failure report).
log_tails() {
  local f
  for f; do
    echo "--- $(basename "$f") (last lines)" >&2
    tail -15 "$f" >&2
  done
}
