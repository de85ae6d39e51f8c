# steady: the commands a developer and CI run. From a fresh clone on Debian 12, as root:
#
#   make demo       install what is missing, build, run the paper's two experiments on the
#                   simulated arm and plan a 6-DOF stop; logs and figures into out/
#   make test       install what is missing, build, run every check CI runs (well under 20 min)
#
# Other targets: deps, build, bench, campaign (1e8 random trajectories), format, clean.

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c

JOBS ?= 2
BUILD ?= build
BUILD_ASAN ?= build-asan
BUILD_FUZZ ?= build-fuzz
FUZZ_SECONDS ?= 30
CAMPAIGN_COUNT ?= 100000000
STEADY_OTG := $(BUILD)/apps/steady-otg/steady-otg

# Everything the build, the tests, the demo and the fuzzer need from Debian.
DEB_PACKAGES := g++ make cmake python3 python3-matplotlib gzip \
  python3-scipy nlohmann-json3-dev libcli11-dev libfmt-dev libgtest-dev libbenchmark-dev libeigen3-dev \
  libmujoco-dev libqhull-dev libyaml-cpp-dev liborocos-kdl-dev clang libclang-rt-14-dev clang-format \
  valgrind libosmesa6-dev ffmpeg pybind11-dev python3-pybind11 python3-dev python3-numpy \
  python3-pytest python3-yaml python3-setuptools python3-venv

CMAKE_FLAGS ?=

.PHONY: all deps build test demo bench campaign figures format clean \
        test-release test-asan test-memcheck test-consumer test-fuzz

all: build

# --- dependencies: apt-get only what is missing (needs root when something is) -----------------
deps:
	@missing=""; \
	for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' "$$p" 2>/dev/null | grep -q "install ok installed" \
	    || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then echo "deps: all Debian packages present"; exit 0; fi; \
	echo "deps: installing$$missing"; \
	if [ "$$(id -u)" != 0 ]; then \
	  echo "deps: run as root (or install them yourself):$$missing" >&2; exit 1; \
	fi; \
	export DEBIAN_FRONTEND=noninteractive; \
	apt-get update -q; \
	apt-get install -y -q --no-install-recommends $$missing

# --- the Release build, warnings as errors (with the Python package: build/python) --------------
build:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSTEADY_WERROR=ON -DSTEADY_BUILD_PYTHON=ON \
	  $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j$(JOBS)

# --- make test: every step runs; the failed ones are listed at the end --------------------------
test: deps
	@failed=""; passed=0; start=$$SECONDS; \
	for step in test-release test-asan test-memcheck test-consumer test-fuzz; do \
	  t0=$$SECONDS; echo "=== $$step"; \
	  if $(MAKE) --no-print-directory $$step; then \
	    echo "=== $$step passed ($$((SECONDS - t0)) s)"; passed=$$((passed + 1)); \
	  else echo "=== $$step FAILED ($$((SECONDS - t0)) s)"; failed="$$failed $$step"; fi; \
	done; \
	nfailed=$$(echo $$failed | wc -w); \
	echo "=== make test took $$((SECONDS - start)) s; failed steps:$${failed:- none}"; \
	echo "steps: $$passed passed, $$nfailed failed"; \
	[ -z "$$failed" ]

# The oracle's and the property tests' summary lines from a ctest run (ctest shows the output of
# failed tests only).
test_summaries = echo "--- summaries ($(1))"; \
	grep -hE '\((verify_otg\.py|steady_otg_check)\): |NOT CHECKED|FULL ORACLE|^\[ property \]' \
	  $(1)/Testing/Temporary/LastTest.log || true

# Release build; unit, property, example and oracle tests (the oracle runs every file of
# ../shared/oracle when it is there, else the subset in tests/data/oracle-subset), and the
# Python package's pytest tests and examples (ctest -L python).
test-release: build
	@status=0; ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS) || status=$$?; \
	$(call test_summaries,$(BUILD)); exit $$status

# AddressSanitizer + UndefinedBehaviorSanitizer build of the tests; fewer random cases and the
# oracle subset only, and without the MuJoCo simulation layer (ASAN_FLAGS=-DSTEADY_BUILD_SIM=ON
# adds it), to stay within the time budget.
ASAN_FLAGS ?= -DSTEADY_BUILD_SIM=OFF
test-asan:
	cmake -S . -B $(BUILD_ASAN) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DSTEADY_SANITIZE=ON \
	  -DSTEADY_WERROR=ON -DSTEADY_BUILD_BENCH=OFF $(ASAN_FLAGS) $(CMAKE_FLAGS)
	cmake --build $(BUILD_ASAN) -j$(JOBS)
	@status=0; STEADY_ORACLE_SUBSET=1 STEADY_PROPERTY_COUNT=50000 \
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(BUILD_ASAN) --output-on-failure -j$(JOBS) || status=$$?; \
	$(call test_summaries,$(BUILD_ASAN)); exit $$status

