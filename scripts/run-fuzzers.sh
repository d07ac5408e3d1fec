#!/usr/bin/env bash
# Runs every libFuzzer target of build/fuzz for SECONDS each (default 600), JOBS at a time
# (default 2), at nice 19, each on its committed corpus fuzz/corpus/<target>/ (new inputs are
# added there). Logs go to build/fuzz/logs/<target>.log; the last lines of each are printed.
# Build first with `make fuzz`. Exit status 1 if any target found a crash.
set -uo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-600}
JOBS=${JOBS:-2}
mkdir -p build/fuzz/logs build/fuzz/artifacts
targets=()
for f in fuzz/fuzz_*.cpp; do targets+=("$(basename "$f" .cpp)"); done
run_one() {
    local t=$1
    mkdir -p "fuzz/corpus/$t"
    local maxlen=4096
    [ "$t" = fuzz_checkpoint ] && maxlen=65536
    nice -n 19 "build/fuzz/$t" -max_total_time="$SECONDS_EACH" -max_len="$maxlen" -timeout=20 \
        -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="build/fuzz/artifacts/$t-" \
        "fuzz/corpus/$t" > "build/fuzz/logs/$t.log" 2>&1
}
export -f run_one
export SECONDS_EACH
printf '%s\n' "${targets[@]}" | xargs -P "$JOBS" -I{} bash -c 'run_one {}'
status=0
for t in "${targets[@]}"; do
    echo "== $t"
    grep -E "^#[0-9]+.*DONE|stat::number_of_executed_units|cov: " "build/fuzz/logs/$t.log" | tail -n 3
    if grep -qE "ERROR: libFuzzer|SUMMARY: .*Sanitizer|deadly signal" "build/fuzz/logs/$t.log"; then
        echo "   CRASH: see build/fuzz/logs/$t.log and build/fuzz/artifacts/"
        status=1
    fi
done
exit $status
