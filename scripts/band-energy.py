#!/usr/bin/python3
"""band-energy.py: flow energy over the top D mm of each bed, per case and per design point of a
study directory (docs/validation.md section 6).

    scripts/band-energy.py STUDY_DIR DEPTH_MM [-o OUT.csv]

Beds filled to the same mass settle to different heights when the particles pack differently
(clump shapes), and a traverse to a fixed stop height then sweeps different depths of bed. This
takes, for each complete case, the running FT4 energy of its downward test (traverse_01.csv,
column energy_mJ against height_mm, linearly interpolated) between the settled bed top
(summary.json bed_height_mm) and DEPTH_MM below it: the energy of the same depth of every bed.
A case whose traverse does not reach that depth is left out with a note on stderr.
A failed case (the overlap guard, exit 3) whose traverse got past the band counts too: its
energy over the band was recorded before the failure (traverse_01.csv.tmp, the rows written up
to the failure); its bed top is the traverse's start height less program.start_clearance (the
runner starts every traverse that far above the bed top; manifest.json), and its row says
"failed" in the status column.
Writes one row per case and, after them, one per design point (mean, SD, n); exit 2 on bad input.
"""
import argparse
import csv
import json
import statistics
import sys
from pathlib import Path


def fail(msg):
    print(f"band-energy.py: {msg}", file=sys.stderr)
    sys.exit(2)


def start_height(path):
    """The start tip height (mm) from the traverse file's first comment line."""
    with open(path) as f:
        first = f.readline()
    try:
        return float(first.split("tip height")[1].split("->")[0])
    except (IndexError, ValueError):
        fail(f"{path}: first line has no 'tip height A -> B mm'")


def traverse(path):
    heights, energies = [], []
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if not rows or "height_mm" not in rows[0] or "energy_mJ" not in rows[0]:
        fail(f"{path}: no header with height_mm and energy_mJ")
    h, e = rows[0].index("height_mm"), rows[0].index("energy_mJ")
    for line, r in enumerate(rows[1:], start=2):
        try:
            heights.append(float(r[h]))
            energies.append(float(r[e]))
        except (ValueError, IndexError):
            fail(f"{path}: data row {line}: not a number in height_mm or energy_mJ")
    return heights, energies


def energy_at(heights, energies, z):
    """Running energy at tip height z (the traverse runs downwards: heights decrease)."""
    pts = sorted(zip(heights, energies))
    if not pts or z < pts[0][0] or z > pts[-1][0]:
        return None
    for (h0, e0), (h1, e1) in zip(pts, pts[1:]):
        if h0 <= z <= h1:
            return e0 if h1 == h0 else e0 + (e1 - e0) * (z - h0) / (h1 - h0)
    return pts[0][1]


def level_text(factor, value):
    """A case's value of a factor as text: the category name for a categorical factor."""
    cats = factor.get("categories")
    return cats[int(value)] if cats else f"{value:g}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study_dir")
    ap.add_argument("depth_mm", type=float)
    ap.add_argument("-o", "--out")
    a = ap.parse_args()
    if not a.depth_mm > 0:
        fail(f"DEPTH_MM = {a.depth_mm}: must be > 0")
    d = Path(a.study_dir)
    try:
        plan = json.loads((d / "study.json").read_text())
    except (OSError, json.JSONDecodeError) as e:
        fail(f"{d / 'study.json'}: {e}")
    labels = [f["label"] for f in plan["factors"]]
    rows, per_point = [], {}
    for c in plan["cases"]:
        cdir = d / "cases" / c["id"]
        try:
            st = json.loads((cdir / "case_status.json").read_text())
        except (OSError, json.JSONDecodeError):
            continue  # not finished
        status = st.get("status")
        if status == "complete":
            s = json.loads((cdir / "summary.json").read_text())
            top, total = s["bed_height_mm"], f"{s['flow_energy_mJ']:.6g}"
            tfile = cdir / "traverse_01.csv"
        elif status == "failed":
            tfile = cdir / "traverse_01.csv.tmp"
            if not tfile.exists():
                continue  # failed before the test
            man = json.loads((cdir / "manifest.json").read_text())
            top = start_height(tfile) - 1e3 * man["config"]["program"]["start_clearance"]
            total = ""
        else:
            continue
        hs, es = traverse(tfile)
        e_top, e_bot = energy_at(hs, es, top), energy_at(hs, es, top - a.depth_mm)
        if e_bot is None:
            print(f"band-energy.py: {c['id']}: the traverse ends above {top - a.depth_mm:.3f} mm "
                  f"(bed top {top:.3f} mm - {a.depth_mm} mm): left out", file=sys.stderr)
            continue
        e = e_bot - (e_top or 0.0)
        values = [level_text(f, v) for f, v in zip(plan["factors"], c["values"])]
        rows.append([c["id"], c["point"], c["replicate"], *values, status, f"{top:.4f}", f"{e:.6g}", total])
        per_point.setdefault(c["point"], (values, []))[1].append(e)
    out = open(a.out, "w", newline="") if a.out else sys.stdout
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["case", "point", "replicate", *labels, "status", "bed_height_mm",
                f"band_energy_mJ_top_{a.depth_mm:g}mm", "flow_energy_mJ"])
    w.writerows(rows)
    w.writerow([])
    w.writerow(["point", *labels, "band_energy_mean_mJ", "band_energy_sd_mJ", "n"])
    for p in sorted(per_point):
        values, es = per_point[p]
        sd = statistics.stdev(es) if len(es) > 1 else 0.0
        w.writerow([p, *values, f"{statistics.mean(es):.6g}", f"{sd:.3g}", len(es)])
    if a.out:
        out.close()


if __name__ == "__main__":
    main()
