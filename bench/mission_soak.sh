#!/usr/bin/env bash
# A chaos soak of fielded missions (issue 30; docs/missions.md): the mission
# process (`swarmrl mission`, no --launch) on test host h1 and one `swarmrl
# uav` process per UAV spread over h2..h5 (network namespaces,
# tests/system/netns.sh), flying missions back to back for --minutes while a
# seeded chaos schedule kills and cuts, then checks what must hold.
#
#   bench/mission_soak.sh --checkpoint PATH [--minutes M] [options]
#     --minutes M       wall time of the chaos (default 60)
#     --uavs N          UAV processes, env.num_uavs (default 16)
#     --transport V     every process's DDS vendor: fastdds | cyclonedds
#                       (default fastdds)
#     --checkpoint PATH the policy the UAVs fly (one that flies N UAVs: a
#                       LOCAL-observation one, e.g. trained on configs/swarm.pbtxt)
#     --config FILE     default configs/swarm.pbtxt (with env.num_uavs=N)
#     --seed S          the chaos schedule's seed, and the missions' seeds
#                       (mission process K flies seed S*1000+K; default 1)
#     --episodes E      episodes per mission process (default 20)
#     --out DIR         default runs/mission-soak-<time>
#     --pace K          faults K times as often (default 1)
# Each mission process flies E episodes with its own --log
# (OUT/missions/mK.jsonl) and exits; its supervisor loop then starts the
# next with the next seed. Each UAV's supervisor loop restarts it whenever it
# ends (it ends with 0 when its mission finishes, 1 when its mission is gone
# or lost it, 137 when killed), so it joins the next mission process.
# Faults (none in the last tenth), each written to OUT/chaos.tsv:
#   a UAV process SIGKILLed (every 30-90 s; restarted, it is refused for the
#   rest of that mission process and joins the next), a host's link down for
#   5-60 s (every 120-480 s; h1 is the mission's), the mission process
#   SIGKILLed (every 300-900 s; its log is cut). A watchdog SIGKILLs a
#   mission whose log has not grown for SOAK_WATCHDOG_S (90) s: a HANG.
# At the end the last mission may finish (up to 180 s), else it gets SIGTERM;
# then a closing mission of one episode that every UAV joins and ends with.
# Checks, each printed ok/FAIL with figures:
#   no hang (watchdog), every mission process ended (by itself, a join
#   timeout, or killed by the schedule); every UAV alive when its mission was
#   killed stopped by itself within 20 s, and none had to be killed at the
#   end; every mission log replays exactly (`swarmrl replay`; a killed
#   mission's cut last episode is reported, not failed); the episodes
#   completed (COMPLETE), and of them with at least one UAV lost (completed
#   by survivors). Last line `mission-soak: PASS ...` or `FAIL ...`; exit 0 on PASS.
set -uo pipefail
# shellcheck source=soak_lib.sh
source "$(dirname "$0")/soak_lib.sh" 41

minutes=60 uavs=16 transport=fastdds checkpoint="" config="$root/configs/swarm.pbtxt"
seed=1 episodes=20 out="" pace=1
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage ;;
    --minutes) [ $# -ge 2 ] || die "--minutes needs a value"; minutes=$2; shift ;;
    --uavs) [ $# -ge 2 ] || die "--uavs needs a value"; uavs=$2; shift ;;
    --transport) [ $# -ge 2 ] || die "--transport needs a value"; transport=$2; shift ;;
    --checkpoint) [ $# -ge 2 ] || die "--checkpoint needs a value"; checkpoint=$2; shift ;;
    --config) [ $# -ge 2 ] || die "--config needs a value"; config=$2; shift ;;
    --seed) [ $# -ge 2 ] || die "--seed needs a value"; seed=$2; shift ;;
    --episodes) [ $# -ge 2 ] || die "--episodes needs a value"; episodes=$2; shift ;;
    --out) [ $# -ge 2 ] || die "--out needs a value"; out=$2; shift ;;
    --pace) [ $# -ge 2 ] || die "--pace needs a value"; pace=$2; shift ;;
    *) die "unknown argument '$1' (--help lists them)" ;;
  esac
  shift
