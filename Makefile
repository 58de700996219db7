# cirrt: the two set-up commands are `make demo` and `make test`. Both install the missing Debian packages
# (scripts/install-deps.sh, as root or through sudo), configure and build into build/, then run.

PRESET ?= release
BUILD_DIR := build/$(PRESET)
PYTHON := /usr/bin/python3
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: all deps build python python-test reference-test bench-python test demo primitive-demo monte-carlo sim-demo room-map asan tsan bench bench-scaling bench-convergence bench-sim bench-flights clean

all: build

deps:
	@./scripts/install-deps.sh

# The Python package's virtual environment (Debian's NumPy and matplotlib seen through --system-site-packages) with
# its build requirements and pytest from PyPI; pip install . into it builds the package (pyproject.toml).
VENV := build/venv
VENV_PYTHON := $(VENV)/bin/python

$(VENV_PYTHON):
	$(PYTHON) -m venv --system-site-packages $(VENV)
	$(VENV)/bin/pip install --quiet "scikit-build-core>=0.10" "nanobind>=2.2,<4" pytest

# Other presets (asan, debug) hold a development build of the Python module (build/<preset>/python), which the
# Python tests then run on, so that it is compared with that build's tools; the sanitizer build runs Python with
# the sanitizers' runtime preloaded (and leak checks off: CPython does not free everything at exit).
ifneq ($(PRESET),release)
BUILD_NEEDS := $(VENV_PYTHON)
CMAKE_ARGS := -DCIRRT_BUILD_PYTHON=ON -DPython_EXECUTABLE=$(abspath $(VENV_PYTHON))
PYTEST_ENV := PYTHONPATH=$(abspath $(BUILD_DIR))/python
PYTEST_NEEDS := build
else
PYTEST_NEEDS := build python
endif
ifeq ($(PRESET),asan)
PYTEST_ENV += ASAN_OPTIONS=detect_leaks=0 \
	LD_PRELOAD="$(shell gcc -print-file-name=libasan.so) $(shell gcc -print-file-name=libubsan.so)"
endif

build: deps $(BUILD_NEEDS)
	cmake --preset $(PRESET) $(CMAKE_ARGS)
	cmake --build --preset $(PRESET) -j $(JOBS)

# pip install . into build/venv (its CMake build in build/python/ is kept, so that a second install is quick).
python: deps $(VENV_PYTHON)
	CMAKE_BUILD_PARALLEL_LEVEL=$(JOBS) $(VENV)/bin/pip install --quiet --no-build-isolation .

# The Python package's tests (tests/python) on the installed package (other presets: on their module), against
# this build's command-line tools.
python-test: $(PYTEST_NEEDS)
	cd build && $(PYTEST_ENV) CIRRT_TOOLS=$(abspath $(BUILD_DIR))/tools $(abspath $(VENV_PYTHON)) -m pytest -q \
		-p no:cacheprovider $(abspath tests/python)

# Planner Arena (PyPI's plannerarena) in a virtual environment, for the test that loads our database with it.
PLANNERARENA := build/plannerarena/bin/plannerarena

$(PLANNERARENA):
	$(PYTHON) -m venv build/plannerarena
	build/plannerarena/bin/pip install --quiet plannerarena

test: build $(PLANNERARENA)
	ctest --preset $(PRESET) -j $(JOBS)
	@$(MAKE) --no-print-directory python-test PRESET=$(PRESET)
	@$(MAKE) --no-print-directory reference-test PRESET=$(PRESET)

# The reference optimiser (scripts/reference_optimizer.py: direct collocation with CasADi and IPOPT from PyPI, in
# build/refopt; independent truth, never linked into the library) against closed forms, the planner's contacts and
# the best known times.
REFOPT := build/refopt/bin/python

$(REFOPT):
	./scripts/refopt-venv.sh > /dev/null

reference-test: build $(REFOPT)
	cd build && CIRRT_TOOLS=$(abspath $(BUILD_DIR))/tools $(abspath $(REFOPT)) -m pytest -q -p no:cacheprovider \
		$(abspath tests/reference)

