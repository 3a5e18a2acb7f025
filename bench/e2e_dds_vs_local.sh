#!/usr/bin/env bash
# End-to-end training throughput: learner + N actor processes over DDS beside
# `swarmrl train --local` (same config, same seed, same worker count), run
# back to back. Prints the mean per-iteration steps/s of each (iterations 2..N,
# so start-up and discovery are excluded), their ratio (target >= 0.9) and the
# learner's mean share of wall time waiting on the transport.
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
domain=${SWARMRL_BENCH_DOMAIN:-230}

common=(--config "$config" --iterations "$iterations" --set trainer.time_budget_s=0 --seed 1
        --set actor.num_actors="$actors" --runs-dir "$dir")
"$swarmrl" train "${common[@]}" --local --run local > "$dir/local.log" 2>&1
"$swarmrl" train "${common[@]}" --actors "$actors" --run dds --transport "$vendor" --domain "$domain" \
  > "$dir/dds.log" 2>&1

# mean of a progress.csv column over rows 2..N
mean_col() {
  awk -F, -v col="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
                       NR > 2 && c { s += $c; n++ } END { if (n) printf "%.1f", s / n; else print "nan" }' "$1"
}
local_sps=$(mean_col "$dir/local/progress.csv" steps_per_s)
dds_sps=$(mean_col "$dir/dds/progress.csv" steps_per_s)
wait_share=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "transport_wait_share") c = i; next }
                      NR > 2 { s += $c; n++ } END { printf "%.3f", s / n }' "$dir/dds/progress.csv")
echo "config: $config, $iterations iterations, $actors actors, vendor $vendor"
echo "local_steps_per_s: $local_sps"
echo "dds_steps_per_s: $dds_sps"
echo "learner_transport_wait_share: $wait_share"
awk -v a="$dds_sps" -v b="$local_sps" 'BEGIN { printf "dds_over_local_ratio: %.3f\n", a / b }'
