# Front door over the CMake presets. Every target first installs what is
# missing (deploy/bootstrap.sh) and rebuilds incrementally.
PRESET ?= release
BUILD := build/$(PRESET)
SWARMRL := $(BUILD)/bin/swarmrl

.PHONY: all bootstrap deploy-tools build train test test-asan clean

all: build

bootstrap:
	@bash deploy/bootstrap.sh

build: bootstrap
	@test -f $(BUILD)/build.ninja || cmake --preset $(PRESET)
	cmake --build --preset $(PRESET)

# The main job: train configs/quickstart.pbtxt (10 minutes of wall time), then
# evaluate the best checkpoint and both baselines over 100 missions and draw
# the figures: runs/quickstart/report.md and runs/quickstart/figures/.
RUN ?= quickstart
# A learner and 2 actor processes over Fast DDS, kept on this host's loopback.
# A previous runs/quickstart is kept, renamed with its time, never deleted.
train: build
	@if [ -d runs/$(RUN) ]; then old=runs/$(RUN).$$(date +%Y%m%d-%H%M%S); \
	  mv runs/$(RUN) $$old; echo "previous run kept as $$old"; fi
	$(SWARMRL) train --config configs/quickstart.pbtxt --actors 2 --run $(RUN) \
	  --set transport.loopback_only=true
	$(SWARMRL) report --run runs/$(RUN)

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