# Valgrind's memcheck on the Release build's OTG unit tests and a short property run: the
# solvers' scratch arrays are left unset past their counts (no clearing on the hot path), and a
# read of an unset entry is an error here (ASan does not see it). The allocation test is left
# out (valgrind replaces the allocator it counts), and so are the two longest re-planning tests.
MEMCHECK_TESTS := calculator generator position_solver velocity_solver feasible_durations \
  profile brake problem polynomial checker
MEMCHECK := valgrind -q --error-exitcode=99 --track-origins=yes
test-memcheck: build
	@for t in $(MEMCHECK_TESTS); do \
	  echo "memcheck: steady_otg_test_$$t"; \
	  $(MEMCHECK) $(BUILD)/tests/otg/steady_otg_test_$$t --gtest_brief=1 \
	    --gtest_filter=-Generator.ReplanEveryCycleSixDofs:Generator.ReplanEveryCycleRandomProblems; \
	done; \
	echo "memcheck: steady_otg_test_property (20000 cases)"; \
	$(MEMCHECK) $(BUILD)/tests/otg/steady_otg_test_property --count 20000 --seed 11 --jobs $(JOBS) \
	  --gtest_brief=1

# `cmake --install` into a temporary prefix, then a consumer project uses find_package(steady).
test-consumer: build
	tests/consumer/run.sh $(BUILD)

# libFuzzer on the batch input path (clang, separate build dir), for FUZZ_SECONDS.
test-fuzz:
	cmake -S . -B $(BUILD_FUZZ) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSTEADY_BUILD_FUZZ=ON -DSTEADY_BUILD_TESTS=OFF -DSTEADY_BUILD_BENCH=OFF \
	  -DSTEADY_BUILD_SIM=OFF -DSTEADY_BUILD_EXAMPLES=OFF $(CMAKE_FLAGS)
	cmake --build $(BUILD_FUZZ) -j$(JOBS) --target fuzz_batch
	fuzz/run.sh $(BUILD_FUZZ)/fuzz/fuzz_batch $(FUZZ_SECONDS)

# --- the demo: the paper's two experiments on the simulated arm (supervisor on, then off), ----
# --- and a 6-DOF stop planned by the OTG alone -------------------------------------------------
STEADY_SIM := $(BUILD)/apps/steady-sim/steady-sim
demo: deps build
	mkdir -p out
	$(STEADY_SIM) run scenarios/paper-velocity-stop.yaml --out out/paper-velocity-stop --video
	$(STEADY_SIM) run scenarios/paper-velocity-stop-sync.yaml --out out/paper-velocity-stop-sync
	$(STEADY_SIM) run scenarios/paper-pose-stop.yaml --out out/paper-pose-stop --video
	$(STEADY_SIM) run scenarios/paper-velocity-stop.yaml --out out/paper-velocity-stop-off \
	  --supervisor off --video
	$(STEADY_SIM) run scenarios/paper-pose-stop.yaml --out out/paper-pose-stop-off --supervisor off \
	  --video
	$(STEADY_OTG) plan examples/stop_6dof.json --cycle 0.001 --csv out/stop_6dof.csv \
	  --plot out/stop_6dof.png
	@echo "demo: wrote out/paper-{velocity,pose}-stop{,-off}/ (log.csv, events.jsonl, figures," \
	  "video.mp4, keyframes.png), out/paper-velocity-stop-sync/" \
	  "and out/stop_6dof.{csv,png}"

# --- speed: Google Benchmark programs, and the CLI's timing of the oracle cases ----------------
bench: deps build
	$(BUILD)/bench/bench_otg --benchmark_counters_tabular=true
	@shared=$$(cd ../shared 2>/dev/null && pwd || true); \
	if [ -n "$$shared" ]; then \
	  tmp=$$(mktemp -d); trap 'rm -rf "$$tmp"' EXIT; \
	  for set in position-1dof position-6dof velocity-1dof velocity-6dof; do \
	    zcat "$$shared/oracle/$$set.jsonl.gz" >"$$tmp/$$set.jsonl"; \
	    echo "steady-otg bench $$set:"; $(STEADY_OTG) bench --input "$$tmp/$$set.jsonl" --repeat 50; \
	  done; \
	fi

# --- the random-test campaign: CAMPAIGN_COUNT (1e8) trajectories, about 15 min on 2 cores -----
# (tests/otg/test_property.cpp: --count is the total over all property tests, --jobs threads.)
campaign: deps build
	$(BUILD)/tests/otg/steady_otg_test_property --count $(CAMPAIGN_COUNT) --jobs $(JOBS)

# --- the figures of docs/otg.md (matplotlib), from the library's own output -------------------
figures: build
	/usr/bin/python3 docs/make_figures.py $(STEADY_OTG)

# --- style --------------------------------------------------------------------------------------
format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_FUZZ) out
