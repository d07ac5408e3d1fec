#!/usr/bin/env bash
# paraview_snapshot_test.sh RHEODEM SOURCE_DIR PVBATCH XVFB_RUN: a small FT4 program run with
# VTK output, opened in real ParaView (pvbatch under xvfb-run) through scripts/paraview_snapshot.py:
# every series loads with its sizes and arrays, and the pictures are written. Registered by
# CMakeLists.txt only where pvbatch and xvfb-run are installed (not in CI; docs/paraview.md).
set -euo pipefail
exe=$1 src=$2 pvbatch=$3 xvfb=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/case.toml" <<'CASE'
[run]
dt = 1.5e-5
threads = 1
[vessel]
preset = "ft4-25mm"
[particles.fill]
count = 150
diameter = 0.002
[program]
preset = "custom"
stop_height = 0.003
start_clearance = 0.001
[[program.step]]
kind = "fill"
[[program.step]]
kind = "settle"
[[program.step]]
kind = "traverse"
label = "test"
test_number = 1
direction = "down"
helix_angle_deg = -30
[output]
vtk_interval = 0.02
CASE
"$exe" run "$work/case.toml" -o "$work/run" -q
# xvfb-run -a alone starts its search for a free display at 99: two test runs at once (other
# worktrees, other builds) can both take it and one pvbatch aborts; start from a number of our own.
# On a loaded machine the X server may still not accept the connection ("bad X server
# connection"): that, and only that, is retried on another display, at most three times.
for attempt in 0 1 2; do
  if "$xvfb" -a -n $((200 + ($$ + 1700 * attempt) % 5000)) "$pvbatch" "$src/scripts/paraview_snapshot.py" \
      "$work/run" -o "$work/shot" --frames 2 > "$work/log.txt" 2>&1; then
    break
  fi
  if [ "$attempt" = 2 ] || ! grep -q "bad X server connection" "$work/log.txt"; then
    cat "$work/log.txt"; exit 1
  fi
  echo "paraview_snapshot_test: X server not ready (attempt $((attempt + 1))), retrying on another display"
done
cat "$work/log.txt"
grep -q "^particles: 150 points, 150 cells; point arrays .*'radius'.*'speed'" "$work/log.txt"
grep -q "^blade: [0-9]* points, 7000 cells; point arrays \[\], cell arrays \['contacts', 'force', 'force_magnitude'\]" "$work/log.txt"
grep -q "^vessel: " "$work/log.txt"
for f in "$work/shot_000.png" "$work/shot_001.png"; do
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "not a PNG: $f"; exit 1; }
done
echo "paraview_snapshot_test: passed"
