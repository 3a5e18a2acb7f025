# Override for the compose test (tests/system/compose.sh) and for trying the
# deployment on one machine: host networking, and Fast DDS bound to the
# loopback (deploy/fastdds_loopback.xml as transport.profile), so all DDS
# traffic stays on this host's 127.0.0.1 and no container network is needed.
#   podman-compose --podman-path deploy/podman.sh -f deploy/docker-compose.yml \
#     -f deploy/docker-compose.test.yml up -d learner actor
# (Fast DDS only; for Cyclone on one host set CYCLONEDDS_URI to a config
# with <NetworkInterface name="lo"/> instead.)
# (podman-compose 1.0 appends list values such as `command` to the base
# file's instead of replacing them, so this file only adds variables.)
services:
  learner:
    network_mode: host
    pid: host # Fast DDS 2.9 GUIDs: host + PID; PID 1 everywhere would collide
    environment:
      SWARMRL_ARGS: --set transport.profile="/etc/swarmrl/fastdds_loopback.xml"
  actor:
    network_mode: host
    pid: host
    environment:
      SWARMRL_ARGS: --set transport.profile="/etc/swarmrl/fastdds_loopback.xml"
      # one hostname for all host-network containers: never reclaim ids by name
      SWARMRL_NETWORK_HOST: "1"
