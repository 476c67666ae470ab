# Thin wrapper over CMake: `make run` starts the main job, `make test` runs the whole CTest suite.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DCOCOTTE_WERROR=ON

.PHONY: all deps build run test clean format

all: build

deps:
	@bash .ci/deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/headless/cocotte learn --data assets/examples/step/data.csv \
	  --structure assets/examples/step/structure.txt -o $(BUILD)/step.model.json

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD)
