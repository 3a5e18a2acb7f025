#!/usr/bin/env bash
# Trains one config on N seeds, one after another, evaluates each seed's best
# and latest checkpoint, sampled and greedy, on missions none of them trained
# on, beside the planners on the same missions, and prints one row per seed
# and evaluation, the min / median / max of every metric, and whether each
# target of the config holds on every seed (docs/results.md, "Seeds").
#
#   bench/seeds.sh CONFIG N [--local | --actors K] [options] [-- TRAIN FLAGS...]
#     --local             train in one process (no DDS)
#     --actors K          a learner and K actor processes over Fast DDS on
#                         loopback, as `make train` runs (default: 2)
#     --first-seed S      seeds S .. S+N-1 (default 0)
#     --out DIR           where runs, evaluations and the summary go
#                         (default runs/seeds-<config stem>); several calls
#                         into one DIR add seeds to one summary
#     --time-budget SEC   training wall time per seed (default: the config's)
#     --iterations N      stop each training after N iterations instead
#     --timesteps N       stop each training after N agent-steps instead (what
#                         a shared machine's wall time does not change)
#     --eval-seed S       seed of the evaluation missions (default 1000)
#     --episodes M        evaluation missions (default 100)
#     --targets NAME      quickstart | unmasked | dynamic | none (default:
#                         from the config's file name)
#     --summary-only      train nothing: print the summary of DIR
#   Flags after `--` go to every `swarmrl train` (e.g. --set ppo.entropy_coeff=0.01).
#
# Resumable: a seed whose training finished is not trained again, an
# evaluation already written is not redone, and a training that was stopped
# goes on from its latest checkpoint (`swarmrl train --resume`). So it can run
# in the background (nohup) and be started again after an interruption.
# Exit 0 when every seed trained and was evaluated (whatever the targets
# say: the summary's last line does); nonzero on bad arguments or a failed
# command.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
swarmrl="${SWARMRL:-$root/build/release/bin/swarmrl}"

usage() { sed -n '2,28p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
die() { echo "seeds.sh: $*" >&2; exit 2; }

[ $# -ge 1 ] || usage
case "$1" in -h | --help) usage ;; esac
[ $# -ge 2 ] || die "expected CONFIG N, got only '$1'"
config="$1"
count="$2"
shift 2
[ -f "$config" ] || die "config '$config' is not a file"
[[ "$count" =~ ^[0-9]+$ ]] && [ "$count" -ge 1 ] || die "N='$count': expected a whole number >= 1"

mode=dds actors=2 first_seed=0 out="" budget="" iterations="" timesteps="" eval_seed=1000 episodes=100
targets="" summary_only=0
train_flags=()
number() { [[ "$2" =~ ^[0-9]+$ ]] || die "$1 '$2': expected a whole number"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --local) mode=local ;;
    --actors) [ $# -ge 2 ] || die "--actors needs a value"; number --actors "$2"; mode=dds actors="$2"; shift ;;
    --first-seed) [ $# -ge 2 ] || die "--first-seed needs a value"; number --first-seed "$2"; first_seed="$2"; shift ;;
    --out) [ $# -ge 2 ] || die "--out needs a value"; out="$2"; shift ;;
    --time-budget) [ $# -ge 2 ] || die "--time-budget needs a value"; number --time-budget "$2"; budget="$2"; shift ;;
    --iterations) [ $# -ge 2 ] || die "--iterations needs a value"; number --iterations "$2"; iterations="$2"; shift ;;
    --timesteps) [ $# -ge 2 ] || die "--timesteps needs a value"; number --timesteps "$2"; timesteps="$2"; shift ;;
    --eval-seed) [ $# -ge 2 ] || die "--eval-seed needs a value"; number --eval-seed "$2"; eval_seed="$2"; shift ;;
    --episodes) [ $# -ge 2 ] || die "--episodes needs a value"; number --episodes "$2"; episodes="$2"; shift ;;
    --targets) [ $# -ge 2 ] || die "--targets needs a value"; targets="$2"; shift ;;
    --summary-only) summary_only=1 ;;
    --) shift; train_flags=("$@"); break ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
  shift
done

stem="$(basename "$config" .pbtxt)"
[ -n "$out" ] || out="runs/seeds-$stem"
if [ -z "$targets" ]; then
  case "$stem" in
    quickstart*) targets=quickstart ;;
    unmasked*) targets=unmasked ;;
    dynamic*) targets=dynamic ;;
    *) targets=none ;;
  esac
fi
case "$targets" in quickstart | unmasked | dynamic | none) ;; *)
  die "--targets '$targets': expected quickstart, unmasked, dynamic or none" ;;
esac
[ -x "$swarmrl" ] || die "no swarmrl binary at $swarmrl (make build-cli, or set SWARMRL)"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
log() { echo "[seeds $(date +%H:%M:%S)] $*" >&2; }

# The planners on the evaluation missions, once per directory.
planners=(baseline-wind)
[ "$targets" = dynamic ] && planners+=(baseline-replan)
evaluate() {  # evaluate DIR CONFIG POLICY [--deterministic]
  local dir="$1" cfg="$2" policy="$3"
  shift 3
  [ -f "$dir/report.json" ] && return 0
  mkdir -p "$(dirname "$dir")"
  "$swarmrl" eval --config "$cfg" --policy "$policy" --episodes "$episodes" --seed "$eval_seed" \
    --out "$dir.tmp" "$@" > "$dir.log" 2>&1 || { cat "$dir.log" >&2; die "evaluation $dir failed"; }
  rm -rf "$dir" && mv "$dir.tmp" "$dir"
}

if [ "$summary_only" -eq 0 ]; then
  for p in "${planners[@]}"; do
    evaluate "$out/planners/$p" "$config" "$p"
  done
  for ((s = first_seed; s < first_seed + count; ++s)); do
    seed_dir="$out/seed_$s"
    run="$seed_dir/run"
    mkdir -p "$seed_dir"
    if [ ! -f "$seed_dir/trained" ]; then
      flags=(--config "$config" --runs-dir "$seed_dir" --run run --seed "$s")
      [ "$mode" = local ] && flags+=(--local)
      [ "$mode" = dds ] && flags+=(--actors "$actors" --set transport.loopback_only=true)
      [ -n "$budget" ] && flags+=(--time-budget "$budget")
      [ -n "$iterations" ] && flags+=(--iterations "$iterations")
      [ -n "$timesteps" ] && flags+=(--timesteps "$timesteps")
      if [ -f "$run/checkpoints/latest.ckpt" ]; then
        log "seed $s: resuming its training ($mode)"
        flags+=(--resume)
      else
        rm -rf "$run"
        log "seed $s: training ($mode)"
      fi
      "$swarmrl" train "${flags[@]}" "${train_flags[@]}" > "$seed_dir/train.log" 2>&1 ||
        { tail -20 "$seed_dir/train.log" >&2; die "seed $s: training failed ($seed_dir/train.log)"; }
      echo "$mode" > "$seed_dir/mode"
      touch "$seed_dir/trained"
    fi
    for ckpt in best latest; do
      evaluate "$seed_dir/eval_${ckpt}_sampled" "$run/config.pbtxt" "checkpoint:$run/checkpoints/$ckpt.ckpt"
      evaluate "$seed_dir/eval_${ckpt}_greedy" "$run/config.pbtxt" "checkpoint:$run/checkpoints/$ckpt.ckpt" \
        --deterministic
    done
    log "seed $s: evaluated"
  done
fi

python3 "$here/seeds_summary.py" "$out" "$targets" | tee "$out/summary.md"
