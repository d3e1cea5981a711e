# Thin wrapper over CMake. `make` sets up, builds and renders the default scene;
# `make test` sets up, builds and runs the whole suite.
BUILD ?= build
JOBS ?= $(shell nproc)
SCENE ?= scenes/bridge.yaml
CMAKE_FLAGS ?=

.PHONY: all setup configure compile test test-sanitize fuzz clean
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

# The suite under AddressSanitizer (leaks included) and UndefinedBehaviorSanitizer, at -O1
# so that it builds and runs in reasonable time, less the tests labelled release_only (the full
# films of all scenes but the meeting: tests/golden/CMakeLists.txt; the start-up link check,
# tests/CMakeLists.txt) and with 8 kills in the
# kill-and-resume test, not 24 (tests/crash/CMakeLists.txt), and without the benchmarks and asset
# generators, which no test runs (SHADOWPLAY_TOOLS). tests/sanitize/lsan.supp names the leaks of
# third-party libraries (Mesa, GStreamer, fontconfig) that are not ours to fix.
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
test-sanitize: setup
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
	  -DSHADOWPLAY_SANITIZE=ON -DSHADOWPLAY_TOOLS=OFF $(CMAKE_FLAGS) > /dev/null
	@cmake --build build-asan -j $(JOBS)
	cd build-asan && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) -LE release_only

# Fuzz with libFuzzer (clang, ASan, UBSan) for FUZZ_SECONDS in all: two thirds on the scene and
# puppet parsers (parse_fuzzer: the first input byte picks the scene or the puppet file), one
# third on the readers of trajectory.json and motion.json (stage_files_fuzzer).
FUZZ_SECONDS ?= 60
FUZZ_FLAGS ?= -seed=1
fuzz: setup
	@cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DSHADOWPLAY_FUZZ=ON \
	  -DSHADOWPLAY_STAGES="" > /dev/null
	@cmake --build build-fuzz -j $(JOBS) --target parse_fuzzer stage_files_fuzzer
	mkdir -p build-fuzz/corpus build-fuzz/corpus-stage-files
	cp -n tests/fuzz/corpus/* build-fuzz/corpus/
	cp -n tests/fuzz/corpus-stage-files/* build-fuzz/corpus-stage-files/
	SHADOWPLAY_SOURCE_DIR=$(CURDIR) build-fuzz/parse_fuzzer $(FUZZ_FLAGS) \
	  -max_total_time=$$(( $(FUZZ_SECONDS) * 2 / 3 > 0 ? $(FUZZ_SECONDS) * 2 / 3 : 1 )) -max_len=16384 -print_final_stats=1 build-fuzz/corpus
	build-fuzz/stage_files_fuzzer $(FUZZ_FLAGS) -max_total_time=$$(( $(FUZZ_SECONDS) - $(FUZZ_SECONDS) * 2 / 3 > 0 ? $(FUZZ_SECONDS) - $(FUZZ_SECONDS) * 2 / 3 : 1 )) \
	  -max_len=16384 -print_final_stats=1 build-fuzz/corpus-stage-files

clean:
	rm -rf $(BUILD) build-asan build-fuzz out
