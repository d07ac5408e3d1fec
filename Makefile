# rheodem top-level Makefile: the two Quick-start commands and a few conveniences.
#   make demo   install missing Debian packages, build Release, run the bundled default case
#   make test   install missing Debian packages, build Release, run the whole test suite
#               (the build also makes the Python package in build/release/python, docs/python.md)
#   make asan-fast  ASan + UBSan build of the tests; runs all but the long end-to-end ones
#   make fuzz   build the libFuzzer targets (clang); scripts/run-fuzzers.sh runs them
#   make validate-quick  a reduced Figure 1 study (4 points x 2 replicates, 700 spheres) and the
#               check that flow energy rises with mu_s and mu_r (docs/validation.md); not in ctest
PRESET ?= release
BUILD := build/$(PRESET)
JOBS ?= $(shell nproc)
DEMO_CASE ?= cases/ft4-25mm-paper-baseline.toml
DEMO_OUT ?= out/demo
QUICK_STUDY ?= examples/paper/quick/fig1-quick.toml
QUICK_OUT ?= out/validate-quick
QUICK_JOBS ?= 2

# The end-to-end tests that run FT4 programs (minutes each under ASan; the code they run is
# covered by the faster tests, and they run in the release suite), and the 2-rank MPI study
# (LeakSanitizer reports the Open MPI runtime's own allocations, in its dlopen'ed components,
# which no suppression by module can name; the dispatcher runs in the release suite).
ASAN_EXCLUDE ?= Bench\.WholeTest|Ft4Program|Ft4ModulePhysics|Ft4Clumps|Resume\.KillDuringFt4|StudyRun\.TwoRankMpi|CalibrateCluster

.PHONY: all deps build test demo bench asan asan-fast fuzz validate-quick clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/build.ninja: | deps
	cmake --preset $(PRESET)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)
	@if [ -d $(BUILD)/python/rheodem ]; then \
	  echo "Python package rheodem: PYTHONPATH=$(BUILD)/python /usr/bin/python3 (docs/python.md)"; fi

test: build
	cd $(BUILD) && ctest -j $(JOBS) --output-on-failure

demo: build
	$(BUILD)/rheodem run $(DEMO_CASE) -o $(DEMO_OUT)

# Resumes an interrupted run of the same study; `rm -rf $(QUICK_OUT)` for a fresh one.
validate-quick: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) --target rheodem -j $(JOBS)
	@start=$$(date +%s); \
	$(BUILD)/rheodem study $(QUICK_STUDY) -o $(QUICK_OUT) --jobs $(QUICK_JOBS) \
	  $$(test -f $(QUICK_OUT)/study.json && echo --resume) && \
	$(BUILD)/rheodem analyze $(QUICK_OUT) && \
	echo "validate-quick: study took $$(( $$(date +%s) - start )) s" && \
	/usr/bin/python3 scripts/check_validate_quick.py $(QUICK_OUT)

bench: build
	$(BUILD)/rheo_bench

asan:
	$(MAKE) test PRESET=asan-ubsan

asan-fast: deps
	cmake --preset asan-ubsan
	cmake --build build/asan-ubsan -j $(JOBS)
	cd build/asan-ubsan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest -j $(JOBS) --output-on-failure -E '$(ASAN_EXCLUDE)'

fuzz: deps
	cmake --preset fuzz
	cmake --build build/fuzz -j $(JOBS)

clean:
	rm -rf build out
