#!/usr/bin/env bash
# Training throughput by swarm size (issue 27, docs/results.md "Scaling"):
# the learner and 2 actor processes over Fast DDS on loopback, as `make
# train` runs them, with the quickstart's network and learner and the LOCAL
# observation, for 2 UAVs on 10 x 10, 8 on 20 x 20 and 16 on 32 x 32, one
# after another in one run. Prints one `name: value` line per size: the mean
# agent-steps/s of the iterations after the first 5 (warm-up).
#
#   bench/train_scaling.sh [SECONDS] [SWARMRL_BINARY]     (default 60 s a size)
set -euo pipefail

seconds=${1:-60}
bin=${2:-build/release/bin/swarmrl}
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "train_scaling.sh: SECONDS '$seconds': expected a whole number" >&2; exit 2; }
[ -x "$bin" ] || { echo "train_scaling.sh: no swarmrl binary at $bin" >&2; exit 2; }
root="$(cd "$(dirname "$0")/.." && pwd)"
runs=$(mktemp -d)
trap 'rm -rf "$runs"' EXIT

for size in "2 10 3" "8 20 12" "16 32 30"; do
  read -r uavs side obstacles <<< "$size"
  "$bin" train --config "$root/configs/quickstart.pbtxt" --actors 2 --runs-dir "$runs" \
    --run "n$uavs" --time-budget "$seconds" --set transport.loopback_only=true \
    --set trainer.eval_episodes=0 --set env.observation=LOCAL --set env.num_uavs="$uavs" \
    --set env.width="$side" --set env.height="$side" --set env.num_obstacles="$obstacles" \
    --domain $((120 + uavs)) > "$runs/n$uavs.log" 2>&1 ||
    { tail -5 "$runs/n$uavs.log" >&2; echo "train_scaling.sh: the run of $uavs UAVs failed" >&2; exit 1; }
  python3 - "$runs/n$uavs/progress.csv" "$uavs" "$side" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))[5:]
if not rows:
    sys.exit("train_scaling.sh: fewer than 6 iterations in %s: give it more seconds" % sys.argv[1])
steps = sum(float(r["timesteps_total"]) for r in rows[-1:]) - float(rows[0]["timesteps_total"])
wall = float(rows[-1]["time_total_s"]) - float(rows[0]["time_total_s"])
print("train_%s_uavs_%sx%s_agent_steps_per_s: %.0f  (%d iterations)" %
      (sys.argv[2], sys.argv[3], sys.argv[3], steps / wall, len(rows)))
EOF
done
