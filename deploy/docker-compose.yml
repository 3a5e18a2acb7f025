# swarmrl under docker compose (or podman-compose): one learner, N actors,
# optionally the Fast DDS Discovery Server. From the repository root:
#   docker compose -f deploy/docker-compose.yml up --build --scale actor=4
#   ROS_DISCOVERY_SERVER=discovery:11811 \
#     docker compose -f deploy/docker-compose.yml --profile discovery up --scale actor=4
# podman-compose 1.0 (Debian 12) knows neither --scale nor profiles: set
# SWARMRL_ACTORS=4 and name the services: podman-compose -f ... up learner actor
# The run's files (progress.csv, checkpoints, ...) are in the volume `runs`.
# Every variable below may be set in the shell or in an .env file.

x-swarmrl: &swarmrl
  image: ${SWARMRL_IMAGE:-localhost/swarmrl:latest}
  environment: &swarmrl-env
    # config file in the mounted config folder (default: the repository's configs/)
    SWARMRL_CONFIG: /etc/swarmrl/config/${SWARMRL_CONFIG_FILE:-quickstart.pbtxt}
    SWARMRL_RUN: ${SWARMRL_RUN:-compose}
    SWARMRL_DOMAIN_ID: ${SWARMRL_DOMAIN_ID:-0}
    SWARMRL_TRANSPORT: ${SWARMRL_TRANSPORT:-fastdds}
    # vendors' own variables; empty means unset (the entrypoint drops them)
    ROS_DISCOVERY_SERVER:
    FASTDDS_DEFAULT_PROFILES_FILE:
    CYCLONEDDS_URI:
  volumes:
    - runs:/runs
    - ${SWARMRL_CONFIG_DIR:-../configs}:/etc/swarmrl/config:ro

services:
  learner:
    <<: *swarmrl
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    command: ["learner"]

  actor:
    <<: *swarmrl
    command: ["actor"]
    depends_on: [learner]
    deploy:
      replicas: ${SWARMRL_ACTORS:-2}

  # Fast DDS Discovery Server for networks without multicast; the others
  # reach it when ROS_DISCOVERY_SERVER=discovery:11811 is set.
  discovery:
    image: ${SWARMRL_IMAGE:-localhost/swarmrl:latest}
    profiles: [discovery]
    command: ["discovery"]
    ports: ["11811:11811/udp"]

volumes:
  runs:
