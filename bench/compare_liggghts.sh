#!/usr/bin/env bash
# compare_liggghts.sh: rheodem (1 and 2 threads) and LIGGGHTS 3.8 (1 rank) on the whole FT4 downward
# test of the identical case, repeated: bench/compare_liggghts.py (its --help; docs/performance.md).
#   bench/compare_liggghts.sh [--repeat K] [--blades coarse,builtin] [--set key=value] [--window STEPS]
exec /usr/bin/python3 "$(dirname "$0")/compare_liggghts.py" "$@"
