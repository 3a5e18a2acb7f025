#!/usr/bin/env bash
# Env throughput by swarm size and grid, both observations (issue 27 part 4):
# `swarmrl bench env` (random actions, agent-steps per second of one thread's
# CPU time) for N in {2,4,8,16,32,64} UAVs on square grids of side
# {10,20,32,64}, observation PAPER and LOCAL (its default sizes), pinned to
# one core (taskset -c 0 where available) and niced, so it can run beside
# training. Writes docs/figures/env_scaling.md (the table) and
# docs/figures/env_scaling.png (gnuplot), and prints the table.
#
#   bench/env_scaling.sh [SWARMRL_BINARY] [OUT_DIR]
#   SECONDS_EACH=2 ENVS=16 NOTE="measured while ..." bench/env_scaling.sh
set -euo pipefail

bin=${1:-build/release/bin/swarmrl}
out=${2:-docs/figures}
seconds=${SECONDS_EACH:-2}
envs=${ENVS:-16}
note=${NOTE:-}
uavs=(2 4 8 16 32 64)
sides=(10 20 32 64)
kinds=(PAPER LOCAL)

pin=()
if command -v taskset > /dev/null; then pin=(taskset -c 0); fi
mkdir -p "$out"
data="$out/env_scaling.dat"  # N side PAPER LOCAL (agent-steps/s, - if refused)
: > "$data"
refusals=$(mktemp)
trap 'rm -f "$refusals"' EXIT

# One measurement: prints agent-steps/s, or "refused: <why>" when the rules
# refuse the scenario (e.g. a side shorter than ceil(N/4)).
measure() {
  local n=$1 side=$2 kind=$3 log
  if ! log=$("${pin[@]}" nice -n 15 "$bin" bench env --seconds "$seconds" --envs "$envs" \
      --set env.num_uavs="$n" --set env.width="$side" --set env.height="$side" \
      --set env.observation="$kind" 2>&1); then
    echo "refused: $(echo "$log" | grep -m1 'expected')"
    return
  fi
  echo "$log" | awk '/^env_agent_steps_per_s:/ {print $2}'
}

for n in "${uavs[@]}"; do
  for side in "${sides[@]}"; do
    row="$n $side"
    for kind in "${kinds[@]}"; do
      r=$(measure "$n" "$side" "$kind")
      case $r in refused*) row="$row -";; *) row="$row $r";; esac
      if [[ $r == refused* ]]; then echo "- $n UAVs on ${side}x${side}, $kind: $r" >> "$refusals"; fi
    done
    echo "$row" >> "$data"
  done
done

# The table: M agent-steps/s per core and ns per agent-step.
{
  echo "# Env throughput by swarm size and grid"
  echo
  echo "\`bench/env_scaling.sh\`: \`swarmrl bench env\` (random actions, $envs envs, ${seconds} s each),"
  echo "one thread pinned to one core (${pin[*]:-no taskset}), agent-steps per second of CPU time."
  [[ -n $note ]] && echo "$note"
  echo "Host: $(nproc) cores, $(uname -m); $(date -u +%Y-%m-%d)."
  echo
  echo "| UAVs | grid | PAPER M agent-steps/s | PAPER ns/agent-step | LOCAL M agent-steps/s | LOCAL ns/agent-step |"
  echo "|---|---|---|---|---|---|"
  while read -r n side paper local; do
    cell() { [[ $1 == - ]] && echo "refused | -" || awk -v r="$1" 'BEGIN {printf "%.2f | %.0f", r / 1e6, 1e9 / r}'; }
    echo "| $n | ${side}x${side} | $(cell "$paper") | $(cell "$local") |"
  done < "$data"
  echo
  echo "\"refused\": the rules refuse the scenario (docs/environment.md, Reset rule 2: a side"
  echo "shorter than ceil(N/4), or sides that cannot give every UAV a distinct start)."
  sort -u "$refusals"
  local_2_10=$(awk '$1 == 2 && $2 == 10 {print $4}' "$data")
  local_32_64=$(awk '$1 == 32 && $2 == 64 {print $4}' "$data")
  local_16_32=$(awk '$1 == 16 && $2 == 32 {print $4}' "$data")
  ns_small=$(awk -v a="$local_2_10" 'BEGIN {printf "%.0f", 1e9 / a}')
  ns_large=$(awk -v b="$local_32_64" 'BEGIN {printf "%.0f", 1e9 / b}')
  ratio=$(awk -v a="$ns_small" -v b="$ns_large" 'BEGIN {r = a / b; if (r < 1) r = 1 / r; printf "%.2f", r}')
  ratio_ok=$(awk -v r="$ratio" 'BEGIN {if (r <= 1.5) print "met"; else print "missed"}')
  rate=$(awk -v c="$local_16_32" 'BEGIN {printf "%.2f", c / 1e6}')
  rate_ok=$(awk -v c="$local_16_32" 'BEGIN {if (c >= 5e6) print "met"; else print "missed"}')
  echo
  echo "Targets (LOCAL):"
  echo "- cost per agent-step, 2 UAVs on 10x10 vs 32 UAVs on 64x64: $ns_small vs $ns_large ns, ratio $ratio (target <= 1.5: $ratio_ok)"
  echo "- 16 UAVs on 32x32: $rate M agent-steps/s per core (target >= 5: $rate_ok)"
} > "$out/env_scaling.md"
cat "$out/env_scaling.md"

# The figure: agent-steps/s against N, one line per grid and observation.
plot=$(mktemp)
for side in "${sides[@]}"; do
  for col in 3 4; do
    awk -v s="$side" -v c="$col" '$2 == s && $c != "-" {print $1, $c / 1e6}' "$data"
    echo; echo
  done
done > "$plot"
{
  echo "set terminal pngcairo size 900,560 noenhanced"
  echo "set output '$out/env_scaling.png'"
  echo "set title 'Env agent-steps/s per core (random actions)'"
  echo "set xlabel 'UAVs'; set ylabel 'M agent-steps/s'; set logscale xy; set grid"
  echo "set xtics (2, 4, 8, 16, 32, 64); set key outside right"
  printf "plot "
  i=0
  for side in "${sides[@]}"; do
    for kind in "${kinds[@]}"; do
      dash=$([[ $kind == PAPER ]] && echo 2 || echo 1)
      printf "'%s' index %d using 1:2 with linespoints lw 2 dt %d lc %d title '%s %sx%s', " \
        "$plot" "$i" "$dash" $((i / 2 + 1)) "$kind" "$side" "$side"
      i=$((i + 1))
    done
  done
  echo "1/0 notitle"
} | gnuplot
rm -f "$plot"
echo "wrote $out/env_scaling.md and $out/env_scaling.png"
