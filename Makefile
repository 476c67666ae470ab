# Thin wrapper over CMake: `make run` starts the main job, `make test` runs the whole CTest suite
# (with the bounded fuzz runs), `make test-sanitize` runs it again under ASan and UBSan.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DCOCOTTE_WERROR=ON
# Assertions stay on (no NDEBUG). The fuzz.* tests are left out there: `make test` runs them,
# built with the same sanitizers.
SANITIZE_BUILD ?= build-sanitize
SANITIZE_CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" \
  -DCOCOTTE_WERROR=ON -DCOCOTTE_SANITIZE=ON
# Leaks are checked too, but for what tests/lsan.supp names (Mesa's, not ours) and the studio's
# window tests (tests/CMakeLists.txt says why).
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

.PHONY: all deps build run test test-sanitize test-mutants clean format

all: build

deps:
	@bash .ci/deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# With a display: Cocotte Studio on the default scene. Without one: the same views rendered
# headless as PNG frames, and where they are.
run: build
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  $(BUILD)/app/studio/cocotte-studio --scene pusher-table; \
	else \
	  echo "no display (DISPLAY and WAYLAND_DISPLAY unset): rendering the demo frames headless"; \
	  $(BUILD)/headless/cocotte render --scene pusher-table --out $(BUILD)/demo-frames \
	    --every 5 --captions && \
	  echo "demo frames: $(abspath $(BUILD))/demo-frames/step_*.png (in order: frames.csv)"; \
	fi

# A hung test fails after the time-out instead of hanging the run (a learner that never ends is a
# bug the suite must report, see TESTING.md).
test: build
	cd $(BUILD) && ctest --output-on-failure --timeout 600 -j $(JOBS)

$(SANITIZE_BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(SANITIZE_BUILD) $(SANITIZE_CMAKE_FLAGS)

# The build runs test binaries too (test discovery): it gets the same sanitizer options.
test-sanitize: deps $(SANITIZE_BUILD)/CMakeCache.txt
	$(SANITIZE_ENV) cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) ctest --output-on-failure --timeout 1200 -j $(JOBS)

# The mutation run (tests/mutants/): each listed mutant alone in a scratch copy of the tree
# (build-mutants/), rebuilt and tested with core_tests and headless_tests. Slow: not in CI.
test-mutants: deps
	python3 tests/mutants/run_mutants.py --jobs $(JOBS)

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD)
