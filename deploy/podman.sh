#!/usr/bin/env bash
# podman as this kind of machine needs it: runc (crun is absent) and cgroupfs
# (no systemd as PID 1). Usage like podman: deploy/podman.sh build ...
exec podman --runtime runc --cgroup-manager=cgroupfs "$@"
