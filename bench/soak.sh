#!/usr/bin/env bash
# A chaos soak of distributed training (docs/results.md, "Faults survived"):
# the learner on test host h1, actors 0 and 1 on h2 and h3 (network
# namespaces, tests/system/netns.sh), training for --minutes while a seeded
# chaos schedule injects faults at random moments, then checks what must hold.
#
#   bench/soak.sh [--minutes M] [--transport V] [--actor-transport V] [options]
#     --minutes M           training wall time (default 120)
#     --transport V         the learner's DDS vendor: fastdds | cyclonedds
#                           (default fastdds)
#     --actor-transport V   the actors' vendor (default: --transport's; the
#                           other one gives a mixed swarm)
#     --security            DDS-Security on (keys made by `swarmrl security
#                           init`); the rogue then holds another CA's certificate
#     --config FILE         default configs/quickstart.pbtxt
#     --seed S              the chaos schedule's seed (default 1)
#     --out DIR             default runs/soak-<vendors>-<time>
#     --reference-coverage X  the undisturbed run's full coverage at the same
#                           agent-steps; without it the script trains one
#                           (`swarmrl train --local --timesteps T`) after the soak
#     --no-faults           the same run without chaos (a control)
#     --pace K              faults K times as often (default 1), for a short
#                           soak that still meets every kind
# Faults (each kind at its own random moments, none in the last tenth):
#   actor SIGKILL (every 1.5-4.5 min; its host's supervisor loop restarts it),
#   learner SIGKILL then `--resume` (every 12-28 min), a host's link down for
#   5-60 s, a lossy link for 60 s (iptables drops 10-30% of its packets and a
#   token bucket caps it at 2-20 Mbit/s: this kernel has no `netem` qdisc, so
#   neither delay jitter nor reordering), the run directory's file system full
#   for 30-120 s (a 256 MiB tmpfs), and a rogue swarm on h4 for the whole run:
#   a learner and an actor of another config on the same run name, whose
#   fragments, weights, progress and stop are well formed but not this run's;
#   and `swarmrl flood` on h4 (random samples on every topic at
#   SOAK_FLOOD_RATE per topic, default 50 Hz, and RTPS garbage to h1-h3).
# Every fault is written to OUT/chaos.tsv as it happens.
# Checks (bench/soak_check.py): every checkpoint loads with `swarmrl eval`;
# progress.csv, result.jsonl and the TensorBoard events hold iterations 1..N
# once each; every agent-step the actors sampled is trained or dropped by a
# counted reason (their --step-counts files against the learner's step
# ledger); the learner's and actors' resident memory, open files and
# threads grow by at most 10% from the first to the last quarter; the end's
# full coverage is within 0.03 of the undisturbed run's; nothing of the
# rogue's was trained on (dropped_config_hash counts it); every process ended
# by itself. The last line says PASS or FAIL with the figures; exit 0 on PASS.
set -uo pipefail
# shellcheck source=soak_lib.sh
source "$(dirname "$0")/soak_lib.sh" 40

minutes=120 transport=fastdds actor_transport="" security=0 config="$root/configs/quickstart.pbtxt"
seed=1 out="" reference="" faults=1 pace=1
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage ;;
    --minutes) [ $# -ge 2 ] || die "--minutes needs a value"; minutes=$2; shift ;;
    --transport) [ $# -ge 2 ] || die "--transport needs a value"; transport=$2; shift ;;
    --actor-transport) [ $# -ge 2 ] || die "--actor-transport needs a value"; actor_transport=$2; shift ;;
    --security) security=1 ;;
    --config) [ $# -ge 2 ] || die "--config needs a value"; config=$2; shift ;;
    --seed) [ $# -ge 2 ] || die "--seed needs a value"; seed=$2; shift ;;
    --out) [ $# -ge 2 ] || die "--out needs a value"; out=$2; shift ;;
    --reference-coverage) [ $# -ge 2 ] || die "--reference-coverage needs a value"; reference=$2; shift ;;
    --no-faults) faults=0 ;;
    --pace) [ $# -ge 2 ] || die "--pace needs a value"; pace=$2; shift ;;
    *) die "unknown argument '$1' (--help lists them)" ;;
  esac
  shift
