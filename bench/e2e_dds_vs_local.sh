#!/usr/bin/env bash
# End-to-end training throughput: learner + N actor processes over DDS beside
# `swarmrl train --local` (same config, same seed, same worker count), run
# back to back. Prints the mean per-iteration steps/s of each (iterations 2..N,
# so start-up and discovery are excluded), their ratio (target >= 0.9) and the
# learner's mean share of wall time waiting on the transport. SECURITY=1 adds
# a third run, the same over DDS with DDS-Security on (`swarmrl security init`
# into a temporary directory), and its ratio to the unsecured DDS run.
#   bench/e2e_dds_vs_local.sh [BUILD_DIR] [ITERATIONS] [ACTORS] [VENDOR]
set -euo pipefail
build=${1:-build/release}
iterations=${2:-4}
actors=${3:-2}
vendor=${4:-fastdds}
swarmrl="$build/bin/swarmrl"
config=${CONFIG:-configs/paper.pbtxt}
dir=$(mktemp -d /tmp/swarmrl_e2e.XXXXXX)
trap 'rm -rf "$dir"' EXIT
domain=${SWARMRL_BENCH_DOMAIN:-229}  # secured runs need a domain id <= 230

common=(--config "$config" --iterations "$iterations" --set trainer.time_budget_s=0 --seed 1
        --set actor.num_actors="$actors" --runs-dir "$dir")
"$swarmrl" train "${common[@]}" --local --run local > "$dir/local.log" 2>&1
"$swarmrl" train "${common[@]}" --actors "$actors" --run dds --transport "$vendor" --domain "$domain" \
  > "$dir/dds.log" 2>&1

# shellcheck source=progress_csv.sh
source "$(dirname "$0")/progress_csv.sh"
# means over iterations 2..N: start-up and discovery left out
local_sps=$(csv_mean "$dir/local/progress.csv" steps_per_s 1 %.1f)
dds_sps=$(csv_mean "$dir/dds/progress.csv" steps_per_s 1 %.1f)
wait_share=$(csv_mean "$dir/dds/progress.csv" transport_wait_share 1 %.3f)
echo "config: $config, $iterations iterations, $actors actors, vendor $vendor"
echo "local_steps_per_s: $local_sps"
echo "dds_steps_per_s: $dds_sps"
echo "learner_transport_wait_share: $wait_share"
awk -v a="$dds_sps" -v b="$local_sps" 'BEGIN { printf "dds_over_local_ratio: %.3f\n", a / b }'
if [ "${SECURITY:-0}" = 1 ]; then
  "$swarmrl" security init --dir "$dir/security" --actors "$actors" > /dev/null
  "$swarmrl" train "${common[@]}" --actors "$actors" --run secure --transport "$vendor" --domain "$domain" \
    --security "$dir/security" > "$dir/secure.log" 2>&1
  secure_sps=$(csv_mean "$dir/secure/progress.csv" steps_per_s 1 %.1f)
  echo "secure_dds_steps_per_s: $secure_sps"
  awk -v a="$secure_sps" -v b="$dds_sps" 'BEGIN { printf "secure_over_dds_ratio: %.3f\n", a / b }'
fi
