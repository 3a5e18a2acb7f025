#!/usr/bin/env bash
# The compose deployment for real: builds deploy/Dockerfile with podman,
# brings up learner + 2 actors with deploy/docker-compose.yml and the
# host-network override (all DDS traffic on this host's loopback), trains
# tests/system/tiny.pbtxt for 3 iterations, copies the run's progress.csv
# out of the `runs` volume into OUT, and tears everything down (always).
# Usage: compose.sh OUT [SWARMRL]. As root (podman). Bounded: every wait has a limit.
#   SWARMRL given: the image's binary is this one (a build of this tree on
#     this Debian 12 machine, e.g. CI's) through `--build-context
#     swarmrl-binary=DIR`; the Dockerfile's build stage is skipped, all else
#     (runtime stage, entrypoint, compose) is as a user gets it. Minutes faster.
#   SWARMRL omitted: the full multi-stage build from source.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out=${1:?usage: compose.sh OUT [SWARMRL]}
binary=${2:-}
mkdir -p "$out"

podman_sh="$root/deploy/podman.sh"
image=${SWARMRL_TEST_IMAGE:-localhost/swarmrl:test}
project="swarmrl-test-$$"
run="compose-$$"

# compose ARGS: podman-compose on this test's project, at most 120 s.
compose() {
  timeout 120 env SWARMRL_IMAGE="$image" SWARMRL_CONFIG_DIR="$here" SWARMRL_CONFIG_FILE=tiny.pbtxt \
    SWARMRL_RUN="$run" SWARMRL_DOMAIN_ID=$((100 + $$ % 100)) SWARMRL_ACTORS=2 \
    podman-compose --podman-path "$podman_sh" -p "$project" \
    -f "$root/deploy/docker-compose.yml" -f "$root/deploy/docker-compose.test.yml" "$@"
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

# Only the two services: podman-compose 1.0 starts profiled services too.
if ! compose up -d learner actor >"$out/up.log" 2>&1; then
  echo "compose: FAIL: compose up failed:" >&2
  cat "$out/up.log" >&2
  exit 1
fi
learner="${project}_learner_1"
# The learner stops by itself after trainer.iterations.
status=$(timeout 120 "$podman_sh" wait "$learner" 2>/dev/null)
t3=$(date +%s)
echo "compose: training $((t3 - t2)) s, learner exit status '${status:-timeout}'"

volume=$("$podman_sh" volume inspect "${project}_runs" --format '{{.Mountpoint}}' 2>/dev/null)
cp "$volume/$run/progress.csv" "$out/progress.csv" 2>/dev/null
ls "$volume/$run" >"$out/run-files.txt" 2>/dev/null
"$podman_sh" ps -a --filter "label=io.podman.compose.project=$project" --format '{{.Names}} {{.Status}}' \
  >"$out/containers.txt"
cat "$out/containers.txt"
if [ "${status:-}" != 0 ]; then
  echo "compose: FAIL: learner did not finish with status 0" >&2
  logs 15 >&2
  exit 1
fi
[ -s "$out/progress.csv" ] || { echo "compose: FAIL: no progress.csv in the runs volume" >&2; exit 1; }
echo "compose: progress.csv has $(($(wc -l <"$out/progress.csv") - 1)) rows"
