#!/usr/bin/env bash
# Transport figures of every vendor pairing beside Cyclone's own ddsperf, for
# the same sample sizes, measured in one run on this host (two processes per
# measurement, loopback):
#   weight broadcast latency p50 / p99 for 0.8 MB and 8 MB samples, and
#   trajectory throughput in MB/s for 256 KiB fragments.
# ddsperf runs with deploy/cyclonedds.xml (the same large-sample settings the
# cyclonedds transport sets in code); its ping/pong gives round trips of the
# sample both ways, shown halved (one way) beside ours.
#
# usage: bench/transport_vs_ddsperf.sh [BUILD_DIR]   (default build/release)
# Prints a Markdown table; raw outputs go to $OUT (default a temp dir).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
bench=$build/bin/bench_transport
[ -x "$bench" ] || { echo "missing $bench: cmake --build $build --target bench_transport" >&2; exit 2; }
command -v ddsperf >/dev/null || { echo "missing ddsperf (Debian package cyclonedds-tools)" >&2; exit 2; }
out=${OUT:-$(mktemp -d /tmp/swarmrl_transport_bench.XXXXXX)}
mkdir -p "$out"
domain=${DOMAIN:-231}
profile="file://$PWD/deploy/cyclonedds.xml"

field() { sed -n "s/^$1: //p" "$2" | head -n 1; }
fmt() { awk -v v="$1" 'BEGIN { if (v == "" || v == "-") print "-"; else printf "%.2f", v }'; }

# pairs: "writer reader flags label"
pairs=(
  "fastdds fastdds  Fast DDS -> Fast DDS (SHM)"
  "fastdds fastdds --udp-only Fast DDS -> Fast DDS (UDP)"
  "cyclonedds cyclonedds  Cyclone -> Cyclone (UDP)"
  "fastdds cyclonedds  Fast DDS -> Cyclone (UDP)"
  "cyclonedds fastdds  Cyclone -> Fast DDS (UDP)"
)

echo "| writer -> reader | 0.8 MB p50 ms | 0.8 MB p99 ms | 8 MB p50 ms | 8 MB p99 ms | 256 KiB fragments MB/s |"
echo "|---|---|---|---|---|---|"
i=0
for p in "${pairs[@]}"; do
  read -r writer reader rest <<<"$p"
  flags=""
  if [[ $rest == --udp-only* ]]; then flags=--udp-only; rest=${rest#--udp-only }; fi
  label=$rest
  i=$((i + 1))
  small=$out/lat_small_$i.txt; large=$out/lat_large_$i.txt; thr=$out/thr_$i.txt
  "$bench" latency --writer "$writer" --reader "$reader" $flags --bytes 800000 --samples 40 --rate 10 \
    --domain "$domain" >"$small" 2>&1 || true
  "$bench" latency --writer "$writer" --reader "$reader" $flags --bytes 8000000 --samples 20 --rate 4 \
    --domain "$domain" >"$large" 2>&1 || true
  "$bench" throughput --writer "$writer" --reader "$reader" $flags --bytes 262144 --seconds 4 \
    --domain "$domain" >"$thr" 2>&1 || true
  echo "| $label | $(fmt "$(field latency_p50_ms "$small")") | $(fmt "$(field latency_p99_ms "$small")") |" \
       "$(fmt "$(field latency_p50_ms "$large")") | $(fmt "$(field latency_p99_ms "$large")") |" \
       "$(fmt "$(field throughput_MBps "$thr")") |"
done

# ddsperf ping/pong: per-second lines "... 50% Xus 90% Yus 99% Zus ..."; the
# median of the per-second medians and the largest per-second p99, halved.
ddsperf_latency() {  # size seconds rate -> "p50_ms p99_ms"
  local size=$1 secs=$2 rate=$3 log=$out/ddsperf_ping_$1.txt
  CYCLONEDDS_URI=$profile timeout $((secs + 10)) ddsperf -i "$domain" -D $((secs + 3)) pong \
    >"$out/ddsperf_pong_$size.txt" 2>&1 &
  local pong=$!
  sleep 0.5
  CYCLONEDDS_URI=$profile timeout $((secs + 10)) ddsperf -i "$domain" -D "$secs" ping "${rate}Hz" size "$size" \
    >"$log" 2>&1 || true
  wait "$pong" || true
  local p50 p99
  p50=$(awk '/ 50% / { for (k = 1; k <= NF; k++) if ($k == "50%") print $(k+1) + 0 }' "$log" | sort -n |
        awk '{ v[NR] = $1 } END { if (NR) printf "%.3f", v[int((NR + 1) / 2)] / 2000 }')
  p99=$(awk '/ 99% / { for (k = 1; k <= NF; k++) if ($k == "99%") print $(k+1) + 0 }' "$log" | sort -n |
        awk '{ v = $1 } END { if (NR) printf "%.3f", v / 2000 }')
  echo "${p50:--} ${p99:--}"
}
ddsperf_throughput() {  # size seconds -> MB/s (mean of the per-second rates after the first)
  local size=$1 secs=$2 log=$out/ddsperf_sub_$1.txt
  CYCLONEDDS_URI=$profile timeout $((secs + 10)) ddsperf -i "$domain" -D $((secs + 2)) sub >"$log" 2>&1 &
  local sub=$!
  sleep 0.5
  CYCLONEDDS_URI=$profile timeout $((secs + 10)) ddsperf -i "$domain" -D "$secs" pub size "$size" \
    >"$out/ddsperf_pub_$size.txt" 2>&1 || true
  wait "$sub" || true
  awk '/ size .* Mb\/s/ { for (k = 1; k <= NF; k++) if ($k == "Mb/s" && $(k-1) + 0 > 0 && !seen) { r[n++] = $(k-1) + 0; seen = 1 } seen = 0 }
       END { if (n < 2) { print "-"; exit } s = 0; for (k = 1; k < n; k++) s += r[k]; printf "%.1f\n", s / (n - 1) / 8 }' "$log"
}
read -r s50 s99 <<<"$(ddsperf_latency 800000 5 10)"
read -r l50 l99 <<<"$(ddsperf_latency 8000000 5 4)"
thr=$(ddsperf_throughput 262144 4)
echo "| ddsperf ping/pong, pub/sub (Cyclone, RTT/2) | $(fmt "$s50") | $(fmt "$s99") | $(fmt "$l50") | $(fmt "$l99") | $thr |"
echo
echo "raw outputs: $out"
