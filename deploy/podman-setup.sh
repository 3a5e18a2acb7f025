#!/usr/bin/env bash
# Makes this machine able to build and run swarmrl's containers with podman
# when no Docker engine runs (CI, the 2-core VMs). Idempotent; as root.
#   1. the container packages (deploy/bootstrap.sh --deploy)
#   2. /etc/containers/containers.conf with default_ulimits = [] (the VM's
#      sandbox refuses the default rlimits podman would set)
#   3. the base image docker.io/library/debian:bookworm, made locally with
#      debootstrap (no registry but Debian's is reachable), so deploy/Dockerfile
#      keeps a standard FROM line. Skipped when the image exists.
# Prints how long each step took. Call podman as deploy/podman.sh does.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"

step() { # step NAME COMMAND...: runs and times one step
  local name=$1 t0 t1
  shift
  t0=$(date +%s)
  "$@"
  t1=$(date +%s)
  echo "podman-setup: $name: $((t1 - t0)) s" >&2
}

write_containers_conf() {
  local conf=/etc/containers/containers.conf
  mkdir -p /etc/containers
  if [ -f "$conf" ] && grep -Eq '^[[:space:]]*default_ulimits[[:space:]]*=[[:space:]]*\[\]' "$conf"; then
    return 0
  fi
  if [ ! -f "$conf" ]; then
    printf '# written by swarmrl deploy/podman-setup.sh\n[containers]\ndefault_ulimits = []\n' >"$conf"
  elif grep -Eq '^\[containers\]' "$conf"; then
    sed -i '/^\[containers\]/a default_ulimits = []' "$conf"
  else
    printf '\n[containers]\ndefault_ulimits = []\n' >>"$conf"
  fi
}

make_base_image() {
  local image=docker.io/library/debian:bookworm
  if "$here/podman.sh" image exists "$image"; then
    return 0
  fi
  local dir
  dir=$(mktemp -d /var/tmp/swarmrl-debootstrap.XXXXXX)
  # shellcheck disable=SC2064
  trap "rm -rf '$dir'" RETURN
  debootstrap --variant=minbase bookworm "$dir" http://deb.debian.org/debian >/dev/null
  # Match the official image: security and updates suites, no apt cache kept.
  cat >"$dir/etc/apt/sources.list" <<'EOF'
deb http://deb.debian.org/debian bookworm main
deb http://deb.debian.org/debian bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
EOF
  rm -rf "$dir"/var/cache/apt/archives/*.deb "$dir"/var/lib/apt/lists/*
  tar -C "$dir" -c . | "$here/podman.sh" import - "$image" >/dev/null
}

if [ "$(id -u)" -ne 0 ]; then
  # The system tests skip themselves without root; nothing to prepare.
  echo "podman-setup: not root: skipped (the system tests need root)" >&2
  exit 0
fi
step "packages" bash "$here/bootstrap.sh" --deploy
step "containers.conf" write_containers_conf
step "base image debian:bookworm" make_base_image
