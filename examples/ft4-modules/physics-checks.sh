#!/bin/sh
# physics-checks.sh: the FT4 module physics checks (docs/validation.md "FT4 modules: physics
# checks") with 3 fill seeds per level, the measurement the docs quote, the disabled shear cell
# checks included (they fail on the default head: docs/validation.md says why). ctest runs the
# compressibility check with one seed per level against the SDs measured here
# (tests/test_ft4_module_physics.cpp).
#
#   examples/ft4-modules/physics-checks.sh [BUILD_DIR]      (default build/release)
#
# 18 runs of rheodem (12 shear cells of 900 spheres, 6 compressibility runs), two at a time: about
# 5 minutes on two free cores. Each test prints every
# replicate's value ("[ measured ]" lines).
set -eu
build=${1:-build/release}
exe="$build/test_ft4_module_physics"
if [ ! -x "$exe" ]; then
    echo "physics-checks.sh: $exe not found (build it: cmake --build $build --target test_ft4_module_physics)" >&2
    exit 2
fi
RHEO_FT4_PHYSICS_SEEDS=3 exec "$exe" --gtest_also_run_disabled_tests --gtest_filter='Ft4ModulePhysics.*'
