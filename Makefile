# rheodem top-level Makefile: the two Quick-start commands and a few conveniences.
#   make demo   install missing Debian packages, build Release, run the bundled default case
#   make test   install missing Debian packages, build Release, run the whole test suite
PRESET ?= release
BUILD := build/$(PRESET)
JOBS ?= $(shell nproc)
DEMO_CASE ?= cases/ft4-25mm-paper-baseline.toml
DEMO_OUT ?= out/demo

.PHONY: all deps build test demo bench asan clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/build.ninja: | deps
	cmake --preset $(PRESET)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest -j $(JOBS) --output-on-failure

demo: build
	$(BUILD)/rheodem run $(DEMO_CASE) -o $(DEMO_OUT)

bench: build
	$(BUILD)/rheo_bench

asan:
	$(MAKE) test PRESET=asan-ubsan

clean:
	rm -rf build out
