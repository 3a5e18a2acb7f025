#!/usr/bin/env bash
# podman as this kind of machine needs it: runc (crun is absent) and cgroupfs
# (no systemd as PID 1). Usage like podman: deploy/podman.sh build ...
# Also the podman for podman-compose: podman-compose --podman-path deploy/podman.sh
# podman-compose 1.0 (Debian 12) adds its project network (--net NAME
# --network-alias SERVICE) even to a service with network_mode: host, which
# podman refuses; for a host-network container those two are dropped here.
# It also ignores `pid: host`, which host-network DDS containers need: Fast
# DDS 2.9 makes a participant's GUID from the host (hostname, addresses) and
# the PID, the same (PID 1) in every such container, and then each ignores
# the others as itself. Host-network containers get --pid host here.
set -euo pipefail

args=("$@")
host_net=0
for ((i = 0; i + 1 < ${#args[@]}; i++)); do
  if [ "${args[i]}" = "--network" ] && [ "${args[i + 1]}" = "host" ]; then host_net=1; fi
done
if [ $host_net = 1 ] && { [ "${args[0]:-}" = run ] || [ "${args[0]:-}" = create ]; }; then
  kept=()
  for ((i = 0; i < ${#args[@]}; i++)); do
    case "${args[i]}" in
      --net | --network-alias) i=$((i + 1)) ;; # drop the flag and its value
      *) kept+=("${args[i]}") ;;
    esac
  done
  args=("${args[0]}" --pid host "${kept[@]:1}")
fi
exec podman --runtime runc --cgroup-manager=cgroupfs "${args[@]}"
