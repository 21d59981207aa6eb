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

bench: build
	@bench/dem_reference.sh --threads $(JOBS)

SOURCES = $(shell git ls-files '*.cpp' '*.h' 2>/dev/null)

format:
	@clang-format -i $(SOURCES)

format-check: deps
	@clang-format --dry-run -Werror $(SOURCES) && echo "clang-format: clean"

clean:
	@rm -rf $(BUILD)