done
[[ "$minutes" =~ ^[0-9]+$ ]] && [ "$minutes" -ge 1 ] || die "--minutes '$minutes': expected a whole number >= 1"
[[ "$uavs" =~ ^[0-9]+$ ]] && [ "$uavs" -ge 1 ] && [ "$uavs" -le 64 ] || die "--uavs '$uavs': expected 1..64"
[[ "$seed" =~ ^[0-9]+$ ]] || die "--seed '$seed': expected a whole number"
[[ "$episodes" =~ ^[0-9]+$ ]] && [ "$episodes" -ge 1 ] || die "--episodes '$episodes': expected a whole number >= 1"
[[ "$pace" =~ ^[0-9]+$ ]] && [ "$pace" -ge 1 ] || die "--pace '$pace': expected a whole number >= 1"
case "$transport" in fastdds | cyclonedds) ;; *) die "--transport '$transport': expected fastdds or cyclonedds" ;; esac
[ -f "$config" ] || die "--config '$config' is not a file"
[ -n "$checkpoint" ] || die "--checkpoint PATH is required (a policy that flies $uavs UAVs)"
[ -f "$checkpoint" ] || die "--checkpoint '$checkpoint' is not a file"
[ -x "$swarmrl" ] || die "no swarmrl binary at $swarmrl (make build, or SWARMRL=...)"
[ "$(id -u)" = 0 ] || die "needs root (network namespaces)"
command -v ip >/dev/null || die "needs ip (iproute2) for the test hosts"
config=$(realpath "$config") checkpoint=$(realpath "$checkpoint")
sets=(--set "env.num_uavs=$uavs")
# The config must take N UAVs before anything starts (it names the field if not).
"$swarmrl" rollout --config "$config" "${sets[@]}" --policy random --episodes 1 --log /dev/null \
  >/dev/null 2>"/tmp/mission_soak_config.$$" || { cat "/tmp/mission_soak_config.$$" >&2; rm -f "/tmp/mission_soak_config.$$"; die "--config with $uavs UAVs is not usable"; }
