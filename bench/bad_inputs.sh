#!/usr/bin/env bash
# Every kind of bad input a user or a file can give swarmrl, tried against the
# binary (issue 30, "Bad input at the edges"): config fields one past their
# bounds, command-line options, checkpoints and episode logs cut at many
# lengths, DDS-Security files missing or of the wrong kind, a run directory
# that is a file or read-only. Prints one Markdown row per input: what was
# given, the exit code, the first line of the message; then a summary line.
# A row passes when the command ended by itself (no hang: 60 s), with a
# nonzero exit below 128 (no crash, no signal), one message that is not a
# raw library or C++ runtime line ("terminate called", "Aborted",
# "Segmentation", or a sanitizer's report under the asan preset). Paths under the scratch directory read <tmp>.
# Exit 0 only when every row passed (docs/results.md, "Faults survived").
#
#   bench/bad_inputs.sh [--out FILE]   (SWARMRL=path/to/swarmrl)
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
swarmrl="${SWARMRL:-$root/build/release/bin/swarmrl}"
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) [ $# -ge 2 ] || { echo "bad_inputs.sh: --out needs a value" >&2; exit 2; }; out=$2; shift ;;
    *) echo "bad_inputs.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$swarmrl" ] || { echo "bad_inputs.sh: no swarmrl binary at $swarmrl" >&2; exit 2; }
work=$(mktemp -d /tmp/swarmrl_bad_inputs.XXXXXX)
ro=""
cleanup() {
  [ -n "$ro" ] && mountpoint -q "$ro" && umount "$ro"
  rm -rf "$work"
}
trap cleanup EXIT
config="$root/configs/quickstart.pbtxt"
tiny=(--set model.hidden_sizes=8 --set ppo.train_batch_size=400 --set ppo.minibatch_size=200
  --set ppo.num_epochs=1 --set actor.num_envs=2 --set trainer.eval_episodes=0)

