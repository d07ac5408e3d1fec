#!/usr/bin/env bash
# run.sh: the single-sphere mesh scenes in rheodem and LIGGGHTS 3.8, then the comparison table
# (docs/validation-liggghts.md). Not in ctest: it needs LIGGGHTS (Debian package `liggghts`).
#   bench/liggghts/scenes/run.sh [OUT] [--slow] [--liggghts-mode] [SCENE...]   (from the repository root)
# --liggghts-mode runs rheodem with [contact] mesh_semantics = "liggghts" (docs/config.md).
# OUT defaults to out/liggghts-scenes (out/liggghts-scenes-slow with --slow); SCENE names select
# scenes (default all). Needs build/release/rheo_scene_probe (cmake --build build/release
# --target rheo_scene_probe). Each scene runs in seconds, one code at a time, under nice.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
PROBE=${PROBE:-$PWD/build/release/rheo_scene_probe}
SLOW=""
MODE=""
OUT=""
SEL=()
for a in "$@"; do
    case "$a" in
        --slow) SLOW=--slow ;;
        --liggghts-mode) MODE=liggghts ;;
        *) if [[ -z "$OUT" ]]; then OUT=$a; else SEL+=("$a"); fi ;;
    esac
done
OUT=${OUT:-out/liggghts-scenes${SLOW:+-slow}}
command -v liggghts > /dev/null || { echo "run.sh: liggghts not found (apt-get install liggghts)" >&2; exit 2; }
[[ -x "$PROBE" ]] || { echo "run.sh: $PROBE missing (cmake --build build/release --target rheo_scene_probe)" >&2; exit 2; }
/usr/bin/python3 "$HERE/make_scenes.py" "$OUT" $SLOW > "$OUT.scenes.txt" 2>&1 || { cat "$OUT.scenes.txt" >&2; exit 2; }
mkdir -p "$OUT"
mv "$OUT.scenes.txt" "$OUT/scenes.txt"
if [[ -n "$MODE" ]]; then
    for c in "$OUT"/*/case.toml; do sed -i "s/^\[contact\]\$/[contact]\nmesh_semantics = \"$MODE\"/" "$c"; done
fi
for d in "$OUT"/*/; do
    name=$(basename "$d")
    if [[ ${#SEL[@]} -gt 0 ]] && [[ ! " ${SEL[*]} " =~ " $name " ]]; then continue; fi
    steps=$(awk '/^variable nsteps/ {print $4}' "$d/params.in")
    (cd "$d" && nice -n 10 "$PROBE" case.toml "$steps" > rheodem.txt)
    (cd "$d" && nice -n 10 liggghts -var mat ../materials.in -in "$HERE/in.scene" -echo none \
        -log log.lammps > screen.txt 2>&1) || { echo "liggghts failed in $d (see screen.txt)" >&2; exit 1; }
done
/usr/bin/python3 "$HERE/compare.py" "$OUT" "${SEL[@]}"
