#!/usr/bin/env bash
# Issue 14 part 3: a fielded mission loses a UAV and the survivors finish.
# N missions (seeds 2000..2000+N-1), each `swarmrl mission --launch` with one
# `swarmrl uav` process per UAV over DDS; UAV K's process is SIGKILLed before
# step T. Prints one line per mission (exit code, outcome, steps, coverage,
# which UAVs failed) and how many the survivors completed.
#   bench/mission_survivors.sh CONFIG CHECKPOINT [K] [T] [N] [BUILD_DIR]
set -euo pipefail
config=${1:?usage: mission_survivors.sh CONFIG CHECKPOINT [K] [T] [N] [BUILD_DIR]}
checkpoint=${2:?checkpoint}
kill_uav=${3:-1}
at_step=${4:-20}
missions=${5:-20}
swarmrl=${6:-build/release}/bin/swarmrl
dir=$(mktemp -d /tmp/swarmrl_survivors.XXXXXX)
domain=${SWARMRL_BENCH_DOMAIN:-70}
complete=0
for ((i = 0; i < missions; i++)); do
  seed=$((2000 + i))
  code=0
  "$swarmrl" mission --config "$config" --checkpoint "$checkpoint" --launch --kill-uav "$kill_uav" \
    --at-step "$at_step" --seed "$seed" --log "$dir/$seed.jsonl" --mission "survivors$i" \
    --domain "$domain" > "$dir/$seed.out" 2>&1 || code=$?
  end=$(tail -1 "$dir/$seed.jsonl" | python3 -c 'import json, sys
e = json.load(sys.stdin)
print(e["reason"], e["steps"], round(e["coverage"], 3), e["failed"])')
  echo "seed $seed exit $code $end"
  [[ $end == COMPLETE* ]] && complete=$((complete + 1))
done
echo "survivors completed $complete of $missions missions (UAV $kill_uav killed before step $at_step); logs in $dir"
