# swarmrl image: learner, actor, monitor and the Fast DDS Discovery Server.
# Build from the repository root:
#   docker build -f deploy/Dockerfile -t swarmrl .
# (podman: deploy/podman.sh build --jobs 2 -f deploy/Dockerfile -t swarmrl .)

# --- build stage: the project's own bootstrap, then only the `swarmrl` target.
FROM debian:bookworm AS build
WORKDIR /src
# Dependencies first, in their own layer: a source change does not reinstall them.
COPY deploy/bootstrap.sh deploy/bootstrap.sh
RUN bash deploy/bootstrap.sh && rm -rf /var/lib/apt/lists/*
COPY . .
# Portable binary (no -march=native: the image may run on other CPUs).
RUN CI=true cmake --preset release -B build/image -DSWARMRL_NATIVE=OFF >/dev/null \
 && cmake --build build/image -j2 --target swarmrl \
 && strip build/image/bin/swarmrl

# --- the binary alone. `--build-context swarmrl-binary=DIR` (docker buildx,
# podman >= 4.3) replaces this stage by DIR/swarmrl, a binary already built
# on Debian 12 (CI's own build): the build stage is then skipped entirely.
FROM scratch AS swarmrl-binary
COPY --from=build /src/build/image/bin/swarmrl /swarmrl

# --- runtime stage: runtime libraries, gnuplot (figures), fastdds-tools
# (`fastdds discovery`), the binary, the DDS profiles and the configs. Its
# packages do not depend on the build stage, so `--jobs 2` installs them
# while the build stage compiles.
FROM debian:bookworm AS runtime
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libfastrtps2.9 libddsc0debian libprotobuf32 libspdlog1.10 gnuplot-nox fastdds-tools >/dev/null \
 && rm -rf /var/lib/apt/lists/*
COPY --from=swarmrl-binary /swarmrl /usr/local/bin/swarmrl
# Fails the build when the list above lacks a library the binary needs.
RUN if ldd /usr/local/bin/swarmrl | grep "not found"; then \
      echo "deploy/Dockerfile: runtime stage lacks the libraries above" >&2; exit 1; fi \
 && swarmrl --version
COPY deploy/entrypoint.sh /usr/local/bin/swarmrl-entrypoint
# DDS profiles (deploy/fastdds_profiles.xml, deploy/cyclonedds.xml) and the scripts.
COPY deploy/ /etc/swarmrl/
COPY configs /etc/swarmrl/configs
ENV SWARMRL_CONFIG=/etc/swarmrl/configs/quickstart.pbtxt \
    SWARMRL_RUN=compose \
    SWARMRL_RUNS_DIR=/runs
VOLUME /runs
WORKDIR /runs
ENTRYPOINT ["/usr/local/bin/swarmrl-entrypoint"]
CMD ["--help"]