rm -f "/tmp/mission_soak_config.$$"
out=${out:-$root/runs/mission-soak-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$out/missions" "$out/pids" || die "cannot make $out"
out=$(realpath "$out")
budget=$((minutes * 60))
watchdog=${SOAK_WATCHDOG_S:-90}
domain=${SOAK_DOMAIN:-72}
name="soak$$"
t0=$(date +%s)
now() { echo $(($(date +%s) - t0)); }
note() { echo "[mission-soak $(date +%H:%M:%S)] $*" | tee -a "$out/soak.log"; }
chaos() { printf '%s\t%s\n' "$(now)" "$*" >>"$out/chaos.tsv"; note "chaos: $*"; }
printf 'time_s\tfault\n' >"$out/chaos.tsv"
printf 'time_s\tprocess\tevent\n' >"$out/events.tsv"
printf 'mission\tseed\tstart_s\tend_s\texit\n' >"$out/missions.tsv"
: >"$out/soak.log"
event() { printf '%s\t%s\t%s\n' "$(now)" "$1" "$2" >>"$out/events.tsv"; }

uav_hosts=$((uavs < 4 ? uavs : 4))  # h2 .. h(1+uav_hosts)
host_of() { echo $((2 + $1 % uav_hosts)); }
cleanup() {
  touch "$out/stop"
  for f in "$out"/pids/*.pid; do [ -f "$f" ] && kill -KILL "$(cat "$f")" 2>/dev/null; done
  jobs -p | xargs -r kill -TERM 2>/dev/null
  sleep 1
  netns_down "$P"
}
P=$(netns_prefix)
trap cleanup EXIT
trap 'exit 130' INT TERM
netns_sweep
netns_up "$P" $((1 + uav_hosts)) || die "cannot make the test hosts"
rm -f "$out/stop"

common=(--config "$config" "${sets[@]}" --mission "$name" --domain "$domain" --transport "$transport")
# run_on HOST PIDFILE CMD...: CMD on the host, its own pid (not the namespace
# wrapper's) in PIDFILE while it runs; returns its exit status.
run_on() {
  local host=$1 pidfile=$2
  shift 2
  netns_exec "$P" "$host" sh -c 'echo $$ > "$0"; exec "$@"' "$pidfile" "$@"
}
# UAV I, restarted whenever it ends until OUT/stop exists.
supervise_uav() {
  local i=$1 rc
  while [ ! -f "$out/stop" ]; do
    event "uav$i" started
    echo "=== $(now) s: start" >>"$out/uav$i.log"
    run_on "$(host_of "$i")" "$out/pids/uav$i.pid" "$swarmrl" uav "${common[@]}" --id "$i" \
      --checkpoint "$checkpoint" --seed "$seed" >>"$out/uav$i.log" 2>&1
    rc=$?
    rm -f "$out/pids/uav$i.pid"
    event "uav$i" "exited $rc"
    [ -f "$out/stop" ] || sleep 3
  done
}
# Mission processes one after another, each with the next seed and its own
# log. Once OUT/closing exists the next one is the last: one episode, so
# that every UAV still waiting for a mission gets one and ends with it.
supervise_mission() {
  local k=0 rc start n final
  while [ ! -f "$out/stop" ]; do
    k=$((k + 1))
    start=$(now) n=$episodes final=0
    [ -f "$out/closing" ] && n=1 final=1
    echo "$k" >"$out/current_mission"
    event "mission$k" "started$([ $final = 1 ] && echo " (closing)")"
    echo "=== $(now) s: mission $k, seed $((seed * 1000 + k)), $n episode(s)" >>"$out/mission.log"
    run_on 1 "$out/pids/mission.pid" "$swarmrl" mission "${common[@]}" --episodes "$n" \
      --seed $((seed * 1000 + k)) --log "$out/missions/m$k.jsonl" >>"$out/mission.log" 2>&1
    rc=$?
    rm -f "$out/pids/mission.pid"
    event "mission$k" "exited $rc"
    printf '%s\t%s\t%s\t%s\t%s\n' "$k" $((seed * 1000 + k)) "$start" "$(now)" "$rc" >>"$out/missions.tsv"
    if [ $final = 1 ]; then
      touch "$out/stop"  # the UAVs are not restarted after the closing mission
      return
    fi
    sleep 1
  done
}
for ((i = 0; i < uavs; i++)); do supervise_uav "$i" & done
supervise_mission &
mission_loop=$!
note "started: mission on h1, $uavs UAVs on h2..h$((1 + uav_hosts)) ($transport), $episodes episodes" \
  "per mission process; $minutes min, chaos seed $seed, pace $pace"

# --- the chaos schedule
RANDOM=$seed
between() { echo $(($1 + RANDOM % ($2 - $1 + 1))); }
every() { echo $(((($1 + RANDOM % ($2 - $1 + 1)) + pace - 1) / pace)); }
quiet_after=$((budget * 9 / 10))
next_uav=$(every 30 90) next_link=$(every 120 480) next_mission=$(every 300 900)
link_host=0 link_until=0 hangs=0
last_size=-1 last_growth=0 watched=0
while [ "$(now)" -lt "$budget" ]; do
  t=$(now)
  # Watchdog: the current mission's log must grow (it is buffered: a few steps a write).
  k=$(cat "$out/current_mission" 2>/dev/null || echo 0)
  size=$(stat -c %s "$out/missions/m$k.jsonl" 2>/dev/null || echo 0)
  if [ "$k" != "$watched" ] || [ "$size" != "$last_size" ]; then
    watched=$k last_size=$size last_growth=$t
  elif [ $((t - last_growth)) -ge "$watchdog" ] && [ -f "$out/pids/mission.pid" ]; then
    chaos "HANG mission$k: its log has not grown for $((t - last_growth)) s; SIGKILL"
    kill -KILL "$(cat "$out/pids/mission.pid")" 2>/dev/null
    hangs=$((hangs + 1)) last_growth=$t
  fi
  if [ "$link_host" != 0 ] && [ "$t" -ge "$link_until" ]; then
    netns_cable "$P" "$link_host" up && chaos "link_up h$link_host"
    link_host=0
  fi
  if [ "$t" -lt $quiet_after ]; then
    if [ "$t" -ge "$next_uav" ]; then
      i=$((RANDOM % uavs))
      if [ -f "$out/pids/uav$i.pid" ] && kill -KILL "$(cat "$out/pids/uav$i.pid")" 2>/dev/null; then
        chaos "uav_kill uav$i"
      fi
      next_uav=$((t + $(every 30 90)))
    fi
    if [ "$t" -ge "$next_link" ] && [ "$link_host" = 0 ]; then
      link_host=$(between 1 $((1 + uav_hosts)))
      d=$(between 5 60)
      link_until=$((t + d))
      netns_cable "$P" "$link_host" down && chaos "link_down h$link_host ${d}s"
      next_link=$((t + $(every 120 480)))
    fi
    if [ "$t" -ge "$next_mission" ]; then
      if [ -f "$out/pids/mission.pid" ] && kill -KILL "$(cat "$out/pids/mission.pid")" 2>/dev/null; then
        chaos "mission_kill mission$k"
      fi
      next_mission=$((t + $(every 300 900)))
    fi
  fi
  sleep 1
done
[ "$link_host" != 0 ] && netns_cable "$P" "$link_host" up && chaos "link_up h$link_host"
# The end: the mission flying may finish (up to 180 s, else SIGTERM); then
# one closing mission of one episode, which every UAV joins and ends with.
touch "$out/closing"
last=$(cat "$out/current_mission" 2>/dev/null || echo 0)
note "chaos over after $(now) s; waiting for mission $last to finish (up to 180 s), then a closing one"
running() { [ "$(cat "$out/current_mission" 2>/dev/null)" = "$1" ] && kill -0 "$mission_loop" 2>/dev/null; }
for ((w = 0; w < 180; w++)); do running "$last" || break; sleep 1; done
end_term=0
if running "$last" && [ -f "$out/pids/mission.pid" ]; then
  end_term=1
  note "mission $last still flying: SIGTERM"
  kill -TERM "$(cat "$out/pids/mission.pid")" 2>/dev/null
fi
# The closing mission: the join (60 s) and one episode.
for ((w = 0; w < 150; w++)); do kill -0 "$mission_loop" 2>/dev/null || break; sleep 1; done
end_hang=0
if kill -0 "$mission_loop" 2>/dev/null; then
  end_hang=1
  note "the missions did not end: SIGKILL"
  touch "$out/stop"
  [ -f "$out/pids/mission.pid" ] && kill -KILL "$(cat "$out/pids/mission.pid")" 2>/dev/null
fi
wait "$mission_loop" 2>/dev/null
# Every UAV stops by itself once its mission is gone: give them 30 s.
for ((w = 0; w < 30; w++)); do
  ls "$out"/pids/uav*.pid >/dev/null 2>&1 || break
  sleep 1
done
end_killed=""
for f in "$out"/pids/uav*.pid; do
  [ -f "$f" ] || continue
  u=$(basename "$f" .pid)
  end_killed+=" $u"
  kill -KILL "$(cat "$f")" 2>/dev/null
done
sleep 1
wait
note "all processes ended after $(now) s"

# --- the checks
fail=0
check() { # check OK|FAIL TEXT
  echo "$1 $2" | tee -a "$out/soak.log"
  [ "$1" = ok ] || fail=1
}
processes=$(($(wc -l <"$out/missions.tsv") - 1))
by_itself=$(awk -F'\t' 'NR > 1 && $5 == 0' "$out/missions.tsv" | wc -l)
killed=$(grep -c $'\tmission_kill ' "$out/chaos.tsv")
joins=$(awk -F'\t' 'NR > 1 && $5 == 1' "$out/missions.tsv" | wc -l)
others=$(awk -F'\t' 'NR > 1 && $5 != 0 && $5 != 1 && $5 != 137 && $5 != 130 {printf " m%s:%s", $1, $5}' "$out/missions.tsv")
if [ "$hangs" = 0 ] && [ "$end_hang" = 0 ] && [ -z "$others" ]; then
  check ok "no hang: $processes mission processes, $by_itself finished by themselves, $joins join timeouts (exit 1), $killed killed by the schedule, last one $([ $end_term = 1 ] && echo stopped by SIGTERM || echo finished)"
else
  check FAIL "hang: watchdog $hangs, the last mission $([ $end_hang = 1 ] && echo did not end after SIGTERM || echo ended), unexpected exits:${others:- none}"
fi
# A UAV alive when its flying mission was killed has heard it (a mission
# flies once every UAV joined; one restarted since hears it at once): it
# must stop by itself within 20 s (docs/missions.md: after its silence
# limit). Flying: the mission's log is not empty. Left out, as they may not
# have heard it: a UAV started in the last 3 s, or whose host's or h1's link
# was down at some time since it started (it waits for its first state).
gone=$(python3 - "$out" "$uav_hosts" <<'EOF'
import os, re, sys
out, uav_hosts = sys.argv[1], int(sys.argv[2])
down, cuts = {}, []  # host -> since; (host, from, to)
for line in open(f"{out}/chaos.tsv"):
    m = re.match(r"(\d+)\tlink_(down|up) h(\d+)", line)
    if m and m.group(2) == "down":
        down[int(m.group(3))] = int(m.group(1))
    elif m:
        cuts.append((int(m.group(3)), down.pop(int(m.group(3)), 0), int(m.group(1))))
cuts += [(h, since, 10**9) for h, since in down.items()]
def cut_since(proc, start, t):
    host = 2 + int(proc[3:]) % uav_hosts
    return any(h in (1, host) and a <= t and b >= start for h, a, b in cuts)
events = [l.rstrip("\n").split("\t") for l in open(f"{out}/events.tsv")][1:]
kills = []
for line in open(f"{out}/chaos.tsv"):
    m = re.match(r"(\d+)\t(?:mission_kill |HANG )mission(\d+)", line)
    if m and os.path.getsize(f"{out}/missions/m{m.group(2)}.jsonl") > 0:
        kills.append(int(m.group(1)))
late, alive_total = [], 0
for t in kills:
    last = {}
    for ts, proc, ev in events:
        if int(ts) <= t and proc.startswith("uav"):
            last[proc] = (int(ts), ev)
    alive = [p for p, (ts, ev) in last.items()
             if ev == "started" and ts <= t - 3 and not cut_since(p, ts, t)]
    alive_total += len(alive)
    for p in alive:
        ended = [int(ts) for ts, proc, ev in events if proc == p and ev.startswith("exited") and t <= int(ts)]
        if not ended or ended[0] > t + 20:
            late.append(f"{p}@{t}s")
print(len(kills), alive_total, " ".join(late) or "-")
EOF
)
read -r kills_seen alive_at_kills late_uavs <<<"$gone"
uav_exits=$(grep -c $'\tuav[0-9]*\texited' "$out/events.tsv")
uav_kills=$(grep -c $'\tuav_kill ' "$out/chaos.tsv")
exit_codes=$(awk -F'\t' '$2 ~ /^uav/ && $3 ~ /^exited/ {split($3, a, " "); n[a[2]]++} END {for (c in n) printf " %s:%d", c, n[c]}' "$out/events.tsv")
# Exit statuses as docs/missions.md says: 0 (its mission finished), 1 (its
# mission gone, or it was lost or refused), 137 only for the schedule's kills.
n137=$(grep -c $'\tuav[0-9]*\texited 137$' "$out/events.tsv")
strange=$(awk -F'\t' '$2 ~ /^uav/ && $3 ~ /^exited/ && $3 != "exited 0" && $3 != "exited 1" && $3 != "exited 137" {printf " %s@%ss:%s", $2, $1, $3}' "$out/events.tsv")
[ "$n137" = "$uav_kills" ] || strange+=" $n137 SIGKILL deaths for $uav_kills kills"
if [ "$late_uavs" = - ] && [ -z "$end_killed" ] && [ -z "$strange" ]; then
  check ok "UAVs stop by themselves: $alive_at_kills UAV processes alive at $kills_seen kills of a flying mission all stopped within 20 s; $uav_exits UAV exits (status:count$exit_codes), $uav_kills killed by the schedule, 0 killed at the end"
else
  check FAIL "UAVs did not stop by themselves: late after a mission kill: $late_uavs; killed at the end:${end_killed:- none}; other exits:${strange:- none}"
fi
logs=0 replayed=0 cut=0 eps=0 complete=0 survivors=0 bad=""
for f in "$out"/missions/m*.jsonl; do
  [ -f "$f" ] || continue
  logs=$((logs + 1))
  k=$(basename "$f" .jsonl)
  k=${k#m}
  rc=$(awk -F'\t' -v k="$k" '$1 == k {print $5}' "$out/missions.tsv")
  allow=()
  [ "$rc" = 0 ] || allow=(--allow-cut-end)  # killed or stopped: its last episode may be cut
  if "$swarmrl" replay --log "$f" "${allow[@]}" >"$out/missions/m$k.replay" 2>&1; then
    replayed=$((replayed + 1))
  else
    bad+=" m$k($(grep -m1 -E 'MISMATCH|error|not an episode log|is cut' "$out/missions/m$k.replay" | cut -c1-120))"
  fi
  total=$(grep '^replay: ' "$out/missions/m$k.replay")
  [[ $total == *"; cut "* ]] && cut=$((cut + 1))
  read -r e c s < <(sed -E 's/^replay: ([0-9]+) episode.* ([0-9]+) COMPLETE \(([0-9]+) with.*/\1 \2 \3/' <<<"$total")
  [[ $e =~ ^[0-9]+$ ]] && eps=$((eps + e)) complete=$((complete + c)) survivors=$((survivors + s))
done
if [ -z "$bad" ] && [ "$logs" -gt 0 ]; then
  check ok "every log replays exactly: $replayed/$logs mission logs ($cut cut or empty: killed, stopped or without its UAVs; reported), $eps whole episodes"
else
  check FAIL "logs that do not replay: $((logs - replayed))/$logs:$bad"
fi
check ok "missions completed: $complete of $eps episodes COMPLETE, $survivors of them completed by survivors (a UAV lost)"
links=$(grep -c $'\tlink_down ' "$out/chaos.tsv")
summary="$minutes min, $uavs UAVs ($transport): $processes mission processes, $eps episodes, $complete COMPLETE ($survivors by survivors); faults: $uav_kills UAV kills, $links link cuts, $killed mission kills, $hangs hangs"
if [ $fail = 0 ]; then echo "mission-soak: PASS $summary" | tee -a "$out/soak.log"; else echo "mission-soak: FAIL $summary" | tee -a "$out/soak.log"; fi
exit $fail
