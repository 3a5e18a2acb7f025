#!/usr/bin/env bash
# A fielded mission across test hosts in network namespaces (netns.sh): the
# mission process (`swarmrl mission`, no --launch) on h1, `swarmrl uav --id 0`
# on h2 and `--id 1` on h3, each its own host; tests/system/tiny.pbtxt and a
# checkpoint of a one-iteration `swarmrl train --local` made first (the
# operator's machine, outside the test hosts). Domain 68 (no other test uses it).
# Usage: mission_hosts.sh SCENARIO SWARMRL OUT
#   clean   Fast DDS everywhere, 3 episodes, greedy moves; also the
#           `swarmrl rollout --deterministic` log of the same mission, which
#           the mission's log must equal byte for byte
#   mixed   as clean, but UAV 1 on Cyclone DDS (vendors meet over UDP)
#   cut     Fast DDS, 500 episodes; once the mission is under way h3's cable
#           is pulled (`ip link set down` at the switch) and stays down: the
#           mission must lose UAV 1, fly on with UAV 0 and end by itself
#   cut-lease  as cut, but a UAV is never lost by missed deadlines (1000 of
#           them): only the lease of UAV 1's health can lose it
# Leaves in OUT: mission.jsonl, [rollout.jsonl], mission.log, uav0.log,
# uav1.log (stderr lines prefixed with the time they were written),
# events.txt (timestamped). Exit 0 when the mission ended by itself with
# status 0 in time and each UAV process ended by itself within 10 s after it
# (their statuses are in events.txt: a cut-off UAV ends with 1 once it has
# heard no mission state for as long as the mission takes to lose it).
# Namespaces are always removed (trap).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
# shellcheck source=netns.sh
source "$here/netns.sh"
# shellcheck source=events.sh
source "$here/events.sh"

scenario=${1:?usage: mission_hosts.sh clean|mixed|cut|cut-lease SWARMRL OUT}
swarmrl=${2:?swarmrl binary}
out=${3:?output directory}
events_begin
netns_begin
config="$here/tiny.pbtxt"
mission="mission-hosts-$scenario-$$"
# stamp: each input line prefixed with the time it arrived.
stamp() { while IFS= read -r line; do echo "$(events_now) $line"; done; }

rm -rf "$out/runs"
"$swarmrl" train --local --config "$config" --runs-dir "$out/runs" --run ckpt \
  --set trainer.iterations=1 --set trainer.eval_episodes=0 >"$out/train.log" 2>&1 ||
  { cat "$out/train.log" >&2; exit 1; }
checkpoint="$out/runs/ckpt/checkpoints/latest.ckpt"
event "checkpoint $checkpoint"

limit=60 # seconds any process may run
episodes=3
sets=(--set mission.join_timeout_s=30)
uav_vendor=(fastdds fastdds)
case "$scenario" in
  clean) ;;
  mixed) uav_vendor=(fastdds cyclonedds) ;;
  cut | cut-lease)
    episodes=500
    # Either rule may lose UAV 1: its health's lease (tiny.pbtxt: 2 s) or 4
    # missed deadlines of 0.5 s; in cut-lease only the lease.
    misses=4
    [ "$scenario" = cut-lease ] && misses=1000
    sets+=(--set mission.command_deadline_s=0.5 --set mission.lost_after_missed=$misses)
    ;;
  *)
    echo "mission_hosts: unknown scenario '$scenario'" >&2
    exit 2
    ;;
esac
common=(--config "$config" --mission "$mission" --domain 68 --seed 5 --deterministic "${sets[@]}")

netns_up "$P" 3 || exit 1
if [ $episodes = 3 ]; then
  "$swarmrl" rollout --config "$config" --policy "checkpoint:$checkpoint" --deterministic \
    --episodes $episodes --seed 5 "${sets[@]}" --log "$out/rollout.jsonl" >"$out/rollout.log" 2>&1 ||
    { cat "$out/rollout.log" >&2; exit 1; }
fi

netns_exec "$P" 1 timeout $limit "$swarmrl" mission "${common[@]}" --transport fastdds \
  --episodes $episodes --log "$out/mission.jsonl" > >(stamp >"$out/mission.log") 2>&1 &
mission_pid=$!
event "mission on h1 $(netns_addr 1) (fastdds), $episodes episode(s)"
for i in 0 1; do
  netns_exec "$P" $((i + 2)) timeout $limit "$swarmrl" uav "${common[@]}" --id $i \
    --transport "${uav_vendor[i]}" --checkpoint "$checkpoint" > >(stamp >"$out/uav$i.log") 2>&1 &
  eval "uav$i=\$!"
  event "uav $i on h$((i + 2)) $(netns_addr $((i + 2))) (${uav_vendor[i]})"
done

if [ $episodes = 500 ]; then
  # Under way: the (buffered) episode log has reached the disk, i.e. several
  # episodes were flown by both UAVs.
  for ((k = 0; k < 600; k++)); do
    [ "$(stat -c %s "$out/mission.jsonl" 2>/dev/null || echo 0)" -ge 16384 ] && break
    kill -0 $mission_pid 2>/dev/null || break
    sleep 0.05
  done
  event "mission under way: log $(stat -c %s "$out/mission.jsonl" 2>/dev/null || echo 0) bytes"
  netns_cable "$P" 3 down
  event "cut: h3 (uav 1) cable down"
fi

# The mission's `finished` state ends the UAVs it reaches (a cut-off one
# stops by itself when it hears no state): give them time after it.
fail=0
await_end $mission_pid mission $limit "the start" || fail=1
[ "$ended_status" -eq 0 ] || fail=1
await_end "$uav0" "uav 0" 10 "the mission" || fail=1
await_end "$uav1" "uav 1" 10 "the mission" || fail=1
sleep 0.1 # the stamp readers write their last lines
[ $fail -eq 0 ] || log_tails "$out/mission.log" "$out/uav0.log" "$out/uav1.log"
exit $fail