# The paper's two scenes, collision-inclusive (CIRRTstar) against collision-exclusive (CERRTstar): the tunnel after
# 0.1 s of planning side by side (Fig. 5: regular nodes green, collision nodes red, trajectory blue, contacts
# marked), and the gap's two trajectories on one plot (Fig. 7). Then a 3D problem, corridor3d: its top and side
# views, and the interactive viewer (one HTML file: open it in a browser, turn the scene, move the time slider).
# Last, where contacts pay: the hairpin's CI and CE trajectories on one plot (CI bounces off the end wall at speed).
HAIRPIN_SEED ?= 1
demo: build
	$(BUILD_DIR)/demos/ci_vs_ce benchmark_configs/tunnel.cfg build/tunnel --time 0.1
	$(PYTHON) demos/plot_plan.py build/tunnel.png build/tunnel-ci.json build/tunnel-ce.json
	$(BUILD_DIR)/demos/ci_vs_ce benchmark_configs/gap.cfg build/gap --time 1
	$(PYTHON) demos/plot_plan.py build/gap.png build/gap-ci.json build/gap-ce.json --overlay
	$(BUILD_DIR)/tools/cirrt_plan benchmark_configs/corridor3d.cfg --seed 1 --iterations 3000 --time 10 \
		--plot build/corridor3d.png --html build/corridor3d.html --quiet
	$(BUILD_DIR)/tools/cirrt_plan benchmark_configs/hairpin.cfg --seed $(HAIRPIN_SEED) --iterations 8000 --time 10 \
		--json build/hairpin-ci.json --quiet
	$(BUILD_DIR)/tools/cirrt_plan benchmark_configs/hairpin.cfg --planner cerrtstar --seed $(HAIRPIN_SEED) \
		--iterations 8000 --time 10 --json build/hairpin-ce.json --quiet
	$(PYTHON) demos/plot_plan.py build/hairpin.png build/hairpin-ci.json build/hairpin-ce.json --overlay
	@echo "wrote build/tunnel.png, build/gap.png, build/corridor3d.png, build/corridor3d.html (the 3D viewer) and build/hairpin.png"

# One primitive, its cost and feasibility verdict, and a plot of its inputs.
primitive-demo: build
	$(BUILD_DIR)/demos/primitive_demo --csv build/primitive_demo.csv
	$(PYTHON) demos/plot_primitive.py build/primitive_demo.csv build/primitive_demo.png
	@echo "wrote build/primitive_demo.png"

# The paper's Monte Carlo experiment (Sec. IV, Fig. 6) on the tunnel: RUNS seeds of CI and CE for 1 s each,
# medians of the best trajectory time and of the node count against computation time (about 4 minutes).
RUNS ?= 200
monte-carlo: build
	$(BUILD_DIR)/demos/monte_carlo benchmark_configs/tunnel.cfg --runs $(RUNS) --time 1 --jobs $(JOBS) \
		--csv build/monte_carlo_runs.csv --summary build/monte_carlo.csv
	$(PYTHON) demos/plot_monte_carlo.py build/monte_carlo.csv build/monte_carlo.png
	@echo "wrote build/monte_carlo.png, build/monte_carlo.csv and build/monte_carlo_runs.csv"

# The gap's collision-inclusive and collision-exclusive plans flown in MuJoCo (the seed paper's Fig. 9 in
# software): planned against executed paths with the contacts, and the tracking error.
sim-demo: build
	$(BUILD_DIR)/tools/cirrt_plan benchmark_configs/gap.cfg --seed 1 --time 1 --json build/sim_gap-ci.plan.json --quiet
	$(BUILD_DIR)/tools/cirrt_plan benchmark_configs/gap.cfg --planner cerrtstar --seed 1 --time 1 \
		--json build/sim_gap-ce.plan.json --quiet
	$(BUILD_DIR)/tools/cirrt_simulate benchmark_configs/gap.cfg build/sim_gap-ci.plan.json \
		--json build/sim_gap-ci.json --csv build/sim_gap-ci.csv --quiet
	$(BUILD_DIR)/tools/cirrt_simulate benchmark_configs/gap.cfg build/sim_gap-ce.plan.json --planner cerrtstar \
		--json build/sim_gap-ce.json --csv build/sim_gap-ce.csv --quiet
	$(PYTHON) demos/plot_simulation.py build/sim_gap.png \
		--case "gap, collision-inclusive (CI-RRT*)" build/sim_gap-ci.plan.json build/sim_gap-ci.json build/sim_gap-ci.csv \
		--case "gap, collision-exclusive (CE-RRT*)" build/sim_gap-ce.plan.json build/sim_gap-ce.json build/sim_gap-ce.csv
	@echo "wrote build/sim_gap.png"

