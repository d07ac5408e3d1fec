#!/usr/bin/python3
"""band-energy.py: flow energy over the top D mm of each bed, per case and per design point of a
study directory (docs/validation.md section 6).

    scripts/band-energy.py STUDY_DIR DEPTH_MM [-o OUT.csv] [--plot FIG.png]
    scripts/band-energy.py STUDY_DIR --to-height H_MM [-o OUT.csv] [--plot FIG.png]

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
With --to-height the band ends at the tip height H_MM instead (from each bed's top down to H_MM):
for beds of the same height, as after an FT4 split, the energy to a common end a little above the
stop height, so that a case that failed (overlap guard) after passing H_MM counts too.
Writes one row per case and, after them, one per design point (mean, SD, n); exit 2 on bad input.
--plot draws the figure in the paper's style against depth below each bed's top: axial force and
torque (mean over the point's replicates, +- SD band, to the depth all of them reached) and the
band energy per point (mean +- SD, n under the bar); needs python3-matplotlib.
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


def start_height(path, config):
    """The start tip height (mm) of a traverse file: its sidecar traverse_NN.json (start_height_mm,
    written when the traverse ends), else the first comment line of a run before session 14, else
    (a traverse cut short by a failure: traverse_NN.csv.tmp, no sidecar) the first row's height
    plus program.row_spacing (the first row is written one row spacing below the start, to within
    one time step's travel)."""
    side = Path(str(path).removesuffix(".tmp").removesuffix(".csv") + ".json")
    if side.exists():
        try:
            return float(json.loads(side.read_text())["start_height_mm"])
        except (OSError, json.JSONDecodeError, KeyError, TypeError, ValueError) as e:
            fail(f"{side}: no start_height_mm ({e})")
    with open(path) as f:
        first = f.readline()
    if first.startswith("#"):
        try:
            return float(first.split("tip height")[1].split("->")[0])
        except (IndexError, ValueError):
            fail(f"{path}: first line has no 'tip height A -> B mm'")
    hs = traverse(path, ("height_mm",))[0]
    if not hs:
        fail(f"{path}: no rows and no sidecar {side.name}: the start height is unknown")
    return hs[0] + 1e3 * config["program"]["row_spacing"]


def traverse(path, columns=("height_mm", "energy_mJ")):
    """The named columns of a traverse CSV, as lists of floats."""
    with open(path, newline="") as f:
        # RFC 4180; runs before session 14 also had '#' comment lines (skipped)
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if not rows or any(c not in rows[0] for c in columns):
        fail(f"{path}: no header with {', '.join(columns)}")
    idx = [rows[0].index(c) for c in columns]
    out = [[] for _ in columns]
    for line, r in enumerate(rows[1:], start=2):
        try:
            for o, i in zip(out, idx):
                o.append(float(r[i]))
        except (ValueError, IndexError):
            fail(f"{path}: data row {line}: not a number in {', '.join(columns)}")
    return out


def plot(path, title, band_mm, points, curves, absolute=False):
    """points: {point: (label, [band energies])}; curves: {point: [(y, force, torque) lists]}, y the
    depth below the bed top, or with absolute the tip height (band_mm then the band's lower end)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError:
        fail("--plot needs matplotlib and numpy (Debian: python3-matplotlib)")
    fig, ax = plt.subplots(1, 3, figsize=(15, 5.5), gridspec_kw={"width_ratios": [1, 1, 0.9]})
    order = sorted(points)
    colours = {p: plt.cm.viridis(k / max(1, len(order) - 1)) for k, p in enumerate(order)}
    for p in order:
        cs = curves.get(p, [])
        if not cs:
            continue
        if absolute:  # the heights all the replicates passed
            grid = np.linspace(max(min(c[0]) for c in cs), min(max(c[0]) for c in cs), 60)
        else:
            grid = np.linspace(0.0, min(max(c[0]) for c in cs), 60)
        for k, name in ((1, "axial force F (N)"), (2, "torque T (mN m)")):
            ys = np.array([np.interp(grid, np.array(c[0]), np.array(c[k])) for c in cs])
            mean = ys.mean(axis=0)
            sd = ys.std(axis=0, ddof=1) if len(ys) > 1 else np.zeros_like(grid)
            a = ax[k - 1]
            a.plot(mean, grid, color=colours[p], label=f"{points[p][0]} (n={len(ys)})")
            a.fill_betweenx(grid, mean - sd, mean + sd, color=colours[p], alpha=0.25, lw=0)
            a.set_xlabel(name)
    for a in ax[:2]:
        a.axhline(band_mm, color="grey", lw=0.8, ls="--")
        if absolute:
            a.set_ylabel("blade tip height (mm)")
        else:
            a.invert_yaxis()
            a.set_ylabel("depth of the blade tip below the bed top (mm)")
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=7)
    xs = np.arange(len(order))
    means = [np.mean(points[p][1]) for p in order]
    sds = [np.std(points[p][1], ddof=1) if len(points[p][1]) > 1 else 0.0 for p in order]
    ax[2].bar(xs, means, yerr=sds, capsize=4, color=[colours[p] for p in order])
    ax[2].set_xticks(xs)
    many = len(order) > 5
    ax[2].set_xticklabels([points[p][0].replace(", ", " " if many else "\n") + f"\nn={len(points[p][1])}"
                           for p in order], fontsize=6 if many else 7, rotation=40 if many else 0,
                          ha="right" if many else "center")
    ax[2].set_ylabel(f"flow energy, bed top to {band_mm:g} mm (mJ, mean ± SD)" if absolute
                     else f"flow energy of the top {band_mm:g} mm (mJ, mean ± SD)")
    ax[2].grid(alpha=0.3, axis="y")
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(path, dpi=110)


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
    ap.add_argument("depth_mm", type=float, nargs="?")
    ap.add_argument("--to-height", type=float, metavar="H_MM",
                    help="end the band at this tip height instead of DEPTH_MM below each bed top")
    ap.add_argument("-o", "--out")
    ap.add_argument("--plot")
    a = ap.parse_args()
    if (a.depth_mm is None) == (a.to_height is None):
        fail("give either DEPTH_MM or --to-height H_MM")
    if a.depth_mm is not None and not a.depth_mm > 0:
        fail(f"DEPTH_MM = {a.depth_mm}: must be > 0")
    if a.to_height is not None and not a.to_height >= 0:
        fail(f"--to-height = {a.to_height}: must be >= 0 (mm above the floor)")
    absolute = a.to_height is not None
    d = Path(a.study_dir)
    try:
        plan = json.loads((d / "study.json").read_text())
    except (OSError, json.JSONDecodeError) as e:
        fail(f"{d / 'study.json'}: {e}")
    labels = [f["label"] for f in plan["factors"]]
    rows, per_point, curves = [], {}, {}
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
            top = start_height(tfile, man["config"]) - 1e3 * man["config"]["program"]["start_clearance"]
            total = ""
        else:
            continue
        hs, es, fs, ts = traverse(tfile, ("height_mm", "energy_mJ", "force_N", "torque_mNm"))
        bottom = a.to_height if absolute else top - a.depth_mm
        if bottom >= top:
            fail(f"{c['id']}: bed top {top:.3f} mm is not above the band's end {bottom:.3f} mm")
        e_top, e_bot = energy_at(hs, es, top), energy_at(hs, es, bottom)
        if e_bot is None:
            print(f"band-energy.py: {c['id']}: the traverse ends above {bottom:.3f} mm "
                  f"(bed top {top:.3f} mm): left out", file=sys.stderr)
            continue
        e = e_bot - (e_top or 0.0)
        values = [level_text(f, v) for f, v in zip(plan["factors"], c["values"])]
        rows.append([c["id"], c["point"], c["replicate"], *values, status, f"{top:.4f}", f"{e:.6g}", total])
        per_point.setdefault(c["point"], (values, []))[1].append(e)
        # (y, force, torque) in increasing y, as np.interp needs: y the depth or the tip height
        inside = sorted((h if absolute else top - h, f, q) for h, f, q in zip(hs, fs, ts) if h <= top)
        curves.setdefault(c["point"], []).append([list(v) for v in zip(*inside)])
    out = open(a.out, "w", newline="") if a.out else sys.stdout
    w = csv.writer(out, lineterminator="\n")
    band = f"to_{a.to_height:g}mm" if absolute else f"top_{a.depth_mm:g}mm"
    w.writerow(["case", "point", "replicate", *labels, "status", "bed_height_mm",
                f"band_energy_mJ_{band}", "flow_energy_mJ"])
    w.writerows(rows)
    w.writerow([])
    w.writerow(["point", *labels, "band_energy_mean_mJ", "band_energy_sd_mJ", "n"])
    for p in sorted(per_point):
        values, es = per_point[p]
        sd = statistics.stdev(es) if len(es) > 1 else 0.0
        w.writerow([p, *values, f"{statistics.mean(es):.6g}", f"{sd:.3g}", len(es)])
    if a.out:
        out.close()
    if a.plot:
        label = {p: ", ".join(f"{k}={v}" for k, v in zip(labels, vals)) for p, (vals, _) in per_point.items()}
        what = (f"energy from the bed top to {a.to_height:g} mm" if absolute
                else f"energy of the top {a.depth_mm:g} mm")
        plot(a.plot, f"{plan.get('study', d.name)}: force and torque against {'height' if absolute else 'depth'}, {what}",
             a.to_height if absolute else a.depth_mm, {p: (label[p], es) for p, (_, es) in per_point.items()},
             curves, absolute)


if __name__ == "__main__":
    main()
