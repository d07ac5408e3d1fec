#!/usr/bin/env bash
# archive-study.sh: copies the small files of a finished study directory into a folder of the
# repository (docs/validation.md: every number there comes from such a folder), so that
# `rheodem analyze DEST` and `rheodem report DEST` regenerate its tables and figures.
#   scripts/archive-study.sh STUDY_DIR DEST
# Kept: study.json, results.csv/json, analysis/, report/*.png, and per case its status,
# manifest, summary, traverse CSVs and their JSON sidecars. Left out: beds, series.csv, VTK, checkpoints (large, and
# not read by analyze or report).
set -euo pipefail
if [ $# -ne 2 ]; then
    echo "usage: scripts/archive-study.sh STUDY_DIR DEST" >&2
    exit 2
fi
src=$1
dest=$2
if [ ! -f "$src/study.json" ] || [ ! -f "$src/results.csv" ]; then
    echo "archive-study.sh: $src is not a study directory (no study.json or results.csv)" >&2
    exit 2
fi
mkdir -p "$dest"
cp "$src/study.json" "$src/results.csv" "$dest/"
[ -f "$src/results.json" ] && cp "$src/results.json" "$dest/"
if [ -d "$src/analysis" ]; then
    mkdir -p "$dest/analysis"
    cp "$src"/analysis/* "$dest/analysis/"
fi
if [ -d "$src/report" ]; then
    mkdir -p "$dest/report"
    cp "$src"/report/*.png "$dest/report/" 2>/dev/null || true
fi
n=0
for c in "$src"/cases/*/; do
    [ -d "$c" ] || continue
    name=$(basename "$c")
    mkdir -p "$dest/cases/$name"
    for f in case_status.json manifest.json summary.json; do
        [ -f "$c/$f" ] && cp "$c/$f" "$dest/cases/$name/"
    done
    cp "$c"/traverse_*.csv "$dest/cases/$name/" 2>/dev/null || true
    cp "$c"/traverse_*.json "$dest/cases/$name/" 2>/dev/null || true  # sidecars (runs since session 14)
    cp "$c"/traverse_*.csv.tmp "$dest/cases/$name/" 2>/dev/null || true  # a failed case: its rows up to the failure
    n=$((n + 1))
done
echo "archived $n cases of $src into $dest ($(du -sh "$dest" | cut -f1))"