done
[[ "$minutes" =~ ^[0-9]+$ ]] && [ "$minutes" -ge 2 ] || die "--minutes '$minutes': expected a whole number >= 2"
[[ "$seed" =~ ^[0-9]+$ ]] || die "--seed '$seed': expected a whole number"
[[ "$pace" =~ ^[0-9]+$ ]] && [ "$pace" -ge 1 ] || die "--pace '$pace': expected a whole number >= 1"
actor_transport=${actor_transport:-$transport}
for v in "$transport" "$actor_transport"; do
  case "$v" in fastdds | cyclonedds) ;; *) die "transport '$v': expected fastdds or cyclonedds" ;; esac
done
[ -f "$config" ] || die "--config '$config' is not a file"
[ -z "$reference" ] || [[ "$reference" =~ ^[0-9.]+$ ]] || die "--reference-coverage '$reference': expected a number"
[ -x "$swarmrl" ] || die "no swarmrl binary at $swarmrl (make build, or SWARMRL=...)"
[ "$(id -u)" = 0 ] || die "needs root (network namespaces, mounts)"
for tool in ip tc iptables; do
  command -v "$tool" >/dev/null || die "needs $tool for its faults (deploy/bootstrap.sh installs it)"
done
config=$(realpath "$config")
out=${out:-$root/runs/soak-$transport-$actor_transport-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$out" || die "cannot make $out"
out=$(realpath "$out")
runs="$out/runs"  # the small file system the run writes to
run=soak
rundir="$runs/$run"
budget=$((minutes * 60))
t0=$(date +%s)
now() { echo $(($(date +%s) - t0)); }
note() { echo "[soak $(date +%H:%M:%S)] $*" | tee -a "$out/soak.log"; }
chaos() { printf '%s\t%s\n' "$(now)" "$*" >>"$out/chaos.tsv"; note "chaos: $*"; }
printf 'time_s\tfault\n' >"$out/chaos.tsv"
mkdir -p "$out/steps"  # each actor process's own agent-step counts (off the small mount)
printf 'time_s\trole\tpid\trss_kb\tthreads\tfds\tanon_kb\tfile_kb\tshmem_kb\n' >"$out/resources.tsv"
: >"$out/soak.log"

# --- hosts, file system, keys
cleanup() {
  touch "$out/stop"
  for f in "$out"/*.pid; do [ -f "$f" ] && kill -KILL "$(cat "$f")" 2>/dev/null; done
  jobs -p | xargs -r kill -TERM 2>/dev/null
  sleep 1
  netns_down "$P"
  if mountpoint -q "$runs"; then
    rm -rf "$out/run" && cp -a "$rundir" "$out/run" 2>/dev/null
    umount "$runs"
  fi
}
P=$(netns_prefix)
trap cleanup EXIT
trap 'exit 130' INT TERM
netns_sweep
netns_up "$P" 4 || die "cannot make the test hosts"
mkdir -p "$runs"
mount -t tmpfs -o size=256m soak-runs "$runs" || die "cannot mount a tmpfs on $runs"
rm -f "$out/stop"

learner_sec=() actor_sec=() rogue_sec=()
if [ $security = 1 ]; then
  "$swarmrl" security init --dir "$out/keys" --actors 2 --hosts h1,h2,h3 >"$out/security.log" 2>&1 ||
    { cat "$out/security.log" >&2; die "security init failed"; }
  "$swarmrl" security init --dir "$out/other-ca" --actors 1 >>"$out/security.log" 2>&1 ||
    { cat "$out/security.log" >&2; die "security init (other CA) failed"; }
  learner_sec=(--security "$out/keys/hosts/h1")
  actor_sec=(--security "$out/keys/hosts/h")
  rogue_sec=(--security "$out/other-ca")
fi

# --- the processes, each under a supervisor loop as a host's init would run it
# host K runs CMD; its own pid goes to OUT/NAME.pid (the process itself, not the
# namespace wrapper), its output to OUT/NAME.log; restarted until it exits 0 or
# OUT/stop exists.
supervise() {
  local name=$1 host=$2
  shift 2
  local restarts=0 rc
  while :; do
    local extra=()
    if [ "$name" = learner ] && [ -f "$rundir/checkpoints/latest.ckpt" ]; then extra=(--resume); fi
    netns_exec "$P" "$host" sh -c 'echo $$ > "$0"; exec "$@"' "$out/$name.pid" "$@" "${extra[@]}" \
      >>"$out/$name.log" 2>&1
    rc=$?
    rm -f "$out/$name.pid"
    echo "$(now) $name exited $rc" >>"$out/exits.txt"
    [ $rc -eq 0 ] && return 0
    [ -f "$out/stop" ] && return "$rc"
    restarts=$((restarts + 1))
    echo "$restarts" >"$out/$name.restarts"
    sleep 2
  done
}

sets=(--set trainer.iterations=0 --set "trainer.time_budget_s=$budget" --set trainer.eval_episodes=0)
supervise learner 1 "$swarmrl" learner --config "$config" --run "$run" --runs-dir "$runs" --quiet \
  --transport "$transport" "${sets[@]}" "${learner_sec[@]}" &
learner_loop=$!
for a in 0 1; do
  sec=()
  [ ${#actor_sec[@]} -gt 0 ] && sec=("${actor_sec[0]}" "${actor_sec[1]}$((a + 2))")
  supervise "actor$a" $((a + 2)) "$swarmrl" actor --config "$config" --run "$run" --actor-id "$a" \
    --transport "$actor_transport" --step-counts "$out/steps" "${sec[@]}" &
done
# The rogue on h4: a learner and an actor of another config (another config
# hash) on the same run name, so on the same partition and topics: its actor's
# fragments, its learner's weights, progress and final stop are well formed
# but wrong for this run. Each rogue run lasts a fifth of the soak, then the
# next starts. With security its keys are of another CA.
rogue_loop() {
  local k=0
  while [ ! -f "$out/stop" ]; do
    k=$((k + 1))
    netns_exec "$P" 4 "$swarmrl" train --config "$config" --set env.r_new=7 --set trainer.iterations=0 \
      --actors 1 --run "$run" \
      --runs-dir "$out/rogue-runs/$k" --time-budget $((budget / 5)) --transport "$actor_transport" \
      "${rogue_sec[@]}" >>"$out/rogue.log" 2>&1
    echo "$(now) rogue run $k exited $?" >>"$out/exits.txt"
    sleep 1
  done
}
rogue_loop &
# And a flood from h4 (swarmrl flood): random samples on every topic of the
# run, half under its own header, and RTPS garbage to the learner's and
# actors' hosts, for the whole run. With security its keys are another CA's.
flood_rate=${SOAK_FLOOD_RATE:-50}
netns_exec "$P" 4 "$swarmrl" flood --config "$config" --run "$run" --rate "$flood_rate" \
  --transport "$actor_transport" --garbage-to "$(netns_addr 1)" "$(netns_addr 2)" "$(netns_addr 3)" \
  "${rogue_sec[@]}" ${rogue_sec:+--identity actor-0} >"$out/flood.log" 2>&1 &
echo $! >"$out/flood.pid"
note "started: learner on h1 ($transport), actors on h2, h3 ($actor_transport), rogue on h4;" \
  "$minutes min, chaos seed $seed, faults $([ $faults = 1 ] && echo on || echo off)"

# --- resources every 10 s
sample_resources() {
  local role pid
  for role in learner actor0 actor1; do
    [ -f "$out/$role.pid" ] || continue
    pid=$(cat "$out/$role.pid" 2>/dev/null) || continue
    [ -r "/proc/$pid/status" ] || continue
    # VmRSS, and its parts: the heap (RssAnon), mapped files, shared memory
    # (Fast DDS's shared-memory transport segments count here).
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(now)" "$role" "$pid" \
      "$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status")" \
      "$(awk '/^Threads:/ {print $2}' "/proc/$pid/status")" \
      "$(find "/proc/$pid/fd" -mindepth 1 -maxdepth 1 2>/dev/null | wc -l)" \
      "$(awk '/^RssAnon:/ {a=$2} /^RssFile:/ {f=$2} /^RssShmem:/ {s=$2} END {print a "\t" f "\t" s}' \
        "/proc/$pid/status")" >>"$out/resources.tsv"
  done
}

# --- the chaos schedule
RANDOM=$seed
between() { echo $(($1 + RANDOM % ($2 - $1 + 1))); }
# An interval between faults of one kind: A..B seconds, shortened by --pace.
every() { echo $(((($1 + RANDOM % ($2 - $1 + 1)) + pace - 1) / pace)); }
quiet_after=$((budget * 9 / 10))  # no fault in the last tenth: the run ends undisturbed
next_actor=$(every 90 270) next_learner=$(every 720 1680) next_link=$(every 120 600)
next_loss=$(every 180 720) next_disk=$(every 240 900)
link_host=0 link_until=0 loss_host=0 loss_until=0 disk_until=0
[ $faults = 1 ] || next_actor=999999999 next_learner=999999999 next_link=999999999 next_loss=999999999 next_disk=999999999
hang_at=$((budget * 2 + 600))
last_sample=-10
while kill -0 "$learner_loop" 2>/dev/null; do
  t=$(now)
  if [ $((t - last_sample)) -ge 10 ]; then sample_resources; last_sample=$t; fi
  if [ "$t" -ge $hang_at ]; then chaos "HANG: the learner has not finished after $t s"; break; fi
  if [ "$link_host" != 0 ] && [ "$t" -ge "$link_until" ]; then
    netns_cable "$P" "$link_host" up && chaos "link_up h$link_host"
    link_host=0
  fi
  if [ "$loss_host" != 0 ] && [ "$t" -ge "$loss_until" ]; then
    ip netns exec "${P}h$loss_host" iptables -F INPUT
    ip netns exec "${P}h$loss_host" tc qdisc del dev eth0 root 2>/dev/null
    chaos "lossy_end h$loss_host"
    loss_host=0
  fi
  if [ "$disk_until" != 0 ] && [ "$t" -ge "$disk_until" ]; then
    rm -f "$runs/.fill" && chaos "disk_free"
    disk_until=0
  fi
  if [ "$t" -lt $quiet_after ]; then
    if [ "$t" -ge "$next_actor" ]; then
      a=$((RANDOM % 2))
      if [ -f "$out/actor$a.pid" ] && kill -KILL "$(cat "$out/actor$a.pid")" 2>/dev/null; then
        chaos "actor_kill actor$a"
      fi
      next_actor=$((t + $(every 90 270)))
    fi
    if [ "$t" -ge "$next_learner" ]; then
      if [ -f "$out/learner.pid" ] && kill -KILL "$(cat "$out/learner.pid")" 2>/dev/null; then
        chaos "learner_kill"
      fi
      next_learner=$((t + $(every 720 1680)))
    fi
    if [ "$t" -ge "$next_link" ] && [ "$link_host" = 0 ]; then
      link_host=$(between 1 3)
      d=$(between 5 60)
      link_until=$((t + d))
      netns_cable "$P" "$link_host" down && chaos "link_down h$link_host ${d}s"
      next_link=$((t + $(every 240 900)))
    fi
    if [ "$t" -ge "$next_loss" ] && [ "$loss_host" = 0 ]; then
      loss_host=$(between 1 3)
      loss=$(between 10 30) rate=$(between 2 20)
      loss_until=$((t + 60))
      ip netns exec "${P}h$loss_host" iptables -A INPUT -m statistic --mode random \
        --probability "0.$(printf '%02d' "$loss")" -j DROP
      ip netns exec "${P}h$loss_host" tc qdisc add dev eth0 root tbf rate "${rate}mbit" burst 64kbit latency 200ms
      chaos "lossy h$loss_host ${loss}% loss ${rate}mbit 60s"
      next_loss=$((t + $(every 300 900)))
    fi
    if [ "$t" -ge "$next_disk" ] && [ "$disk_until" = 0 ]; then
      d=$(between 30 120)
      disk_until=$((t + d))
      dd if=/dev/zero of="$runs/.fill" bs=1M status=none 2>/dev/null
      chaos "disk_full ${d}s ($(df --output=avail -k "$runs" | tail -1 | tr -d ' ') KiB left)"
      next_disk=$((t + $(every 420 1200)))
    fi
  fi
  sleep 1
done
wait "$learner_loop"
learner_rc=$?
note "learner loop ended ($learner_rc) after $(now) s"
# Heal whatever is still broken, then give the actors time to stop by themselves.
[ "$link_host" != 0 ] && netns_cable "$P" "$link_host" up
[ "$loss_host" != 0 ] && ip netns exec "${P}h$loss_host" iptables -F INPUT
rm -f "$runs/.fill"
stopped=1
for a in 0 1; do
  for ((k = 0; k < 300 && $(grep -c "actor$a exited 0" "$out/exits.txt" 2>/dev/null) == 0; k++)); do sleep 0.1; done
  grep -q "actor$a exited 0" "$out/exits.txt" 2>/dev/null || { note "actor$a did not stop by itself"; stopped=0; }
done
touch "$out/stop"
sleep 1
rm -rf "$out/run" && cp -a "$rundir" "$out/run"
umount "$runs" && rmdir "$runs" 2>/dev/null

# --- the checks
checkpoints_ok=0 checkpoints=0
for ckpt in "$out"/run/checkpoints/*.ckpt; do
  [ -f "$ckpt" ] || continue
  checkpoints=$((checkpoints + 1))
  if "$swarmrl" eval --config "$config" --policy "checkpoint:$ckpt" --episodes 2 --seed 1 \
    --out "$out/ckpt-eval" >>"$out/ckpt-eval.log" 2>&1; then
    checkpoints_ok=$((checkpoints_ok + 1))
  else
    note "checkpoint $(basename "$ckpt") does not load"
  fi
done
"$swarmrl" eval --config "$config" --policy "checkpoint:$out/run/checkpoints/best.ckpt" --episodes 100 \
  --seed 1000 --out "$out/eval" >"$out/eval.log" 2>&1 || note "best.ckpt does not evaluate"
if [ -z "$reference" ]; then
  steps=$(tail -1 "$out/run/progress.csv" | cut -d, -f2)
  note "the undisturbed reference: --local, $steps agent-steps"
  "$swarmrl" train --config "$config" --local --run reference --runs-dir "$out" \
    --timesteps "$steps" --set trainer.time_budget_s=0 --set trainer.iterations=0 >"$out/reference.log" 2>&1 &&
    "$swarmrl" eval --config "$config" --policy "checkpoint:$out/reference/checkpoints/best.ckpt" \
      --episodes 100 --seed 1000 --out "$out/reference-eval" >>"$out/reference.log" 2>&1 ||
    note "the reference run failed ($out/reference.log)"
  reference=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['full_coverage_rate'])" \
    "$out/reference-eval/report.json" 2>/dev/null || echo nan)
fi
python3 "$here/soak_check.py" --out "$out" --minutes "$minutes" --reference "$reference" \
  --checkpoints "$checkpoints_ok/$checkpoints" --stopped "$stopped" --learner-rc "$learner_rc" \
  --faults "$faults" | tee -a "$out/soak.log"
exit "${PIPESTATUS[0]}"
