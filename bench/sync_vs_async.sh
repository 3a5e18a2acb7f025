#!/usr/bin/env bash
# Issue 12, part 5: `make train`'s run (learner + 2 actor processes over DDS,
# the quickstart config) before and after, back to back, each for the same
# wall time: trainer.mode SYNC with learner_threads 1 (before), SYNC with 2
# and ASYNC with 2. For each: agent-steps per second over the whole run
# (timesteps_total / time_total_s of the last progress row), the cores the
# run's processes kept busy (their user + system CPU time, from GNU time,
# over the wall time: other load on the machine does not count), the mean
# policy lag, and full coverage / steps per COMPLETE mission of its best.ckpt
# on 100 missions of seed 1000 (never trained on). Prints one markdown table
# and each variant's agent-steps/s over the first's (target >= 1.6).
#   [VARIANTS="SYNC:1 SYNC:2"] bench/sync_vs_async.sh [BUILD_DIR] [SECONDS] [CONFIG]
# VARIANTS (MODE:THREADS, the first is "before"; default all three) picks
# which run.
set -euo pipefail
build=${1:-build/release}
seconds=${2:-600}
config=${3:-configs/quickstart.pbtxt}
swarmrl="$build/bin/swarmrl"
dir=$(mktemp -d /tmp/swarmrl_sync_async.XXXXXX)
domain=${SWARMRL_BENCH_DOMAIN:-230}

# shellcheck source=progress_csv.sh
source "$(dirname "$0")/progress_csv.sh"
eval_field() { awk -v k="$2" '$1 == k { print $2 }' "$1"; }

rows=()
first_sps=""
for variant in ${VARIANTS:-SYNC:1 SYNC:2 ASYNC:2}; do
  mode=${variant%%:*}
  threads=${variant#*:}
  name="${mode}_$threads"
  start=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$dir/$name.cpu" \
    "$swarmrl" train --config "$config" --actors 2 --run "$name" --runs-dir "$dir" --seed 1 \
    --time-budget "$seconds" --set trainer.mode="$mode" --set trainer.learner_threads="$threads" \
    --set trainer.iterations=0 --set trainer.eval_episodes=0 --set transport.loopback_only=true \
    --domain "$domain" > "$dir/$name.log" 2>&1
  wall=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { print e - s }')
  csv="$dir/$name/progress.csv"
  steps=$(csv_last "$csv" timesteps_total)
  secs=$(csv_last "$csv" time_total_s)
  sps=$(awk -v a="$steps" -v b="$secs" 'BEGIN { printf "%.0f", a / b }')
  busy=$(awk -v w="$wall" '{ printf "%.2f", ($1 + $2) / w }' "$dir/$name.cpu")
  lag=$(csv_mean "$csv" policy_lag_mean)
  "$swarmrl" eval --config "$config" --policy "checkpoint:$dir/$name/checkpoints/best.ckpt" \
    --episodes 100 --seed 1000 --out "$dir/$name.eval" > "$dir/$name.eval.log" 2>&1
  cov=$(eval_field "$dir/$name.eval.log" full_coverage_rate)
  msteps=$(eval_field "$dir/$name.eval.log" mean_steps_complete)
  first_sps=${first_sps:-$sps}
  ratio=$(awk -v a="$sps" -v b="$first_sps" 'BEGIN { printf "%.2f", a / b }')
  rows+=("| $mode | $threads | $seconds | $steps | $sps | $ratio | $busy | $lag | $cov | $msteps |")
done
echo "config: $config; runs and logs in $dir"
echo "| trainer.mode | learner_threads | seconds | agent-steps | agent-steps/s | / first | cores busy | policy lag (mean) | full coverage (best.ckpt, 100 missions, seed 1000) | steps per COMPLETE |"
echo "|---|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
