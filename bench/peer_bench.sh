#!/usr/bin/env bash
# swarmrl's PPO trainer beside a PyTorch PPO (bench/peer_ppo.py, CleanRL's
# style, on swarmrl.VecEnv) on the same config, the same wall time and the
# same 2 cores; both evaluated by `swarmrl eval` on the same 100 missions
# (seed 1000, sampled actions, the latest weights of each). Then VecEnv's
# throughput beside `swarmrl bench env`. `make bench-peer SECONDS=600`.
#   bench/peer_bench.sh [SECONDS] [BUILD]     (defaults 600, build/release)
# Prints `name: value` lines; the runs stay in $OUT (default a temporary
# directory, printed first).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_BUDGET=${1:-600}
BUILD=${2:-build/release}
CONFIG=${CONFIG:-configs/quickstart.pbtxt}
EPISODES=${EPISODES:-100}
EVAL_SEED=${EVAL_SEED:-1000}
PYTHON=/usr/bin/python3  # Debian's: python3-numpy, python3-torch and the module's ABI
SWARMRL=$BUILD/bin/swarmrl
OUT=${OUT:-$(mktemp -d /tmp/peer_bench.XXXXXX)}
mkdir -p "$OUT"
echo "out: $OUT"
source bench/progress_csv.sh

# 1. Dependencies: bootstrap's packages, and PyTorch for the peer only.
bash deploy/bootstrap.sh
if ! "$PYTHON" -c 'import torch' 2>/dev/null; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "peer_bench: python3-torch is missing; run as root: apt-get install -y python3-torch" >&2
    exit 1
  fi
  echo "peer_bench: installing python3-torch"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends python3-torch
fi

# 2. Build the binary and the module only.
test -f "$BUILD/build.ninja" || cmake --preset "$(basename "$BUILD")"
cmake --build "$BUILD" --target swarmrl swarmrl_python
export PYTHONPATH=$BUILD/python${PYTHONPATH:+:$PYTHONPATH}

# 3. Train both for the same wall time. swarmrl's own evaluation after
# training is skipped (trainer.eval_episodes=0): both are evaluated below.
"$SWARMRL" train --config "$CONFIG" --local --time-budget "$SECONDS_BUDGET" \
  --runs-dir "$OUT" --run swarmrl --set trainer.eval_episodes=0 > "$OUT/swarmrl_train.log" 2>&1
# libgomp's threads spin at their barriers; on 2 cores shared with anything
# else that cost a [64, 64] minibatch update 3x its time (75 ms against 23
# ms, measured 2026-12-22 under load), so the peer's threads wait passively
# unless OMP_WAIT_POLICY says otherwise.
OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE} \
"$PYTHON" bench/peer_ppo.py --config "$CONFIG" --seconds "$SECONDS_BUDGET" --threads 2 \
  --checkpoint "$OUT/peer.ckpt" --stats "$OUT/peer_stats.json" > "$OUT/peer_train.log" 2>&1

# 4. The same missions for both.
for name in swarmrl peer; do
  ckpt=$OUT/peer.ckpt
  [ "$name" = swarmrl ] && ckpt=$OUT/swarmrl/checkpoints/latest.ckpt
  "$SWARMRL" eval --config "$CONFIG" --policy "checkpoint:$ckpt" --episodes "$EPISODES" \
    --seed "$EVAL_SEED" --out "$OUT/eval-$name" > "$OUT/eval-$name.log"
done

# 5. VecEnv beside the C++ env bench (random actions, one thread, same
# config). The C++ bench computes no action mask, so VecEnv is measured
# without it (NO_MASK) beside it, and once more with the config's mask.
"$SWARMRL" bench env --config "$CONFIG" --seconds 3 > "$OUT/env_bench.txt"
"$PYTHON" bench/vecenv_bench.py --config "$CONFIG" --set model.action_mask=NO_MASK \
  --seconds 3 > "$OUT/vecenv_bench.txt"
"$PYTHON" bench/vecenv_bench.py --config "$CONFIG" --seconds 3 > "$OUT/vecenv_masked_bench.txt"

# 6. The figures, one `name: value` a line.
csv=$OUT/swarmrl/progress.csv
"$PYTHON" - "$OUT" "$(csv_last "$csv" timesteps_total)" "$(csv_last "$csv" time_total_s)" \
  "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "learn_time_s") c = i; next }
              c { s += $c } END { print s + 0 }' "$csv")" <<'PY'
import json, sys
out, timesteps, elapsed, learn_s = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
peer = json.load(open(f"{out}/peer_stats.json"))
reports = {n: json.load(open(f"{out}/eval-{n}/report.json")) for n in ("swarmrl", "peer")}
def last_value(path, name):
    for line in open(path):
        if line.startswith(name + ":"):
            value = float(line.split(":")[1])
    return value
rows = [
    ("swarmrl_agent_steps_per_s", timesteps / elapsed),
    ("peer_agent_steps_per_s", peer["agent_steps"] / peer["wall_s"]),
    ("swarmrl_full_coverage_rate", reports["swarmrl"]["full_coverage_rate"]),
    ("peer_full_coverage_rate", reports["peer"]["full_coverage_rate"]),
    ("swarmrl_agent_steps", timesteps),
    ("peer_agent_steps", peer["agent_steps"]),
    ("swarmrl_update_us_per_agent_step", 1e6 * learn_s / timesteps),
    ("peer_update_us_per_agent_step", 1e6 * peer["update_s"] / peer["agent_steps"]),
]
for n in ("swarmrl", "peer"):
    r = reports[n]
    rows += [(f"{n}_mean_steps_complete", r["mean_steps_complete"]),
             (f"{n}_cross_bad", r["wind_load"]["bad"]["CROSS"]),
             (f"{n}_cross_good", r["wind_load"]["good"]["CROSS"])]
vec = last_value(f"{out}/vecenv_bench.txt", "vecenv_agent_steps_per_s")
env = last_value(f"{out}/env_bench.txt", "env_agent_steps_per_s")
masked = last_value(f"{out}/vecenv_masked_bench.txt", "vecenv_agent_steps_per_s")
rows += [("vecenv_masked_agent_steps_per_s", masked), ("env_agent_steps_per_s", env),
         ("vecenv_agent_steps_per_s", vec), ("vecenv_over_env", vec / env)]
for name, value in rows:
    if value is None:
        print(f"{name}: n/a")
    elif abs(value) >= 1000:
        print(f"{name}: {value:.0f}")
    else:
        print(f"{name}: {value:.4g}")
PY