# The OctoMap of benchmark_configs/room.bt, made again by ray-casting a simulated depth sensor (the file is
# committed; CTest checks that this makes the same bytes).
room-map: build
	$(BUILD_DIR)/demos/make_room_map benchmark_configs/room.bt

# The flight benchmark of issue 13: tunnel and gap, CI and CE, SIM_SEEDS plans flown nominally, the first
# SIM_PERTURBED_SEEDS of them SIM_RUNS times perturbed without and with replanning (about 30 s a plan).
SIM_SEEDS ?= 5
SIM_RUNS ?= 100
SIM_PERTURBED_SEEDS ?= 1
bench-sim: build
	$(PYTHON) scripts/bench_sim.py $(BUILD_DIR) build/bench_sim --seeds $(SIM_SEEDS) --runs $(SIM_RUNS) \
		--perturbed-seeds $(SIM_PERTURBED_SEEDS)

# Every problem's 1 s plans (CIRRTstar, seeds 1..FLIGHT_SEEDS) flown in MuJoCo, nominally and FLIGHT_RUNS times
# perturbed: planned contacts executed within 30 ms and 5 cm, unplanned contacts, rms tracking error, success rate
# (scripts/bench_flights.py; build/bench_flights/bench_flights.json). FLIGHT_PROBLEMS=a,b picks problems: all but
# hall by default, whose every flight takes over 10 minutes to simulate (FLIGHT_PROBLEMS=hall runs it).
FLIGHT_SEEDS ?= 10
FLIGHT_RUNS ?= 10
FLIGHT_PROBLEMS ?= tunnel,gap,corridor3d,forest,hysst_tunnel,room,pillars,hairpin,hairpin3d
bench-flights: build
	$(PYTHON) scripts/bench_flights.py $(BUILD_DIR)/tools build/bench_flights --seeds $(FLIGHT_SEEDS) \
		--runs $(FLIGHT_RUNS) --problems $(FLIGHT_PROBLEMS)

# AddressSanitizer + UndefinedBehaviorSanitizer build of every test.
asan:
	@$(MAKE) --no-print-directory test PRESET=asan

# ThreadSanitizer build of the tests of CIRRTstar's threads (tests/test_parallel.cpp, label parallel): the library and
# that test executable only.
tsan: deps
	cmake --preset tsan
	cmake --build --preset tsan -j $(JOBS)
	ctest --preset tsan

# Google Benchmark micro benchmarks (release build), then the load benchmark of large worlds against the cost of
# reading their files (scripts/bench_worlds.py: WORLD_ROUNDS rounds, one load per process for its peak memory).
WORLD_ROUNDS ?= 5
bench: build
	$(BUILD_DIR)/tests/perf/cirrt_perf --benchmark_min_time=1
	$(PYTHON) scripts/bench_worlds.py $(BUILD_DIR) build/bench_worlds --rounds $(WORLD_ROUNDS)

# The Python package's benchmark: plan()'s overhead over the C++ planner, the vectorised primitive against the C++
# loop (the README's table).
bench-python: build python
	$(VENV_PYTHON) scripts/bench_python.py $(BUILD_DIR)/tests/perf/cirrt_perf

