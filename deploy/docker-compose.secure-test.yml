# Override of docker-compose.secure.yml for the secure compose test
# (tests/system/compose.sh secure) and for trying it on one machine: what
# docker-compose.test.yml does for the plain file (host networking, Fast DDS
# on 127.0.0.1, pid: host), for the secure services.
#   podman-compose --podman-path deploy/podman.sh -f deploy/docker-compose.secure.yml \
#     -f deploy/docker-compose.secure-test.yml up -d learner actor-0 actor-1
x-host-loopback: &host-loopback
  network_mode: host
  pid: host # Fast DDS 2.9 GUIDs: host + PID; PID 1 everywhere would collide
services:
  learner:
    <<: *host-loopback
    environment:
      SWARMRL_ARGS: --set transport.profile="/etc/swarmrl/fastdds_loopback.xml"
  actor-0:
    <<: *host-loopback
    environment:
      SWARMRL_ARGS: --set transport.profile="/etc/swarmrl/fastdds_loopback.xml"
  actor-1:
    <<: *host-loopback
    environment:
      SWARMRL_ARGS: --set transport.profile="/etc/swarmrl/fastdds_loopback.xml"
