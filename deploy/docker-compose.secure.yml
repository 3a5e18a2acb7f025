# The secure variant of docker-compose.yml (docs/security.md): DDS-Security
# on, and each container gets the swarm's public files and its own identity
# only, read-only; the CA keys (KEYS/ca/) are never mounted. Actors are one
# service each (a fixed --actor-id, its own key), not replicas.
#   swarmrl security init --dir deploy/keys --actors 2
#   SWARMRL_KEYS=$PWD/deploy/keys docker compose -f deploy/docker-compose.secure.yml up
# More actors: `swarmrl security add-actor --dir deploy/keys` and one more
# actor-K service below (and actor.num_actors in the config). YAML cannot
# merge lists, so each service lists its mounts in full.
# No `discovery` service: Fast DDS 2.9.1 has no secure Discovery Server, and
# a ROS_DISCOVERY_SERVER passed in is refused with one message
# (docs/security.md#no-discovery-server-with-security). Without multicast:
# SWARMRL_TRANSPORT=cyclonedds and CYCLONEDDS_URI with static peers.

x-secure: &secure
  image: ${SWARMRL_IMAGE:-localhost/swarmrl:latest}
  environment: &secure-env
    SWARMRL_CONFIG: /etc/swarmrl/config/${SWARMRL_CONFIG_FILE:-quickstart.pbtxt}
    SWARMRL_RUN: ${SWARMRL_RUN:-compose}
    SWARMRL_DOMAIN_ID: ${SWARMRL_DOMAIN_ID:-0}
    SWARMRL_TRANSPORT: ${SWARMRL_TRANSPORT:-fastdds}
    SWARMRL_SECURITY_DIR: /etc/swarmrl/security
    ROS_DISCOVERY_SERVER:
    FASTDDS_DEFAULT_PROFILES_FILE:
    CYCLONEDDS_URI:

services:
  learner:
    <<: *secure
    command: ["learner"]
    volumes:
      - runs:/runs
      - ${SWARMRL_CONFIG_DIR:-../configs}:/etc/swarmrl/config:ro
      - ${SWARMRL_KEYS:?set SWARMRL_KEYS}/identity_ca.pem:/etc/swarmrl/security/identity_ca.pem:ro
      - ${SWARMRL_KEYS}/permissions_ca.pem:/etc/swarmrl/security/permissions_ca.pem:ro
      - ${SWARMRL_KEYS}/governance.p7s:/etc/swarmrl/security/governance.p7s:ro
      - ${SWARMRL_KEYS}/learner:/etc/swarmrl/security/learner:ro

  actor-0:
    <<: *secure
    command: ["actor"]
    depends_on: [learner]
    environment:
      <<: *secure-env
      SWARMRL_ACTOR_ID: "0"
    volumes:
      - runs:/runs
      - ${SWARMRL_CONFIG_DIR:-../configs}:/etc/swarmrl/config:ro
      - ${SWARMRL_KEYS:?set SWARMRL_KEYS}/identity_ca.pem:/etc/swarmrl/security/identity_ca.pem:ro
      - ${SWARMRL_KEYS}/permissions_ca.pem:/etc/swarmrl/security/permissions_ca.pem:ro
      - ${SWARMRL_KEYS}/governance.p7s:/etc/swarmrl/security/governance.p7s:ro
      - ${SWARMRL_KEYS}/actor-0:/etc/swarmrl/security/actor-0:ro

  actor-1:
    <<: *secure
    command: ["actor"]
    depends_on: [learner]
    environment:
      <<: *secure-env
      SWARMRL_ACTOR_ID: "1"
    volumes:
      - runs:/runs
      - ${SWARMRL_CONFIG_DIR:-../configs}:/etc/swarmrl/config:ro
      - ${SWARMRL_KEYS:?set SWARMRL_KEYS}/identity_ca.pem:/etc/swarmrl/security/identity_ca.pem:ro
      - ${SWARMRL_KEYS}/permissions_ca.pem:/etc/swarmrl/security/permissions_ca.pem:ro
      - ${SWARMRL_KEYS}/governance.p7s:/etc/swarmrl/security/governance.p7s:ro
      - ${SWARMRL_KEYS}/actor-1:/etc/swarmrl/security/actor-1:ro

volumes:
  runs:
