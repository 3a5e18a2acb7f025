#!/usr/bin/env bash
# DDS across test hosts in network namespaces, below swarmrl: proves the
# plumbing of netns.sh that the multi-host training tests stand on.
#   1. multicast network: Cyclone's ddsperf ping on h1 finds pong on h2 by
#      SPDP multicast and round trips samples;
#   2. network without multicast: the same pair finds no one;
#   3. without multicast but with static peers (CYCLONEDDS_URI): round trips.
# Exit 0 when all three hold; prints what failed otherwise. As root. Bounded:
# every ddsperf has a duration and a timeout.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
# shellcheck source=netns.sh
source "$here/netns.sh"

P=$(netns_prefix)
out=$(mktemp -d /tmp/swarmrl-dds-netns.XXXXXX)
trap 'netns_down "$P"; rm -rf "$out"' EXIT
trap 'exit 130' INT TERM
netns_sweep

# ping_pong NAME: ddsperf pong on h2, ping on h1; prints the ping count.
ping_pong() {
  netns_exec "$P" 2 timeout 10 ddsperf -D 5 pong >"$out/$1.pong" 2>&1 &
  local pong=$!
  sleep 0.5
  netns_exec "$P" 1 timeout 10 ddsperf -D 3 ping >"$out/$1.ping" 2>&1
  wait $pong
  # ddsperf prints "... cnt N" once a second for the round trips it timed.
  awk '/ cnt /{for (i = 1; i < NF; i++) if ($i == "cnt") c = $(i + 1)} END {print c + 0}' "$out/$1.ping"
}

fail=0
netns_up "$P" 2 || { echo "dds_netns: could not make the namespaces" >&2; exit 1; }
n=$(ping_pong multicast)
echo "dds_netns: multicast network: $n round trips h1<->h2"
[ "$n" -gt 100 ] || { echo "dds_netns: FAIL: no round trips over multicast discovery" >&2; cat "$out/multicast.ping" >&2; fail=1; }
netns_down "$P"

netns_up "$P" 2 --no-multicast || exit 1
n=$(ping_pong nomcast)
echo "dds_netns: network without multicast, no peers: $n round trips"
[ "$n" -eq 0 ] || { echo "dds_netns: FAIL: discovery worked although multicast is off" >&2; fail=1; }

export CYCLONEDDS_URI="<CycloneDDS><Domain><General><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"$(netns_addr 1)\"/><Peer address=\"$(netns_addr 2)\"/></Peers></Discovery></Domain></CycloneDDS>"
n=$(ping_pong peers)
echo "dds_netns: network without multicast, static peers: $n round trips"
[ "$n" -gt 100 ] || { echo "dds_netns: FAIL: no round trips with static peers" >&2; cat "$out/peers.ping" >&2; fail=1; }
exit $fail