# The scaling benchmark: CIRRTstar on three problems for SCALING_TIME s (one thread per run, two runs at a time),
# SCALING_SEEDS seeds, the neighbour index on (from the first node), off, and as by default; tree size, iterations per second and best trajectory time
# against computation time (build/scaling.csv, docs/scaling.png, the README's table on standard output).
SCALING_TIME ?= 30
SCALING_SEEDS ?= 2
SCALING_PROBLEMS ?= tunnel hysst_tunnel forest
bench-scaling: build
	rm -f build/scaling-*.csv
	for p in $(SCALING_PROBLEMS); do for s in $$(seq 1 $(SCALING_SEEDS)); do for i in on off default; do \
		echo "$(BUILD_DIR)/tools/cirrt_scaling benchmark_configs/$$p.cfg --time $(SCALING_TIME) --seed $$s --index $$i --csv build/scaling-$$p-$$s-$$i.csv"; \
	done; done; done | xargs -P 2 -I CMD sh -c CMD
	(head -n 1 -q build/scaling-*.csv | head -n 1; tail -q -n +2 build/scaling-*.csv) > build/scaling.csv
	$(PYTHON) scripts/plot_scaling.py build/scaling.csv docs/scaling.png

# The convergence benchmark: CIRRTstar and CERRTstar, defaults and paper = 1 (the seed paper's algorithm), on every
# problem for CONVERGENCE_TIME s (one thread per run, two runs at a time), CONVERGENCE_SEEDS seeds each, and the
# defaults again with each thread count of CONVERGENCE_THREADS above 1 (parameter threads; as many runs at a time as
# the cores hold, at least one); the median and quartiles of the best trajectory time against wall time
# (build/convergence.csv, its aggregate build/convergence-summary.csv, docs/convergence.png, the README's table on
# standard output). Every run's final trajectory is checked (cirrt_scaling exits 1 on an invalid one). With
# CONVERGENCE_TIME=1 and CONVERGENCE_SEEDS=100, the 1 s medians of benchmark_configs/README.md.
CONVERGENCE_TIME ?= 30
CONVERGENCE_SEEDS ?= 10
CONVERGENCE_PROBLEMS ?= tunnel gap corridor3d forest hysst_tunnel room pillars
CONVERGENCE_MODES ?= defaults paper
CORES := $(shell nproc 2>/dev/null || echo 2)
CONVERGENCE_THREADS ?= 2 $(shell [ $(CORES) -gt 2 ] && echo $(CORES))
bench-convergence: build
	rm -rf build/convergence && mkdir -p build/convergence
	for p in $(CONVERGENCE_PROBLEMS); do for pl in cirrtstar cerrtstar; do for m in $(CONVERGENCE_MODES); do \
		for s in $$(seq 1 $(CONVERGENCE_SEEDS)); do \
		echo "$(BUILD_DIR)/tools/cirrt_scaling benchmark_configs/$$p.cfg --planner $$pl --index default --time $(CONVERGENCE_TIME) --seed $$s $$([ $$m = paper ] && echo --set paper=1) --csv build/convergence/$$p-$$pl-$$m-$$s.csv"; \
	done; done; done; done | xargs -P 2 -I CMD sh -c CMD
	for t in $(CONVERGENCE_THREADS); do \
		for p in $(CONVERGENCE_PROBLEMS); do for pl in cirrtstar cerrtstar; do for s in $$(seq 1 $(CONVERGENCE_SEEDS)); do \
		echo "$(BUILD_DIR)/tools/cirrt_scaling benchmark_configs/$$p.cfg --planner $$pl --index default --time $(CONVERGENCE_TIME) --seed $$s --set threads=$$t --csv build/convergence/$$p-$$pl-threads$$t-$$s.csv"; \
		done; done; done | xargs -P $$(( $(CORES) / $$t > 0 ? $(CORES) / $$t : 1 )) -I CMD sh -c CMD; \
	done
	(head -n 1 -q build/convergence/*.csv | head -n 1; tail -q -n +2 build/convergence/*.csv) > build/convergence.csv
	$(PYTHON) scripts/plot_convergence.py build/convergence.csv benchmark_configs/best_known.csv docs/convergence.png \
		--aggregate build/convergence-summary.csv

clean:
	rm -rf build