rows=() passed=0 failed=0
# try WHAT -- ARGS...: runs swarmrl ARGS, judges and records the row.
try() {
  local what=$1
  shift 2
  local log="$work/last.log" rc
  timeout 60 "$swarmrl" "$@" >"$log" 2>&1 </dev/null
  rc=$?
  local first
  first=$(grep -v '^\s*$' "$log" | head -1 | sed "s|$work|<tmp>|g" | cut -c1-160 | sed 's/|/\\|/g')
  local verdict=ok
  if [ "$rc" = 124 ]; then
    verdict="HANG"
  elif [ "$rc" = 0 ]; then
    verdict="ACCEPTED"
  elif [ "$rc" -ge 128 ]; then
    verdict="CRASH"
  elif grep -qE "terminate called|Aborted|Segmentation|core dumped|what\(\):|AddressSanitizer|runtime error:" "$log"; then
    verdict="RAW"
  elif [ -z "$first" ]; then
    verdict="SILENT"
  fi
  if [ "$verdict" = ok ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
  rows+=("| $what | $rc | $first | $verdict |")
}

# --- config fields one past their bounds
for f in "env.num_uavs=65" "env.num_uavs=0" "env.width=0" "env.width=1001" "env.num_obstacles=-1" \
  "env.max_visits=0" "env.condition_min=-0.1" "env.condition_max=1.5" "env.view_radius=-1" \
  "ppo.lr=-1" "ppo.lr=nan" "ppo.clip_param=0" "ppo.num_epochs=0" "ppo.minibatch_size=0" \
  "ppo.gamma=1.5" "actor.num_envs=4097" "actor.num_envs=0" "transport.domain=233" \
  "trainer.time_budget_s=-1" "model.hidden_sizes=0" "env.observation=NOPE" "env.no_such_field=1"; do
  try "config \`--set $f\`" -- rollout --config "$config" --set "$f" --episodes 1 --log "$work/r.jsonl"
done
printf 'env {\n  width: 10\n  height:\n' >"$work/broken.pbtxt"
try "config file with a syntax error" -- rollout --config "$work/broken.pbtxt" --episodes 1 --log "$work/r.jsonl"
try "config file missing" -- rollout --config "$work/none.pbtxt" --episodes 1 --log "$work/r.jsonl"
mkdir -p "$work/adir"
try "config path a directory" -- rollout --config "$work/adir" --episodes 1 --log "$work/r.jsonl"

# --- command-line options
try "unknown subcommand" -- trian
try "unknown flag" -- eval --config "$config" --no-such-flag --out "$work/e"
try "\`--episodes -1\`" -- eval --config "$config" --episodes -1 --out "$work/e"
try "\`--seed abc\`" -- rollout --config "$config" --seed abc --log "$work/r.jsonl"
try "\`--policy\` unknown" -- eval --config "$config" --policy nonsense --episodes 1 --out "$work/e"
try "\`--domain 999\`" -- monitor --run x --domain 999 --once
try "\`--transport nope\`" -- monitor --run x --transport nope --once
try "\`--run 'a*b'\` (a DDS partition wildcard)" -- monitor --run 'a*b' --once --duration 1
try "\`flood --rate 0\`" -- flood --run x --rate 0 --seconds 1
try "\`flood --garbage-to not-an-ip\`" -- flood --run x --seconds 1 --garbage-to not-an-ip
try "\`actor --actor-id 4096\` (past the ids a reader keeps apart)" -- actor --config "$config" --run x \
  --actor-id 4096
try "\`actor --step-counts\` a missing directory" -- actor --config "$config" --run x --actor-id 0 \
  --step-counts "$work/no/such/dir"

# --- checkpoints cut at many lengths
"$swarmrl" train --config "$config" --local --iterations 1 --runs-dir "$work/runs" --run ok "${tiny[@]}" \
  >"$work/train.log" 2>&1 || { cat "$work/train.log" >&2; echo "bad_inputs.sh: could not train a checkpoint" >&2; exit 2; }
ckpt="$work/runs/ok/checkpoints/latest.ckpt"
size=$(stat -c %s "$ckpt")
for n in 0 1 7 64 $((size / 2)) $((size - 1)); do
  head -c "$n" "$ckpt" >"$work/cut.ckpt"
  try "checkpoint cut to $n of $size bytes" -- eval --config "$config" "${tiny[@]}" \
    --policy "checkpoint:$work/cut.ckpt" --episodes 1 --out "$work/eval_cut"
done
head -c "$size" /dev/urandom >"$work/noise.ckpt"
try "checkpoint of random bytes" -- eval --config "$config" "${tiny[@]}" --policy "checkpoint:$work/noise.ckpt" --episodes 1 --out "$work/e"
try "checkpoint of another network (\`--resume\` with other hidden sizes)" -- train --config "$config" --local \
  --iterations 2 --runs-dir "$work/runs" --run ok "${tiny[@]}" --set model.hidden_sizes=16 --resume
try "checkpoint flown on an observation of another size" -- eval --config "$config" --set env.width=12 \
  --policy "checkpoint:$ckpt" --episodes 1 --out "$work/e"

# --- episode logs cut at many lengths
"$swarmrl" rollout --config "$config" --episodes 1 --log "$work/log.jsonl" >/dev/null 2>&1
lsize=$(stat -c %s "$work/log.jsonl")
for n in 0 1 $((lsize / 3)) $((lsize - 2)); do
  head -c "$n" "$work/log.jsonl" >"$work/cut.jsonl"
  try "episode log cut to $n of $lsize bytes (render)" -- render --log "$work/cut.jsonl" --out "$work/cut.png"
done
try "episode log: episode 5 of a 1-episode log" -- render --log "$work/log.jsonl" --episode 5 --out "$work/e.png"
head -c $((lsize / 3)) "$work/log.jsonl" >"$work/cut.jsonl"
try "episode log cut to $((lsize / 3)) of $lsize bytes (replay)" -- replay --config "$config" --log "$work/cut.jsonl"
sed 's/"coverage":[0-9.]*/"coverage":0.5/' "$work/log.jsonl" >"$work/changed.jsonl"
try "episode log with its coverage changed (replay)" -- replay --config "$config" --log "$work/changed.jsonl"

# --- DDS-Security files
"$swarmrl" security init --dir "$work/sec" --actors 1 >/dev/null 2>&1
cp -r "$work/sec" "$work/sec_nokey" && rm "$work/sec_nokey/learner/key.pem"
try "security: the learner's key missing" -- learner --config "$config" --run s --domain 200 --runs-dir "$work/runs" \
  --security "$work/sec_nokey"
cp -r "$work/sec" "$work/sec_swap" && cp "$work/sec/learner/key.pem" "$work/sec_swap/learner/cert-fastdds.pem"
try "security: a key where the certificate belongs" -- learner --config "$config" --run s --domain 200 \
  --runs-dir "$work/runs" --security "$work/sec_swap"
cp -r "$work/sec" "$work/sec_ca" && head -c 100 "$work/sec/identity_ca.pem" >"$work/sec_ca/identity_ca.pem"
try "security: the identity CA cut short" -- learner --config "$config" --run s --domain 200 --runs-dir "$work/runs" \
  --security "$work/sec_ca"
try "security: a directory that is not one" -- learner --config "$config" --run s --domain 200 --runs-dir "$work/runs" \
  --security "$work/adir"

# --- the run directory
: >"$work/afile"
try "\`--runs-dir\` a file" -- train --config "$config" --local --iterations 1 --runs-dir "$work/afile" --run r "${tiny[@]}"
if [ "$(id -u)" = 0 ]; then
  ro="$work/ro"
  mkdir -p "$ro" && mount -t tmpfs -o ro,size=1m swarmrl-ro "$ro"
  try "\`--runs-dir\` on a read-only file system" -- train --config "$config" --local --iterations 1 --runs-dir "$ro" \
    --run r "${tiny[@]}"
  try "\`eval --out\` on a read-only file system" -- eval --config "$config" --episodes 1 --out "$ro/eval"
fi
try "\`--resume\` of a run that does not exist" -- train --config "$config" --local --iterations 1 --runs-dir "$work/runs" \
  --run none --resume "${tiny[@]}"

{
  echo "| input | exit | first line of what swarmrl says | verdict |"
  echo "|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "bad_inputs: $passed of $((passed + failed)) inputs refused cleanly, $failed not"
} | tee ${out:+"$out"}
[ "$failed" = 0 ]
