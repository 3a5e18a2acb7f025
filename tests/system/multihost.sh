#!/usr/bin/env bash
# Distributed training across test hosts in network namespaces (netns.sh):
# the learner on h1, actors 0 and 1 on h2 and h3, over Fast DDS.
# Usage: multihost.sh SCENARIO SWARMRL OUT
#   multicast   simple (multicast) discovery; tests/system/tiny.pbtxt, 3 iterations
#   discovery   a network without multicast: first a control run without a
#               server (nobody meets; the learner's timeout ends it), then the
#               Fast DDS Discovery Server (`fastdds discovery`) on h4, everyone its client
#   cyclone-peers  a network without multicast, Cyclone DDS with static
#               peers (CYCLONEDDS_URI) instead of discovery by multicast
#   partition   multicast network; h3's cable is pulled for 6 s while
#               training runs (a time budget, not an iteration count), then
#               plugged back: actor 1 must rejoin and training must end by itself
#   late-link   multicast network; the learner starts on h1 while h1's cable
#               is out, which is plugged in 4 s later, then the actors start:
#               the learner must wait for its link and then train (a DDS
#               participant made without a link never meets the others)
#   secure      multicast network, DDS-Security: `swarmrl security init --hosts
#               h1,h2,h3` on the operator's side, each host sees only its own
#               bundle (NETNS_KEYS, netns.sh) and runs with --security on it
#   secure-peers  a network without multicast, DDS-Security as in `secure`,
#               over Cyclone DDS static peers (as in cyclone-peers): the setup
#               for a secured swarm without multicast, since Fast DDS 2.9.1
#               has no secure Discovery Server; first a secured learner given
#               --discovery-server on h1 (refused: exit 1, one message)
# Leaves in OUT: runs/<run>/ (progress.csv, ...), learner.log, actor0.log,
# actor1.log, [discovery.log], events.txt. Exit 0 when every process ended by
# itself with status 0 in time. Namespaces are always removed (trap).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
# shellcheck source=netns.sh
source "$here/netns.sh"
# shellcheck source=events.sh
source "$here/events.sh"

scenario=${1:?usage: multihost.sh multicast|discovery|cyclone-peers|partition|late-link|secure|secure-peers SWARMRL OUT}
swarmrl=${2:?swarmrl binary}
out=${3:?output directory}
events_begin
config="$here/tiny.pbtxt"
run="multihost-$scenario"
netns_begin
# rows_of CSV: data rows of a progress.csv (0 when there is none)
rows_of() { if [ -f "$1" ]; then echo $(($(wc -l <"$1") - 1)); else echo 0; fi; }

common=(--config "$config" --run "$run")
net_flags=()
learner_sets=()
actor_security=() # actor K: "${actor_security[@]}" + its host's bundle
limit=90 # seconds the whole run may take

# Cyclone DDS on a network without multicast: static peers (h1..h3) instead.
cyclone_static_peers() {
  export SWARMRL_TRANSPORT=cyclonedds
  export CYCLONEDDS_URI="<CycloneDDS><Domain><General><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"$(netns_addr 1)\"/><Peer address=\"$(netns_addr 2)\"/><Peer address=\"$(netns_addr 3)\"/></Peers></Discovery></Domain></CycloneDDS>"
  event "cyclonedds with static peers $(netns_addr 1) $(netns_addr 2) $(netns_addr 3)"
}

# DDS-Security: the operator's machine (outside the test hosts) makes the keys
# and one bundle per host; each host sees only its own (NETNS_KEYS).
secure_bundles() {
  "$swarmrl" security init --dir "$out/keys" --actors 2 --hosts h1,h2,h3 >"$out/security-init.log" 2>&1 ||
    { cat "$out/security-init.log" >&2; exit 1; }
  export NETNS_KEYS="$out/keys"
  for k in 1 2 3; do
    event "h$k keys: $(netns_exec "$P" $k find "$out/keys" -name '*key*.pem' | sed "s|^$out/keys/||" | sort | tr '\n' ' ')"
  done
  learner_sets=(--security "$out/keys/hosts/h1")
  actor_security=(--security "$out/keys/hosts/h")
}

