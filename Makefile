# Two commands do all the set-up on a fresh machine:
#   make run   - installs what is missing, builds Release, runs the default case
#   make test  - same set-up, then the whole test suite through ctest
BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: all deps configure build run test bench fuzz clean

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

bench: build
	@for b in $(BUILD_DIR)/bench/bench_*; do echo "== $$b"; $$b; done

fuzz: deps  # libFuzzer targets in build-fuzz (docs/fuzzing.md): make fuzz [TARGET=case|csv|wav] [RUNS=1000000]
	@bash scripts/fuzz.sh $(or $(TARGET),all) $(or $(RUNS),1000000)

clean:
	@rm -rf $(BUILD_DIR)
