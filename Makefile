# nasgrasp: the newcomer's entry points. Each target installs missing packages, builds, then acts.
BUILD ?= build
JOBS ?= 2

.PHONY: all deps build run test test-all bench examples clean

all: build

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null
	@cmake --build $(BUILD) -j $(JOBS)

# The main job on the shipped defaults.
run: build
	@bash scripts/run-demo.sh $(BUILD)

# Fast tests (the default CI run); `make test-all` adds the slow ones.
test: build
	@cd $(BUILD) && ctest -LE slow -j $(JOBS) --output-on-failure --timeout 600

test-all: build
	@cd $(BUILD) && ctest -j $(JOBS) --output-on-failure --timeout 1200

bench: build
	@$(BUILD)/bench/sim_bench
	@$(BUILD)/bench/render_bench
	@$(BUILD)/bench/soft_bench
	@$(BUILD)/bench/detector_bench
	@$(BUILD)/bench/labeller_bench

# Bring your own detector (README, "Evaluate your own detector"): export the PyTorch examples to
# TorchScript and ONNX, run them and the Python antipodal detector through experiment files.
examples: build
	@/usr/bin/python3 examples/export_networks.py
	@$(BUILD)/nasgrasp run examples/grconvnet_style.yaml --out runs/grconvnet_style --jobs $(JOBS)
	@$(BUILD)/nasgrasp run examples/antipodal_python.yaml --out runs/antipodal_python --jobs $(JOBS)

clean:
	rm -rf $(BUILD)
