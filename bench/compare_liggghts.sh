#!/usr/bin/env bash
# compare_liggghts.sh: rheodem bench and LIGGGHTS 3.8 on the same FT4 window, same machine, same
# number of steps; prints particle-steps per second of both and the per-core ratio for 1 thread vs
# 1 MPI rank and 2 threads vs 2 ranks (docs/performance.md).
#   bench/compare_liggghts.sh [STEPS]        (default 10000; run from the repository root)
# Installs the Debian package liggghts if missing (this script only; not a project dependency).
set -euo pipefail
STEPS=${1:-10000}
EXE=${RHEODEM:-build/release/rheodem}
CASE=${CASE:-bench/ft4-bench.toml}
WORK=${WORK:-out/bench/liggghts}
if ! command -v liggghts > /dev/null; then
    echo "installing the Debian package liggghts (comparison only)" >&2
    apt-get install -y liggghts > /dev/null
fi
mkdir -p "$WORK"
ours() {  # threads -> particle-steps/s
    "$EXE" bench --case "$CASE" --threads "$1" --steps "$STEPS" --liggghts "$WORK" -q \
        | tee "$WORK/rheodem_t$1.txt" | awk '/^particle_steps_per_s:/ {print $2}'
}
theirs() {  # ranks -> particle-steps/s, from "Loop time of T on P procs for N steps with M atoms"
    local deck="$PWD/bench/liggghts/in.ft4-bench"
    (cd "$WORK" && OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np "$1" \
        liggghts -var dir . -in "$deck" -log "log_np$1.lammps" -echo none > "screen_np$1.txt" 2>&1) ||
        echo "liggghts -np $1 exited with status $? (see $WORK/screen_np$1.txt)" >&2
    awk '/^Loop time of/ {printf "%.0f\n", $9 * $12 / $4; found = 1} END {if (!found) print 0}' \
        "$WORK/log_np$1.lammps"
}
r1=$(ours 1); l1=$(theirs 1)
r2=$(ours 2); l2=$(theirs 2)
awk -v r1="$r1" -v r2="$r2" -v l1="$l1" -v l2="$l2" -v n="$STEPS" 'BEGIN {
    printf "FT4 bench window, %d steps (particle-steps per second)\n", n
    printf "  rheodem  1 thread : %12.0f    LIGGGHTS 1 rank : %12.0f    ratio %.2f\n", r1, l1, r1 / l1
    printf "  rheodem  2 threads: %12.0f    LIGGGHTS 2 ranks: %12.0f    ratio %.2f\n", r2, l2, r2 / l2
    printf "  scaling 2/1: rheodem %.2f, LIGGGHTS %.2f\n", r2 / r1, l2 / l1
}'
