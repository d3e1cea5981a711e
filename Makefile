# Thin wrapper over CMake. `make` sets up, builds and renders the default scene;
# `make test` sets up, builds and runs the whole suite.
BUILD ?= build
JOBS ?= $(shell nproc)
SCENE ?= scenes/bridge.yaml
CMAKE_FLAGS ?=

.PHONY: all setup configure compile test clean
all: compile
	./$(BUILD)/shadowplay build $(SCENE)

setup:
	@bash scripts/setup-debian.sh

configure: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

compile: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: compile
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD) out
