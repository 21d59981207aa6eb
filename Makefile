# Thin wrapper over CMake. `make test` and `make demo` work on a fresh Debian 12 machine.
BUILD ?= build
JOBS ?= $(shell nproc)
OUT ?= out/demo

.PHONY: all deps configure build test test-slow demo bench clean

all: build

deps:
	@deploy/setup.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest -LE slow --output-on-failure -j $(JOBS)

test-slow: build
	@cd $(BUILD) && ctest -L slow --output-on-failure

demo: build
	@$(BUILD)/client/hotbed run cases/demo.json -o $(OUT) --threads $(JOBS)

bench: build
	@bench/dem_reference.sh --threads $(JOBS)

clean:
	@rm -rf $(BUILD)
