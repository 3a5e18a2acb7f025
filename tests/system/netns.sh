#!/usr/bin/env bash
# Test hosts in network namespaces: N "hosts" h1..hN, each with one interface
# eth0 (10.77.0.K/24) cabled by a veth pair to a bridge that lives in a
# "switch" namespace of its own. Nothing is created or addressed in the
# machine's own namespace: all traffic stays between these namespaces.
#
# Source it (functions below) or run it: netns.sh up P N [--no-multicast] |
# down P | exec P K CMD... | cable P K up|down | name P NAME K | sweep.
#   P     a prefix unique to one test (netns_prefix makes one: srl<pid>), so
#         parallel or leftover runs never collide
#   --no-multicast   the network carries no multicast (no route, flag off,
#         the switch floods none): discovery needs a Discovery Server or peers
# Every host gets its own /dev/shm when a command runs in it (netns_exec), as
# separate machines have, so no DDS shared-memory transport crosses "hosts".
# As root. Whoever calls netns_up must call netns_down (trap EXIT).

NETNS_SUBNET=${NETNS_SUBNET:-10.77.0}

netns_prefix() { echo "srl$$"; }

# netns_begin: for a script that makes test hosts: sets P to its prefix,
# removes its namespaces however it exits (trap) and sweeps those of killed runs.
netns_begin() {
  P=$(netns_prefix)
  trap 'netns_down "$P"' EXIT
  trap 'exit 130' INT TERM
  netns_sweep
}

netns_addr() { echo "$NETNS_SUBNET.$1"; } # netns_addr K: the address of host K

# netns_up P N [--no-multicast]
netns_up() {
  local p=$1 n=$2 mcast=1 k
  [ "${3:-}" = "--no-multicast" ] && mcast=0
  ip netns add "${p}sw" || return 1
  ip -n "${p}sw" link set lo up
  ip -n "${p}sw" link add br0 type bridge mcast_snooping 0
  ip -n "${p}sw" link set br0 up
  for ((k = 1; k <= n; k++)); do
    ip netns add "${p}h$k" || return 1
    # Both ends are created straight inside their namespaces.
    ip link add eth0 netns "${p}h$k" type veth peer name "p$k" netns "${p}sw" || return 1
    ip -n "${p}sw" link set "p$k" master br0
    ip -n "${p}sw" link set "p$k" up
    ip -n "${p}h$k" link set lo up
    ip -n "${p}h$k" addr add "$(netns_addr "$k")/24" dev eth0
    if [ $mcast = 1 ]; then
      ip -n "${p}h$k" link set eth0 multicast on
      ip -n "${p}h$k" link set eth0 up
      ip -n "${p}h$k" route add 224.0.0.0/4 dev eth0
    else
      ip -n "${p}h$k" link set eth0 multicast off
      ip -n "${p}h$k" link set eth0 up
      bridge -n "${p}sw" link set dev "p$k" mcast_flood off 2>/dev/null || true
    fi
  done
}

# netns_name P NAME K: every host resolves NAME to host K's address (an
# /etc/netns/<ns>/hosts file, which `ip netns exec` binds over /etc/hosts).
netns_name() {
  local p=$1 name=$2 k=$3 ns
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep -E "^${p}h[0-9]+$"); do
    mkdir -p "/etc/netns/$ns"
    [ -f "/etc/netns/$ns/hosts" ] || printf '127.0.0.1 localhost\n' >"/etc/netns/$ns/hosts"
    printf '%s %s\n' "$(netns_addr "$k")" "$name" >>"/etc/netns/$ns/hosts"
  done
}

# netns_exec P K CMD...: runs CMD on host K with a private /dev/shm.
# With NETNS_KEYS=DIR (a `swarmrl security init --hosts h1,...` directory)
# host K sees in DIR only its own bundle DIR/hosts/hK/, as if the operator had
# copied that one folder there: the CA keys and every other identity's key
# are hidden under a private tmpfs.
netns_exec() {
  local p=$1 k=$2
  shift 2
  ip netns exec "${p}h$k" unshare --mount --propagation private \
    env NETNS_BUNDLE="${NETNS_KEYS:+$NETNS_KEYS/hosts/h$k}" sh -c '
      mount -t tmpfs -o size=512m swarmrl-shm /dev/shm || exit 1
      if [ -n "$NETNS_BUNDLE" ]; then
        keys=${NETNS_BUNDLE%/hosts/*}
        cp -a "$NETNS_BUNDLE" /dev/shm/.bundle && mount -t tmpfs -o mode=0755 swarmrl-keys "$keys" &&
          mkdir -p "$keys/hosts" && cp -a /dev/shm/.bundle "$NETNS_BUNDLE" && rm -rf /dev/shm/.bundle || exit 1
      fi
      unset NETNS_BUNDLE
      exec "$@"' sh "$@"
}

# netns_cable P K up|down: plugs / unplugs host K's cable at the switch.
netns_cable() {
  ip -n "${1}sw" link set "p$2" "$3"
}

# netns_down P: kills what runs in P's namespaces, then deletes them.
netns_down() {
  local p=$1 ns pids
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep -E "^${p}(sw|h[0-9]+)$"); do
    pids=$(ip netns pids "$ns" 2>/dev/null)
    [ -n "$pids" ] && kill -TERM $pids 2>/dev/null
  done
  sleep 0.2
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep -E "^${p}(sw|h[0-9]+)$"); do
    pids=$(ip netns pids "$ns" 2>/dev/null)
    [ -n "$pids" ] && kill -KILL $pids 2>/dev/null
    ip netns del "$ns" 2>/dev/null
    rm -rf "/etc/netns/$ns"
  done
  rmdir /etc/netns 2>/dev/null # only if empty: nobody else's files
  return 0
}

# netns_sweep: removes namespaces of earlier runs whose owner process is gone
# (a run killed by SIGKILL cannot clean up after itself).
netns_sweep() {
  local ns pid
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep -E '^srl[0-9]+(sw|h[0-9]+)$'); do
    pid=${ns#srl}
    pid=${pid%%[a-z]*}
    if ! kill -0 "$pid" 2>/dev/null; then
      netns_down "srl$pid"
    fi
  done
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  set -u
  cmd=${1:-}
  shift || true
  case "$cmd" in
    up) netns_up "$@" ;;
    down) netns_down "$@" ;;
    exec) netns_exec "$@" ;;
    cable) netns_cable "$@" ;;
    name) netns_name "$@" ;;
    sweep) netns_sweep ;;
    *)
      echo "usage: $0 up P N [--no-multicast] | down P | exec P K CMD... | cable P K up|down | sweep" >&2
      exit 2
      ;;
  esac
fi