case "$scenario" in
  multicast)
    netns_up "$P" 3 || exit 1
    ;;
  discovery)
    netns_up "$P" 4 --no-multicast || exit 1
    # Control: without the server nobody meets on this network (the learner
    # waits for its actors until the timeout ends it).
    netns_exec "$P" 1 timeout 6 "$swarmrl" learner "${common[@]}" --runs-dir "$out/control-runs" --quiet \
      >"$out/control-learner.log" 2>&1 &
    control=$!
    for a in 0 1; do
      netns_exec "$P" $((a + 2)) timeout 6 "$swarmrl" actor "${common[@]}" --actor-id $a >/dev/null 2>&1 &
    done
    wait $control
    event "control without discovery server: learner exit $? after" \
      "$(rows_of "$out/control-runs/$run/progress.csv") iterations"
    wait
    # By name, as in compose (ROS_DISCOVERY_SERVER=discovery:11811).
    netns_name "$P" discovery 4
    net_flags=(--discovery-server discovery:11811)
    netns_exec "$P" 4 timeout $((limit + 10)) fastdds discovery -i 0 -l "$(netns_addr 4)" -p 11811 \
      >"$out/discovery.log" 2>&1 &
    event "discovery server on h4 $(netns_addr 4):11811, clients use discovery:11811"
    ;;
  cyclone-peers)
    netns_up "$P" 3 --no-multicast || exit 1
    cyclone_static_peers
    ;;
  partition)
    netns_up "$P" 3 || exit 1
    # Train for a time, not a count: the partition must fall inside training.
    learner_sets=(--set trainer.iterations=0 --set trainer.time_budget_s=20)
    ;;
  late-link)
    netns_up "$P" 3 || exit 1
    netns_cable "$P" 1 down
    event "h1 cable down before the learner starts"
    ;;
  secure)
    netns_up "$P" 3 || exit 1
    secure_bundles
    ;;
  secure-peers)
    netns_up "$P" 3 --no-multicast || exit 1
    secure_bundles
    # Fast DDS's Discovery Server is refused with security, before anything starts.
    netns_exec "$P" 1 timeout 10 "$swarmrl" learner "${common[@]}" --runs-dir "$out/refused-runs" \
      --discovery-server "$(netns_addr 4):11811" "${learner_sets[@]}" >"$out/refused-learner.log" 2>&1
    refused=$?
    event "secured learner with --discovery-server: exit $refused, $(wc -l <"$out/refused-learner.log") line(s):" \
      "$(cut -c1-120 "$out/refused-learner.log" | head -1)"
    cyclone_static_peers
    ;;
  *)
    echo "multihost: unknown scenario '$scenario'" >&2
    exit 2
    ;;
esac

netns_exec "$P" 1 timeout $limit "$swarmrl" learner "${common[@]}" --runs-dir "$out/runs" --quiet \
  "${learner_sets[@]}" "${net_flags[@]}" >"$out/learner.log" 2>&1 &
learner=$!
event "learner on h1 $(netns_addr 1)"
if [ "$scenario" = late-link ]; then
  sleep 4
  netns_cable "$P" 1 up
  event "h1 cable up"
fi
for a in 0 1; do
  security=()
  [ ${#actor_security[@]} -gt 0 ] && security=("${actor_security[0]}" "${actor_security[1]}$((a + 2))")
  netns_exec "$P" $((a + 2)) timeout $limit "$swarmrl" actor "${common[@]}" --actor-id $a "${net_flags[@]}" \
    "${security[@]}" >"$out/actor$a.log" 2>&1 &
  eval "actor$a=\$!"
  event "actor $a on h$((a + 2)) $(netns_addr $((a + 2)))"
done

if [ "$scenario" = secure ] || [ "$scenario" = secure-peers ]; then
  # An outsider on h3 without credentials: were security off, it would join as
  # a third actor (alive_actors 3); secured, the learner never matches it.
  netns_exec "$P" 3 timeout $limit "$swarmrl" actor "${common[@]}" --actor-id 2 >"$out/outsider.log" 2>&1 &
  outsider=$!
  event "outsider actor 2 on h3 without --security"
fi

progress="$out/runs/$run/progress.csv"
rows() { rows_of "$progress"; }
if [ "$scenario" = partition ]; then
  # Pull h3's cable once training is under way, plug it back after 6 s.
  for ((i = 0; i < 400 && $(rows) < 2; i++)); do sleep 0.1; done
  event "training under way: $(rows) iterations"
  netns_cable "$P" 3 down
  event "partition: h3 (actor 1) cable down"
  sleep 6
  netns_cable "$P" 3 up
  event "partition healed: h3 cable up after $(rows) iterations"
fi

fail=0
wait $learner
status=$?
event "learner exited $status after $(rows) iterations"
[ $status -eq 0 ] || fail=1
for a in 0 1; do
  pid_var="actor$a"
  # The learner's stop command ends the actors; give them a few seconds.
  await_end "${!pid_var}" "actor $a" 10 "the learner" || fail=1
  [ "$ended_status" -eq 0 ] || fail=1
done
if [ -n "${outsider:-}" ]; then
  kill -TERM "$outsider" 2>/dev/null
  wait "$outsider"
  event "outsider stopped"
fi
[ $fail -eq 0 ] || log_tails "$out/learner.log" "$out/actor0.log" "$out/actor1.log"
exit $fail
