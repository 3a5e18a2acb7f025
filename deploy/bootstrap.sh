#!/usr/bin/env bash
# Installs exactly the Debian 12 packages swarmrl needs that are missing.
# Idempotent: with everything present it changes nothing and exits 0.
# As a non-root user with packages missing it prints the one command to run.
#   --deploy  also the container tools the system tests use (podman and friends)
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build make pkg-config git
  # DDS: Fast DDS (primary) and Cyclone DDS (alternate), their code generators and tools
  libfastrtps-dev fastddsgen fastdds-tools cyclonedds-dev cyclonedds-tools
  # numerics, schema, command line, logs, JSON, figures
  libeigen3-dev libprotobuf-dev protobuf-compiler libcli11-dev libspdlog-dev nlohmann-json3-dev
  gnuplot-nox
  # DDS-Security files (swarmrl security); openssl: a test's expired certificate
  libssl-dev openssl
  # tests and benchmarks; iproute2 for the multi-host tests in network namespaces;
  # time (GNU time) for the CPU use in bench/sync_vs_async.sh; iptables for
  # bench/soak.sh's lossy links
  libgtest-dev libgmock-dev libbenchmark-dev iproute2 time iptables
  # python3: the summaries of bench/seeds.sh; the swarmrl Python module
  # (python/, tests/python) builds with its headers, NumPy and pybind11
  python3 python3-dev python3-numpy pybind11-dev
)

# Only with --deploy: containers without a Docker engine (deploy/podman-setup.sh).
deploy_packages=(podman runc debootstrap podman-compose)
if [ "${1:-}" = "--deploy" ]; then
  packages+=("${deploy_packages[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "swarmrl bootstrap: missing Debian packages: ${missing[*]}" >&2
  echo "run as root:  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi

echo "swarmrl bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
