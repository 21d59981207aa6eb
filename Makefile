# Thin wrapper over CMake. `make test` and `make demo` work on a fresh Debian 12 machine.
BUILD ?= build
JOBS ?= $(shell nproc)
OUT ?= out/demo
MAKEFLAGS += --no-print-directory

.PHONY: all deps configure build test test-slow format format-check demo bench clean

all: build

deps:
	@deploy/setup.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build format-check
	@cd $(BUILD) && ctest -LE slow --output-on-failure -j $(JOBS)

test-slow: build
	@cd $(BUILD) && ctest -L slow --output-on-failure

demo: build
	@deploy/demo.sh $(BUILD) $(OUT)

# Every figure of docs/performance.md (about 40 minutes on two cores). BASE_CLI, a `hotbed`
# built from an earlier commit, adds the full model's comparison with it.
bench: build
	@for p in lammps liggghts; do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | \
	  grep -q "install ok installed" || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$p; done
	@bench/side_by_side.sh 3
	@BASE_CLI="$(BASE_CLI)" bench/coupled_reference.sh 0.02 3 1 2
	@bench/growth.sh 3 1 2
	@for t in 1 2; do $(BUILD)/bench/memory_bandwidth $$t; done
	@bench/cost_estimate.sh 2

SOURCES = $(shell git ls-files '*.cpp' '*.h' 2>/dev/null)

format:
	@clang-format -i $(SOURCES)

format-check: deps
	@clang-format --dry-run -Werror $(SOURCES) && echo "clang-format: clean"

clean:
	@rm -rf $(BUILD)
