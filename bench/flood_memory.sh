#!/usr/bin/env bash
# Resident memory of a run under `swarmrl flood` (docs/results.md, "The flood
# over Cyclone DDS"): a learner and two actors of the tiny test config on
# loopback train for SECONDS while a flood writes RATE samples a second per
# topic and RTPS garbage; VmRSS of each process every 10 s to OUT/rss.tsv, and
# the growth per second (least squares from 60 s on) as the last line.
#
#   bench/flood_memory.sh [--transport V] [--rate HZ] [--seconds S] [--no-flood]
#                         [--no-garbage] [--domain D] [--out DIR]
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
swarmrl="${SWARMRL:-$root/build/release/bin/swarmrl}"
die() { echo "flood_memory.sh: $*" >&2; exit 2; }
vendor=cyclonedds rate=300 seconds=260 flood=1 garbage=(--garbage-to 127.0.0.1) domain=97 out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --transport) [ $# -ge 2 ] || die "--transport needs a value"; vendor=$2; shift ;;
    --rate) [ $# -ge 2 ] || die "--rate needs a value"; rate=$2; shift ;;
    --seconds) [ $# -ge 2 ] || die "--seconds needs a value"; seconds=$2; shift ;;
    --domain) [ $# -ge 2 ] || die "--domain needs a value"; domain=$2; shift ;;
    --out) [ $# -ge 2 ] || die "--out needs a value"; out=$2; shift ;;
    --no-flood) flood=0 ;;
    --no-garbage) garbage=() ;;
    *) die "unknown argument '$1'" ;;
  esac
  shift
done
[[ "$seconds" =~ ^[0-9]+$ ]] && [ "$seconds" -ge 90 ] || die "--seconds '$seconds': expected a whole number >= 90"
[ -x "$swarmrl" ] || die "no swarmrl binary at $swarmrl (make build, or SWARMRL=...)"
out=${out:-$root/runs/flood-memory-$vendor-$(date +%H%M%S)}
mkdir -p "$out" || die "cannot make $out"
config="$root/tests/integration/tiny.pbtxt"
common=(--config "$config" --run fm --transport "$vendor" --domain "$domain"
  --set trainer.iterations=0 --set trainer.time_budget_s="$seconds")
pids=()
if [ "$flood" = 1 ]; then
  "$swarmrl" flood --config "$config" --run fm --transport "$vendor" --domain "$domain" \
    --rate "$rate" --seconds $((seconds + 20)) "${garbage[@]}" >"$out/flood.log" 2>&1 &
  flood_pid=$!
else
  flood_pid=""
fi
"$swarmrl" learner "${common[@]}" --runs-dir "$out/runs" --quiet >"$out/learner.log" 2>&1 &
pids+=($!)
for id in 0 1; do
  "$swarmrl" actor "${common[@]}" --actor-id "$id" >"$out/actor$id.log" 2>&1 &
  pids+=($!)
done
rss() { awk '/VmRSS/{print $2}' "/proc/$1/status" 2>/dev/null || echo -; }
printf 't\tlearner_kb\tactor0_kb\tactor1_kb\tflood_kb\n' >"$out/rss.tsv"
for ((t = 0; t <= seconds - 10; t += 10)); do
  printf '%s\t%s\t%s\t%s\t%s\n' "$t" "$(rss "${pids[0]}")" "$(rss "${pids[1]}")" "$(rss "${pids[2]}")" \
    "$([ -n "$flood_pid" ] && rss "$flood_pid" || echo -)" >>"$out/rss.tsv"
  sleep 10
done
status=0
for p in "${pids[@]}"; do wait "$p" || status=1; done
[ -n "$flood_pid" ] && { kill -INT "$flood_pid" 2>/dev/null; wait "$flood_pid"; }
python3 - "$out/rss.tsv" "$vendor" "$status" <<'PY'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l[0].isdigit()]
rows = [r for r in rows if int(r[0]) >= 60]
t = [int(r[0]) for r in rows]
def slope(k):
    y = [int(r[k]) for r in rows if r[k].isdigit()]
    if len(y) != len(t) or len(t) < 2: return "-"
    mt, my = sum(t) / len(t), sum(y) / len(y)
    return "%.1f" % (sum((a - mt) * (b - my) for a, b in zip(t, y)) / sum((a - mt) ** 2 for a in t))
print("flood_memory: %s, growth KB/s from 60 s: learner %s, actor0 %s, actor1 %s, flood %s; processes %s"
      % (sys.argv[2], slope(1), slope(2), slope(3), slope(4), "ended by themselves" if sys.argv[3] == "0" else "FAILED"))
PY
exit "$status"
