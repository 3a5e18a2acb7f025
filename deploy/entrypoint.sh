#!/usr/bin/env bash
# Entrypoint of the swarmrl image: the first argument names the role.
#   learner [ARGS]    swarmrl learner --config $SWARMRL_CONFIG --run $SWARMRL_RUN --runs-dir $SWARMRL_RUNS_DIR
#   actor [ARGS]      swarmrl actor   --config ... --run ... --actor-id $SWARMRL_ACTOR_ID
#                     (unset or "auto": the lowest free id, claimed in the runs volume)
#   discovery [ARGS]  fastdds discovery -i 0 -l 0.0.0.0 -p 11811 (Fast DDS Discovery Server)
#   mission [ARGS]    swarmrl mission --config ... --mission $SWARMRL_MISSION --episodes $SWARMRL_EPISODES
#                     --seed $SWARMRL_SEED --log $SWARMRL_RUNS_DIR/$SWARMRL_MISSION/mission.jsonl
#                     (a fielded mission waiting for UAVs started elsewhere: the uav containers)
#   uav [ARGS]        swarmrl uav --config ... --mission ... --id $SWARMRL_UAV_ID --checkpoint $SWARMRL_CHECKPOINT
#                     (SWARMRL_DETERMINISTIC=1: --deterministic for mission and uav)
#   anything else     swarmrl ARGS (e.g. monitor, train, --help)
# SWARMRL_ARGS: more arguments for learner, actor, mission and uav, split at spaces
#   (e.g. --set transport.profile="/etc/swarmrl/fastdds_loopback.xml").
# ROS_DISCOVERY_SERVER, FASTDDS_DEFAULT_PROFILES_FILE, CYCLONEDDS_URI,
# SWARMRL_DOMAIN_ID and SWARMRL_TRANSPORT pass through to swarmrl unchanged.
set -euo pipefail

# compose passes unset variables as empty ones; the DDS vendors read an empty
# ROS_DISCOVERY_SERVER or CYCLONEDDS_URI as a (bad) setting, so drop them.
for var in ROS_DISCOVERY_SERVER FASTDDS_DEFAULT_PROFILES_FILE CYCLONEDDS_URI SWARMRL_DOMAIN_ID SWARMRL_TRANSPORT \
  SWARMRL_SECURITY_DIR; do
  if [ -z "${!var:-}" ]; then unset "$var"; fi
done

config=${SWARMRL_CONFIG:-/etc/swarmrl/configs/quickstart.pbtxt}
run=${SWARMRL_RUN:-compose}
runs_dir=${SWARMRL_RUNS_DIR:-/runs}

# `docker compose up --scale actor=N` starts N identical containers; with host
# networking they even share the hostname. Each claims the lowest free id by
# an atomic mkdir in the shared runs volume; a restarted container with the
# same hostname (bridge networking) takes back its own id.
claim_actor_id() {
  local dir="$runs_dir/$run/.actor-ids" me k
  me="$(hostname)"
  mkdir -p "$dir"
  if [ "${SWARMRL_NETWORK_HOST:-0}" != 1 ]; then
    for k in $(ls "$dir" 2>/dev/null | sort -n); do
      if [ "$(cat "$dir/$k/owner" 2>/dev/null)" = "$me" ]; then
        echo "$k"
        return
      fi
    done
  fi
  for ((k = 0; k < 100000; k++)); do
    if mkdir "$dir/$k" 2>/dev/null; then
      echo "$me" >"$dir/$k/owner"
      echo "$k"
      return
    fi
  done
  echo "swarmrl-entrypoint: no free actor id under $dir" >&2
  exit 1
}

role=${1:---help}
[ $# -gt 0 ] && shift
read -r -a extra <<<"${SWARMRL_ARGS:-}"
case "$role" in
  learner)
    exec swarmrl learner --config "$config" --run "$run" --runs-dir "$runs_dir" "${extra[@]}" "$@" ;;
  actor)
    id=${SWARMRL_ACTOR_ID:-auto}
    [ "$id" = auto ] && id=$(claim_actor_id)
    echo "swarmrl-entrypoint: actor id $id" >&2
    exec swarmrl actor --config "$config" --run "$run" --actor-id "$id" "${extra[@]}" "$@" ;;
  mission)
    mission=${SWARMRL_MISSION:-mission}
    mkdir -p "$runs_dir/$mission"
    [ "${SWARMRL_DETERMINISTIC:-0}" = 1 ] && extra+=(--deterministic)
    exec swarmrl mission --config "$config" --mission "$mission" --episodes "${SWARMRL_EPISODES:-1}" \
      --seed "${SWARMRL_SEED:-0}" --log "$runs_dir/$mission/mission.jsonl" "${extra[@]}" "$@" ;;
  uav)
    [ -n "${SWARMRL_UAV_ID:-}" ] || { echo "swarmrl-entrypoint: uav needs SWARMRL_UAV_ID (0, 1, ...)" >&2; exit 2; }
    [ "${SWARMRL_DETERMINISTIC:-0}" = 1 ] && extra+=(--deterministic)
    exec swarmrl uav --config "$config" --mission "${SWARMRL_MISSION:-mission}" --id "$SWARMRL_UAV_ID" \
      --seed "${SWARMRL_SEED:-0}" --checkpoint "${SWARMRL_CHECKPOINT:-/etc/swarmrl/checkpoint/best.ckpt}" \
      "${extra[@]}" "$@" ;;
  discovery)
    if [ $# -eq 0 ]; then set -- -i 0 -l 0.0.0.0 -p "${SWARMRL_DISCOVERY_PORT:-11811}"; fi
    exec fastdds discovery "$@" ;;
  *)
    exec swarmrl "$role" "$@" ;;
esac
