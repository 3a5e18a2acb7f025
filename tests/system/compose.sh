#!/usr/bin/env bash
# The compose deployment for real: builds deploy/Dockerfile with podman,
# brings up learner + 2 actors with deploy/docker-compose.yml and the
# host-network override (all DDS traffic on this host's loopback), trains
# tests/system/tiny.pbtxt for 3 iterations, copies the run's progress.csv
# out of the `runs` volume into OUT, and tears everything down (always).
# Usage: compose.sh OUT [SWARMRL [secure|mission|mission-bridge]]. As root (podman). Bounded: every wait has a limit.
#   SWARMRL given: the image's binary is this one (a build of this tree on
#     this Debian 12 machine, e.g. CI's) through `--build-context
#     swarmrl-binary=DIR`; the Dockerfile's build stage is skipped, all else
#     (runtime stage, entrypoint, compose) is as a user gets it. Minutes faster.
#   SWARMRL omitted: the full multi-stage build from source.
#   secure: deploy/docker-compose.secure.yml (+ docker-compose.secure-test.yml)
#     instead, its keys made by `SWARMRL security init --dir OUT/keys`;
#     OUT/mounts.txt lists what each container mounted.
#   mission: a fielded mission instead of training: deploy/docker-compose.mission.yml
#     (+ docker-compose.mission-test.yml), the mission and one container per
#     UAV flying a checkpoint of `SWARMRL train --local` (one iteration), 3
#     episodes, greedy; OUT/mission.jsonl (from the `runs` volume) and
#     OUT/rollout.jsonl, `SWARMRL rollout` of the same mission on this host.
#   mission-bridge: the same without the host-network override, as a user
#     runs the compose file: every container on the project's bridge network
#     (OUT/networks.txt), DDS discovery by multicast on it.
# After the tear-down OUT/leftovers.txt counts what of the project is left.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out=${1:?usage: compose.sh OUT [SWARMRL]}
binary=${2:-}
variant=${3:-plain}
mkdir -p "$out"
case "$variant" in
  plain)
    files=(-f "$root/deploy/docker-compose.yml" -f "$root/deploy/docker-compose.test.yml")
    services=(learner actor)
    ;;
  secure)
    files=(-f "$root/deploy/docker-compose.secure.yml" -f "$root/deploy/docker-compose.secure-test.yml")
    services=(learner actor-0 actor-1)
    [ -n "$binary" ] || { echo "compose: secure needs the SWARMRL binary (security init)" >&2; exit 2; }
    rm -rf "$out/keys"
    "$binary" security init --dir "$out/keys" --actors 2 >"$out/security-init.log" 2>&1 ||
      { cat "$out/security-init.log" >&2; exit 1; }
    export SWARMRL_KEYS="$out/keys"
    ;;
  mission | mission-bridge)
    files=(-f "$root/deploy/docker-compose.mission.yml" -f "$root/deploy/docker-compose.mission-test.yml")
    # mission-bridge: the compose file alone, as a user runs it: the
    # project's own bridge network, one address per container, discovery by
    # multicast on that bridge.
    [ "$variant" = mission-bridge ] && files=(-f "$root/deploy/docker-compose.mission.yml")
    services=(mission uav-0 uav-1)
    [ -n "$binary" ] || { echo "compose: mission needs the SWARMRL binary (the checkpoint)" >&2; exit 2; }
    rm -rf "$out/train"
    "$binary" train --local --config "$here/tiny.pbtxt" --runs-dir "$out/train" --run ckpt \
      --set trainer.iterations=1 --set trainer.eval_episodes=0 >"$out/train.log" 2>&1 ||
      { cat "$out/train.log" >&2; exit 1; }
    "$binary" rollout --config "$here/tiny.pbtxt" --policy "checkpoint:$out/train/ckpt/checkpoints/latest.ckpt" \
      --deterministic --episodes 3 --seed 5 --log "$out/rollout.jsonl" >"$out/rollout.log" 2>&1 ||
      { cat "$out/rollout.log" >&2; exit 1; }
    ;;
  *)
    echo "compose: unknown variant '$variant'; expected plain, secure, mission or mission-bridge" >&2
    exit 2
    ;;
esac

podman_sh="$root/deploy/podman.sh"
# A tag of this run's own: the cleanup's `rmi -f` also removes every container
# of its image, so a shared tag let one run's cleanup kill a concurrent run.
image=${SWARMRL_TEST_IMAGE:-localhost/swarmrl:test-$$}
project="swarmrl-test-$$"
run="compose-$$"

# compose ARGS: podman-compose on this test's project, at most 300 s (three containers took over 120 s to start on the loaded 2-core machine).
compose() {
  timeout 300 env SWARMRL_IMAGE="$image" SWARMRL_CONFIG_DIR="$here" SWARMRL_CONFIG_FILE=tiny.pbtxt \
    SWARMRL_RUN="$run" SWARMRL_DOMAIN_ID=$((100 + $$ % 100)) SWARMRL_ACTORS=2 \
    SWARMRL_MISSION="$run" SWARMRL_CHECKPOINT_DIR="$out/train/ckpt/checkpoints" SWARMRL_CHECKPOINT_FILE=latest.ckpt \
    SWARMRL_EPISODES=3 SWARMRL_SEED=5 SWARMRL_DETERMINISTIC=1 \
    podman-compose --podman-path "$podman_sh" -p "$project" "${files[@]}" "$@"
}

