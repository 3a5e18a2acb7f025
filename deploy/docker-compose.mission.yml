# A fielded mission under docker compose (or podman-compose): the mission
# process (the world) and one container per UAV, each its own DDS
# participant flying its copy of a trained policy (docs/missions.md).
# From the repository root, with a checkpoint of a training run:
#   swarmrl train --local --config configs/quickstart.pbtxt --run q
#   SWARMRL_CHECKPOINT_DIR=$PWD/runs/q/checkpoints SWARMRL_EPISODES=5 \
#     docker compose -f deploy/docker-compose.mission.yml up
# The episode log is /runs/MISSION/mission.jsonl in the volume `runs`.
# One service per UAV (a fixed --id, no replicas): env.num_uavs of the config
# must equal the number of uav-K services (2 here; the default configs have
# more: add uav-2, uav-3 like uav-1). podman-compose 1.0: name the services,
#   podman-compose -f deploy/docker-compose.mission.yml up mission uav-0 uav-1
# Every variable below may be set in the shell or in an .env file.

x-swarmrl: &swarmrl
  image: ${SWARMRL_IMAGE:-localhost/swarmrl:latest}
  environment: &swarmrl-env
    SWARMRL_CONFIG: /etc/swarmrl/config/${SWARMRL_CONFIG_FILE:-quickstart.pbtxt}
    SWARMRL_MISSION: ${SWARMRL_MISSION:-mission}
    SWARMRL_CHECKPOINT: /etc/swarmrl/checkpoint/${SWARMRL_CHECKPOINT_FILE:-best.ckpt}
    SWARMRL_EPISODES: ${SWARMRL_EPISODES:-1}
    SWARMRL_SEED: ${SWARMRL_SEED:-0}
    SWARMRL_DETERMINISTIC: ${SWARMRL_DETERMINISTIC:-0}
    SWARMRL_DOMAIN_ID: ${SWARMRL_DOMAIN_ID:-0}
    SWARMRL_TRANSPORT: ${SWARMRL_TRANSPORT:-fastdds}
    # vendors' own variables; empty means unset (the entrypoint drops them)
    ROS_DISCOVERY_SERVER:
    FASTDDS_DEFAULT_PROFILES_FILE:
    CYCLONEDDS_URI:
  volumes:
    - runs:/runs
    - ${SWARMRL_CONFIG_DIR:-../configs}:/etc/swarmrl/config:ro
    - ${SWARMRL_CHECKPOINT_DIR:-../runs/quickstart/checkpoints}:/etc/swarmrl/checkpoint:ro

services:
  mission:
    <<: *swarmrl
    command: ["mission"]

  uav-0:
    <<: *swarmrl
    environment:
      <<: *swarmrl-env
      SWARMRL_UAV_ID: "0"
    command: ["uav"]
    depends_on: [mission]

  uav-1:
    <<: *swarmrl
    environment:
      <<: *swarmrl-env
      SWARMRL_UAV_ID: "1"
    command: ["uav"]
    depends_on: [mission]

volumes:
  runs:
