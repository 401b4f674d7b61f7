# Two commands do all the set-up on a fresh machine:
#   make run   - installs what is missing, builds Release, runs the default case
#   make test  - same set-up, then the whole test suite through ctest
BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: all deps configure build run test sanitize bench fuzz clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)
	@echo "railnoise: build/railnoise; Python: PYTHONPATH=$(abspath $(BUILD_DIR))/python $$(cat $(BUILD_DIR)/python/interpreter) -c 'import railnoise'"

run: build
	@$(BUILD_DIR)/railnoise run

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The fast part of the suite under AddressSanitizer and UndefinedBehaviorSanitizer (halt on the
# first finding), in its own build folder (-O1, no -march=native); the Python module is not built
# there. Left out: the memory estimate against the measured peak (the sanitizers' shadow memory
# inflates the peak), the regression figures (compared to 1e-9 for the default build's floating
# point, which -O1 without -march=native does not reproduce), the two slowest studies (3 and
# 2 minutes under the sanitizers) and the two seed-averaged time-vs-frequency checks of issue 10
# (slab, lateral rail: minutes under the sanitizers; the same code runs in the single-seed
# TimeVsFrequency test there), the 80-point Monte-Carlo sweep (its 16 and 64 seeds), the bundled
# number-of-flats study and the
# sweep over real MPI ranks (OpenMPI's own allocations at exit are reported as leaks by LSan), and
# the browser test of report.html (it checks the pages in Chromium; the report's C++ is covered by
# test_report and the CLI tests here), and the waveguide tests: Debian's libgmsh calls Eigen
# templates that the sanitizer build's own instantiations interpose; those allocate with Eigen's
# hand-aligned malloc while gmsh frees with free() (ASan: bad-free inside gmsh). They run in make test.
SANITIZE_DIR ?= build-sanitize
SANITIZE_EXCLUDE ?= TheMemoryEstimateBoundsThePeak|PipelineRegression|BandsAgreeWithin1dBAveragedOverSeeds|SlabTrackAgreesAveragedOverSeeds|LateralRailAgreesOnBallastedTrack|TendsToContinuousEBForCloseSoftSupports|MpiRanksGiveTheSerialTable|MonteCarloMeanOf16Seeds|NumberOfFlatsStudy|report.browser|Waveguide
sanitize: deps
	@cmake -S . -B $(SANITIZE_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
	  -DRAILNOISE_SANITIZE=ON -DRAILNOISE_BUILD_BENCH=OFF -DRAILNOISE_NATIVE=OFF >/dev/null
	@cmake --build $(SANITIZE_DIR) -j $(JOBS)
	@cd $(SANITIZE_DIR) && ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0 \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -E "$(SANITIZE_EXCLUDE)"

bench: build
	@for b in $(BUILD_DIR)/bench/bench_*; do echo "== $$b"; $$b; done

fuzz: deps  # libFuzzer targets in build-fuzz (docs/fuzzing.md): make fuzz [TARGET=case|csv|wav] [RUNS=1000000]
	@bash scripts/fuzz.sh $(or $(TARGET),all) $(or $(RUNS),1000000)

clean:
	@rm -rf $(BUILD_DIR)
