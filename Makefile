# cirrt: the two set-up commands are `make demo` and `make test`. Both install the missing Debian packages
# (scripts/install-deps.sh, as root or through sudo), configure and build into build/, then run.

PRESET ?= release
BUILD_DIR := build/$(PRESET)
PYTHON := /usr/bin/python3
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: all deps build test demo asan bench clean

all: build

deps:
	@./scripts/install-deps.sh

build: deps
	cmake --preset $(PRESET)
	cmake --build --preset $(PRESET) -j $(JOBS)

test: build
	ctest --preset $(PRESET) -j $(JOBS)

# Until the planner exists, the demo is the primitive demo: a primitive between two states, its cost and
# feasibility verdict, and a plot of position, velocity, acceleration, thrust and the body-rate bound.
demo: build
	$(BUILD_DIR)/demos/primitive_demo --csv build/primitive_demo.csv
	$(PYTHON) demos/plot_primitive.py build/primitive_demo.csv build/primitive_demo.png
	@echo "wrote build/primitive_demo.png"

# AddressSanitizer + UndefinedBehaviorSanitizer build of every test.
asan:
	@$(MAKE) --no-print-directory test PRESET=asan

# Google Benchmark micro benchmarks (release build).
bench: build
	$(BUILD_DIR)/tests/perf/cirrt_perf --benchmark_min_time=1

clean:
	rm -rf build
