# nasgrasp: the newcomer's entry points. Each target installs missing packages, builds, then acts.
BUILD ?= build
JOBS ?= 2
# Leaks are not checked: LibTorch, OpenMPI and Mesa keep allocations until exit by design.
ASAN_OPTIONS ?= detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0

.PHONY: all deps build run test regress sanitize coverage bench examples clean

all: build

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null
	@cmake --build $(BUILD) -j $(JOBS)

# The main job on the shipped defaults.
run: build
	@bash scripts/run-demo.sh $(BUILD)

# Every test (the CI run: about 5 minutes on 2 cores once built).
test: build
	@cd $(BUILD) && ctest -j $(JOBS) --output-on-failure --timeout 600

# The regression gate (experiments/regress.txt): fresh runs checked against the shipped
# baselines; exit 1 on a significant drop. .ci/run runs it after the tests.
regress: build
	@bash scripts/regress.sh $(BUILD)

# AddressSanitizer + UBSan (docs/testing.md): its own build folder, without jemalloc, then the tests
# that exercise memory the most. Any report fails the test it came from.
SANITIZE_BUILD ?= build-sanitize
SANITIZE_TESTS ?= SearchCommandTest|ArchitectureSearchTest|TrainerTest|DatasetGenerator|ExperimentRun|RunMerge|RunCommandTest|MainTest|CommandDetector|QuirkyCommand|CommandRun|Sha256|DetectableDrop|CodeChecks
SANITIZE_TARGETS ?= search_command_test architecture_search_test trainer_test dataset_generator_test \
  experiment_run_test run_merge_test run_command_test command_detector_test run_external_detectors_test main_test \
  sha256_test statistics_test
sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Release -DNASGRASP_SANITIZE=address,undefined \
	  -DNASGRASP_BUILD_BENCH=OFF > /dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target nasgrasp $(SANITIZE_TARGETS)
	@cd $(SANITIZE_BUILD) && ASAN_OPTIONS=$(ASAN_OPTIONS) UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest -R '$(SANITIZE_TESTS)' -j $(JOBS) --output-on-failure --timeout 1800

# Line and branch coverage per library (docs/testing.md): its own build folder, every test.
COVERAGE_BUILD ?= build-coverage
coverage:
	@bash scripts/install-deps.sh --coverage
	@bash scripts/coverage.sh $(COVERAGE_BUILD) $(JOBS)

bench: build
	@$(BUILD)/bench/sim_bench
	@$(BUILD)/bench/render_bench
	@$(BUILD)/bench/soft_bench
	@$(BUILD)/bench/detector_bench
	@$(BUILD)/bench/labeller_bench
	@$(BUILD)/bench/clutter_bench
	@$(BUILD)/bench/sweep_bench
	@$(BUILD)/bench/trainer_bench

# Bring your own detector (README, "Evaluate your own detector"): export the PyTorch examples to
# TorchScript and ONNX, run them and the Python antipodal detector through experiment files.
examples: build
	@/usr/bin/python3 examples/export_networks.py
	@$(BUILD)/nasgrasp run examples/grconvnet_style.yaml --out runs/grconvnet_style --jobs $(JOBS)
	@$(BUILD)/nasgrasp run examples/antipodal_python.yaml --out runs/antipodal_python --jobs $(JOBS)

clean:
	rm -rf $(BUILD)