# logs: every container of the project, for the failure report and OUT/.
logs() {
  local c
  for c in $("$podman_sh" ps -a --format '{{.Names}}' --filter "label=io.podman.compose.project=$project"); do
    echo "--- $c"
    "$podman_sh" logs "$c" 2>&1 | tail -${1:-200}
  done
}

cleanup() {
  logs >"$out/compose.log" 2>&1
  compose down -v >/dev/null 2>&1
  # Whatever podman-compose left: containers, the volume, its network definition.
  "$podman_sh" ps -aq --filter "label=io.podman.compose.project=$project" | xargs -r "$podman_sh" rm -f >/dev/null 2>&1
  "$podman_sh" volume rm -f "${project}_runs" >/dev/null 2>&1
  "$podman_sh" network rm -f "${project}_default" >/dev/null 2>&1
  # The image too (its cached layers stay for the next run's build).
  "$podman_sh" rmi -f "$image" >/dev/null 2>&1
  echo "containers $("$podman_sh" ps -aq --filter "label=io.podman.compose.project=$project" | wc -l)" \
    "volumes $("$podman_sh" volume ls -q --filter "name=${project}_" | wc -l)" \
    "images $("$podman_sh" images -q "$image" | wc -l)" >"$out/leftovers.txt"
  return 0
}
trap cleanup EXIT
trap 'exit 130' INT TERM

t0=$(date +%s)
bash "$root/deploy/podman-setup.sh" || exit 1
t1=$(date +%s)
echo "compose: podman setup $((t1 - t0)) s"

# --network host: the build's apt-get reaches the Debian archive without a
# container network. --jobs 2: the runtime stage installs while the build compiles.
build_args=(--network host --jobs 2 -f "$root/deploy/Dockerfile" -t "$image")
if [ -n "$binary" ]; then
  mkdir -p "$out/binary"
  strip -o "$out/binary/swarmrl" "$binary" || exit 1
  build_args+=(--build-context "swarmrl-binary=$out/binary")
fi
if ! timeout "$([ -n "$binary" ] && echo 400 || echo 1500)" "$podman_sh" build "${build_args[@]}" "$root" >"$out/build.log" 2>&1; then
  echo "compose: FAIL: image build failed (last lines of $out/build.log):" >&2
  tail -30 "$out/build.log" >&2
  exit 1
fi
t2=$(date +%s)
echo "compose: image build $((t2 - t1)) s ($([ -n "$binary" ] && echo "binary $binary" || echo "from source"))"

# Only these services: podman-compose 1.0 starts profiled services too.
if ! compose up -d "${services[@]}" >"$out/up.log" 2>&1; then
  echo "compose: FAIL: compose up failed:" >&2
  cat "$out/up.log" >&2
  exit 1
fi
# The learner stops by itself after trainer.iterations, the mission after its episodes.
main=learner
[[ "$variant" = mission* ]] && main=mission
status=$(timeout 120 "$podman_sh" wait "${project}_${main}_1" 2>/dev/null)
t3=$(date +%s)
echo "compose: $([ $main = mission ] && echo mission || echo training) $((t3 - t2)) s, $main exit status '${status:-timeout}'"
if [ $main = mission ]; then
  # The UAVs stop at the mission's `finished` state; wait for them too.
  for c in uav-0 uav-1; do timeout 30 "$podman_sh" wait "${project}_${c}_1" >/dev/null 2>&1; done
fi

volume=$("$podman_sh" volume inspect "${project}_runs" --format '{{.Mountpoint}}' 2>/dev/null)
cp "$volume/$run/progress.csv" "$out/progress.csv" 2>/dev/null
cp "$volume/$run/mission.jsonl" "$out/mission.jsonl" 2>/dev/null
ls "$volume/$run" >"$out/run-files.txt" 2>/dev/null
"$podman_sh" ps -a --filter "label=io.podman.compose.project=$project" --format '{{.Names}} {{.Status}}' \
  >"$out/containers.txt"
cat "$out/containers.txt"
for c in $("$podman_sh" ps -a --format '{{.Names}}' --filter "label=io.podman.compose.project=$project"); do
  echo "$c $("$podman_sh" inspect "$c" --format '{{range .Mounts}}{{.Source}}:{{.Destination}} {{end}}')"
done >"$out/mounts.txt"
# "NAME MODE NETWORK...": host, or bridge on the project's own network.
for c in $("$podman_sh" ps -a --format '{{.Names}}' --filter "label=io.podman.compose.project=$project"); do
  echo "$c $("$podman_sh" inspect "$c" --format '{{.HostConfig.NetworkMode}} {{range $k, $v := .NetworkSettings.Networks}}{{$k}} {{end}}')"
done >"$out/networks.txt"
if [ "${status:-}" != 0 ]; then
  echo "compose: FAIL: $main did not finish with status 0" >&2
  logs 15 >&2
  exit 1
fi
if [ $main = mission ]; then
  [ -s "$out/mission.jsonl" ] || { echo "compose: FAIL: no mission.jsonl in the runs volume" >&2; exit 1; }
  echo "compose: mission.jsonl has $(grep -c '"type":"end"' "$out/mission.jsonl") episodes"
  exit 0
fi
[ -s "$out/progress.csv" ] || { echo "compose: FAIL: no progress.csv in the runs volume" >&2; exit 1; }
echo "compose: progress.csv has $(($(wc -l <"$out/progress.csv") - 1)) rows"
