#!/usr/bin/env bash
# deploy/fastdds_loopback.xml really keeps Fast DDS on 127.0.0.1: a learner
# with that profile runs on a test host (netns.sh) that also has eth0
# (10.77.0.1); no socket of it may be bound to eth0's address, while without
# the profile one is (the control: Fast DDS's default uses every interface).
# Usage: loopback_profile.sh SWARMRL. Exit 0 when both hold. As root.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
# shellcheck source=netns.sh
source "$here/netns.sh"
swarmrl=${1:?usage: loopback_profile.sh SWARMRL}
P=$(netns_prefix)
tmp=$(mktemp -d /tmp/swarmrl-loopback.XXXXXX)
trap 'netns_down "$P"; rm -rf "$tmp"' EXIT
trap 'exit 130' INT TERM
netns_sweep
netns_up "$P" 1 || exit 1

# bound_addresses [--set ...]: local addresses of the learner's UDP sockets
bound_addresses() {
  netns_exec "$P" 1 timeout 4 "$swarmrl" learner --config "$here/tiny.pbtxt" --run lo --runs-dir "$tmp" \
    --quiet "$@" >"$tmp/learner.log" 2>&1 &
  local pid=$! i
  for ((i = 0; i < 40; i++)); do
    ip netns exec "${P}h1" ss -uanp 2>/dev/null | grep -q swarmrl && break
    sleep 0.1
  done
  sleep 0.5
  ip netns exec "${P}h1" ss -uanp 2>/dev/null | awk '/swarmrl/ {print $4}' | sort -u
  # The learner is a grandchild of the wrapper: end what runs in the host.
  kill $(ip netns pids "${P}h1") 2>/dev/null
  wait "$pid" 2>/dev/null
}

fail=0
default=$(bound_addresses)
echo "loopback_profile: without profile: $(echo $default)"
echo "$default" | grep -q "^$(netns_addr 1):" || { echo "loopback_profile: FAIL: control bound nothing to eth0" >&2; fail=1; }
profiled=$(bound_addresses --set "transport.profile=\"$root/deploy/fastdds_loopback.xml\"")
echo "loopback_profile: with deploy/fastdds_loopback.xml: $(echo $profiled)"
[ -n "$profiled" ] || { echo "loopback_profile: FAIL: learner bound no socket" >&2; cat "$tmp/learner.log" >&2; fail=1; }
if echo "$profiled" | grep -q "^$(netns_addr 1):"; then
  echo "loopback_profile: FAIL: a socket is bound to eth0 ($(netns_addr 1)) despite the profile" >&2
  fail=1
fi
exit $fail
