# Override of docker-compose.mission.yml for the compose test
# (tests/system/compose.sh mission) and for trying it on one machine: what
# docker-compose.test.yml does for training (host networking, Fast DDS on
# 127.0.0.1, pid: host), for the mission and its UAVs.
#   podman-compose --podman-path deploy/podman.sh -f deploy/docker-compose.mission.yml \
#     -f deploy/docker-compose.mission-test.yml up -d mission uav-0 uav-1
x-host-loopback: &host-loopback
  network_mode: host
  pid: host # Fast DDS 2.9 GUIDs: host + PID; PID 1 everywhere would collide
  environment:
    SWARMRL_ARGS: --set transport.profile="/etc/swarmrl/fastdds_loopback.xml"
services:
  mission:
    <<: *host-loopback
  uav-0:
    <<: *host-loopback
  uav-1:
    <<: *host-loopback
