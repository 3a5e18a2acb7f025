# Front door over the CMake presets. Every target first installs what is
# missing (deploy/bootstrap.sh) and rebuilds incrementally.
PRESET ?= release
BUILD := build/$(PRESET)
SWARMRL := $(BUILD)/bin/swarmrl

.PHONY: all bootstrap deploy-tools configure build build-cli train train-unmasked train-dynamic train-swarm bench-peer test test-asan clean

all: build

bootstrap:
	@bash deploy/bootstrap.sh

configure: bootstrap
	@test -f $(BUILD)/build.ninja || cmake --preset $(PRESET)

# Everything: the swarmrl binary, the benchmarks and every test program.
build: configure
	cmake --build --preset $(PRESET)

# Only what `make train` runs: the swarmrl binary.
build-cli: configure
	cmake --build --preset $(PRESET) --target swarmrl

# The main job: train configs/quickstart.pbtxt (10 minutes of wall time), then
# evaluate the best checkpoint and the three baselines over 100 missions and draw
# the figures: runs/quickstart/report.md and runs/quickstart/figures/.
RUN ?= quickstart
# A learner and 2 actor processes over Fast DDS, kept on this host's loopback.
# A previous runs/quickstart is kept, renamed with its time, never deleted.
# $(call train_and_report,CONFIG,RUN,EXTRA TRAIN FLAGS)
define train_and_report
	@if [ -d runs/$(2) ]; then old=runs/$(2).$$(date +%Y%m%d-%H%M%S); \
	  mv runs/$(2) $$old; echo "previous run kept as $$old"; fi
	$(SWARMRL) train --config $(1) --actors 2 --run $(2) \
	  --set transport.loopback_only=true $(3)
	$(SWARMRL) report --run runs/$(2)
endef

train: build-cli
	$(call train_and_report,configs/quickstart.pbtxt,$(RUN))

# The same 10 minutes without the action mask (configs/unmasked.pbtxt): the
# paper's setting, in which the policy itself learns not to crash.
train-unmasked: RUN = unmasked
train-unmasked: build-cli
	$(call train_and_report,configs/unmasked.pbtxt,$(RUN))

# The paper's mission with wear, wear-out, sudden failures and wind shifts
# (configs/dynamic.pbtxt's rules, configs/dynamic_train.pbtxt's rewards and
# learner), 20 minutes of training the same way, then the same
# report plus condition over the mission, availability and failure rates and
# a rendered mission with a failure: runs/dynamic/report.md (RUN=NAME on the
# command line names it otherwise).
train-dynamic: RUN = dynamic
train-dynamic: build-cli
	$(call train_and_report,configs/dynamic_train.pbtxt,$(RUN),--time-budget 1200)

# A swarm of 8 UAVs on 20x20 with the dynamic rules and the LOCAL observation
# (configs/swarm.pbtxt), 30 minutes the same way, then the same report with a
# rendered 8-UAV mission: runs/swarm/report.md. Its checkpoint also flies other
# swarm sizes: swarmrl eval --config configs/swarm.pbtxt --set env.num_uavs=16 ...
train-swarm: RUN = swarm
train-swarm: build-cli
	$(call train_and_report,configs/swarm.pbtxt,$(RUN),--time-budget 1800)

# swarmrl's trainer beside a PyTorch PPO on swarmrl.VecEnv (bench/peer_ppo.py),
# SECONDS of wall time each on the same cores, both evaluated on the same 100
# missions; installs python3-torch if missing (bench/peer_bench.sh).
SECONDS ?= 600
bench-peer: configure
	bash bench/peer_bench.sh $(SECONDS) $(BUILD)

# The system tests (tests/system: network namespaces, containers) need podman
# and a local debian:bookworm base image: deploy/podman-setup.sh.
deploy-tools:
	@bash deploy/podman-setup.sh

test: build deploy-tools
	ctest --preset $(PRESET)

# Unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (only what
# they need is built: the unit-test binaries and the swarmrl binary).
test-asan: bootstrap
	@test -f build/asan/build.ninja || cmake --preset asan
	cmake --build --preset asan --target swarmrl_unit_tests
	ctest --preset asan

clean:
	rm -rf build
