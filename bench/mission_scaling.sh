#!/usr/bin/env bash
# Fielded missions by swarm size (issue 27, docs/results.md "Scaling"):
# `swarmrl bench mission` for 2, 4, 8, 16 and 32 UAVs (one `swarmrl uav`
# process and one DDS participant each) on 32 x 32 with the LOCAL
# observation (at most 200 steps a mission), Fast DDS and Cyclone DDS, unsecured and with DDS-Security
# (keys made by `swarmrl security init`). Prints bench mission's lines
# (step latency p50/p99, UAVs lost, join time) under one heading per setup.
#
#   [VENDORS="fastdds cyclonedds"] bench/mission_scaling.sh [EPISODES] [SWARMRL_BINARY]   (default 2 episodes a size)
set -euo pipefail

episodes=${1:-2}
bin=${2:-build/release/bin/swarmrl}
[[ "$episodes" =~ ^[0-9]+$ ]] && [ "$episodes" -ge 1 ] ||
  { echo "mission_scaling.sh: EPISODES '$episodes': expected a whole number >= 1" >&2; exit 2; }
[ -x "$bin" ] || { echo "mission_scaling.sh: no swarmrl binary at $bin" >&2; exit 2; }
root="$(cd "$(dirname "$0")/.." && pwd)"
keys=$(mktemp -d)
trap 'rm -rf "$keys"' EXIT
"$bin" security init --dir "$keys" --actors 0 --uavs 32 > /dev/null

sizes=(2 4 8 16 32)
domain=60
for vendor in ${VENDORS:-fastdds cyclonedds}; do
  for secure in no yes; do
    echo "== $vendor, security $secure"
    flags=()
    [ "$secure" = yes ] && flags+=(--security "$keys")
    "$bin" bench mission --config "$root/configs/quickstart.pbtxt" --uavs "${sizes[@]}" \
      --episodes "$episodes" --transport "$vendor" --domain "$domain" "${flags[@]}" \
      --set env.observation=LOCAL --set env.width=32 --set env.height=32 \
      --set env.num_obstacles=30 --set env.max_steps=200 --set mission.join_timeout_s=60 \
      > "$keys/out.txt" 2>&1 || status=$?
    grep -E '^(swarm:|uavs?_[0-9]+_)' "$keys/out.txt" || true
    # A size that fails (UAVs that never joined, say) ends that setup's
    # sizes; say why and go on with the next setup.
    if [ "${status:-0}" -ne 0 ]; then
      grep -E 'did not join|error' "$keys/out.txt" | grep -v DDS-Security | head -3
      echo "($vendor, security $secure: stopped at the size above, exit ${status})"
    fi
    unset status
    domain=$((domain + 1))
  done
done
