#!/usr/bin/python3
"""report.py: figures of a rheodem run or study directory (PNG and SVG).

Called by `rheodem report DIR`; needs only Debian's python3-matplotlib and python3-numpy.

    report.py DIR --kind run|study -o OUT
    report.py DIR[:P,P][@LABEL] ... --kind combine -o OUT [--title T]

run:   F, T and dE/dH against blade height for each test traverse (FT4 style), and the
       flow energy per test number.
study: the test traverse of every case overlaid (coloured by design point), the response
       against each factor with replicate SD error bars, main-effect and interaction plots,
       a Pareto chart of the effects and a PCA biplot (tables from DIR/analysis/).
       A categorical factor (results.json "categorical") is plotted by level: points with
       error bars per level, a bar per level in the main effects.
combine: the paper-style figure (F and T against height, mean +- SD; flow energy bars) of
       chosen design points of several studies, e.g. the three studies of Figure 2.
"""
import argparse
import csv
import json
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:  # pragma: no cover
    sys.stderr.write("report.py: needs python3-matplotlib and python3-numpy (%s)\n" % e)
    sys.exit(2)


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, "%s.%s" % (name, ext)), dpi=120, bbox_inches="tight")
    plt.close(fig)
    print("  %s.png, %s.svg" % (name, name))


def read_csv(path):
    """Rows of a CSV file as dicts ('#' comment lines skipped); [] if the file is missing."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def traverse(run_dir, entry):
    rows = read_csv(os.path.join(run_dir, entry["file"]))
    cols = {k: np.array([float(r[k]) for r in rows]) for k in
            ("height_mm", "force_N", "torque_mNm", "energy_gradient_mJ_per_mm", "energy_mJ")}
    return cols


def test_traverses(summary):
    return [t for t in summary.get("traverses", []) if t.get("kind") == "test"]


def fnum(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return float("nan")


def level_order(rows, factor):
    """The level texts of a categorical factor in order of first appearance in results.json."""
    seen = []
    for r in rows:
        v = str(r["factors"][factor])
        if v not in seen:
            seen.append(v)
    return seen


def factor_axis(ax, factor, values, levels):
    """x positions of `values` on axis `ax`: the numbers themselves, or, for a categorical factor
    (levels not None), the level's index with the level texts as tick labels."""
    ax.set_xlabel(factor)
    ax.grid(alpha=0.3)
    if levels is None:
        return [fnum(v) for v in values]
    ax.set_xticks(range(len(levels)))
    ax.set_xticklabels(levels, rotation=30 if len(levels) > 4 else 0)
    ax.set_xlim(-0.6, len(levels) - 0.4)
    return [levels.index(v) if v in levels else float("nan") for v in values]


def report_run(d, out):
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    tests = test_traverses(s)
    if not tests:
        sys.stderr.write("report.py: %s has no test traverse to plot\n" % d)
        return 2
    fig, ax = plt.subplots(1, 3, figsize=(13, 4.2), sharey=True)
    for t in tests:
        c = traverse(d, t)
        lab = "test %d" % t["test_number"]
        ax[0].plot(c["force_N"], c["height_mm"], label=lab)
        ax[1].plot(c["torque_mNm"], c["height_mm"], label=lab)
        ax[2].plot(c["energy_gradient_mJ_per_mm"], c["height_mm"], label=lab)
    for a, xl in zip(ax, ("axial force F (N)", "torque T (mN m)", "energy gradient dE/dH (mJ/mm)")):
        a.set_xlabel(xl)
        a.grid(alpha=0.3)
    ax[0].set_ylabel("blade tip height (mm)")
    if len(tests) <= 12:
        ax[2].legend(fontsize=7)
    fig.suptitle("%s: %s" % (os.path.basename(os.path.normpath(d)), s.get("program", "")))
    save(fig, out, "run_curves")

    fig, ax = plt.subplots(figsize=(6, 4))
    n = [t["test_number"] for t in tests]
    e = [t["energy_mJ"] for t in tests]
    ax.plot(n, e, "o-")
    ax.set_xlabel("test number")
    ax.set_ylabel("flow energy (mJ)")
    ax.grid(alpha=0.3)
    save(fig, out, "energy_per_test")
    return 0


def point_label(r):
    return ", ".join("%s=%s" % (k, v if isinstance(v, str) else "%.3g" % v) for k, v in r["factors"].items())


def paper_figure(d, res, rows, points, colour, resp, out, fig_name="paper_figure"):
    """F(h) and T(h), mean +- SD band per design point, and the response per point (bars).
    A row may carry "_dir" (its study directory, instead of d) and "_label" (combine)."""
    curves = {p: [] for p in points}
    labels = {}
    for r in rows:
        cdir = os.path.join(r.get("_dir", d), "cases", r["case"])
        with open(os.path.join(cdir, "summary.json")) as f:
            tests = test_traverses(json.load(f))
        if tests:
            curves[r["point"]].append(traverse(cdir, tests[-1]))
        labels[r["point"]] = r.get("_label") or point_label(r)
    hs = [c["height_mm"] for cs in curves.values() for c in cs if len(c["height_mm"]) > 1]
    if not hs:
        return
    lo, hi = max(min(h.min() for h in hs), 0.0), min(h.max() for h in hs)
    grid = np.linspace(lo, hi, 80)
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.5), gridspec_kw={"width_ratios": [1, 1, 0.8]})
    for p in points:
        if not curves[p]:
            continue
        for k, (col, name) in enumerate((("force_N", "axial force F (N)"), ("torque_mNm", "torque T (mN m)"))):
            ys = []
            for c in curves[p]:
                order = np.argsort(c["height_mm"])
                ys.append(np.interp(grid, c["height_mm"][order], c[col][order]))
            ys = np.array(ys)
            mean, sd = ys.mean(axis=0), ys.std(axis=0, ddof=1) if len(ys) > 1 else np.zeros_like(grid)
            ax[k].plot(mean, grid, color=colour[p], label="%s (n=%d)" % (labels[p], len(ys)))
            ax[k].fill_betweenx(grid, mean - sd, mean + sd, color=colour[p], alpha=0.25, lw=0)
            ax[k].set_xlabel(name)
    ax[0].set_ylabel("blade tip height (mm)")
    ax[0].legend(fontsize=7)
    vals = {p: [r["responses"].get(resp) for r in rows if r["point"] == p and r["responses"].get(resp) is not None]
            for p in points}
    xs = np.arange(len(points))
    means = [np.mean(vals[p]) if vals[p] else np.nan for p in points]
    sds = [np.std(vals[p], ddof=1) if len(vals[p]) > 1 else 0.0 for p in points]
    ax[2].bar(xs, means, yerr=sds, capsize=4, color=[colour[p] for p in points])
    ax[2].set_xticks(xs)
    if len(points) <= 4:
        ax[2].set_xticklabels([labels[p].replace(", ", "\n") for p in points], fontsize=7)
    else:  # many points: one line each, slanted
        ax[2].set_xticklabels([labels[p] for p in points], fontsize=6, rotation=35, ha="right")
    ax[2].set_ylabel("%s (mean ± SD)" % resp)
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("%s: force and torque against blade height (mean ± SD over replicates)" % res.get("study", ""))
    save(fig, out, fig_name)


def report_study(d, out):
    with open(os.path.join(d, "results.json")) as f:
        res = json.load(f)
    factors, responses = res["factors"], res["responses"]
    rows = [r for r in res["rows"] if r["status"] == "complete"]
    # Categorical factors (string or boolean keys): plotted by level, bars / points per level.
    levels = {f: level_order(res["rows"], f) if f in res.get("categorical", []) else None for f in factors}
    if not rows or not responses:
        sys.stderr.write("report.py: %s has no complete case with responses yet\n" % d)
        return 2
    resp = "flow_energy_mJ" if "flow_energy_mJ" in responses else responses[0]
    an = os.path.join(d, "analysis")
    points = sorted({r["point"] for r in rows})
    cmap = plt.get_cmap("viridis")
    colour = {p: cmap(i / max(1, len(points) - 1)) for i, p in enumerate(points)}

    # 1. The last test traverse of every case, overlaid.
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for r in rows:
        cdir = os.path.join(d, "cases", r["case"])
        with open(os.path.join(cdir, "summary.json")) as f:
            tests = test_traverses(json.load(f))
        if not tests:
            continue
        c = traverse(cdir, tests[-1])
        lab = ", ".join("%s=%s" % (k, v if isinstance(v, str) else "%.3g" % v)
                        for k, v in r["factors"].items()) if r["replicate"] == 0 else None
        ax[0].plot(c["force_N"], c["height_mm"], color=colour[r["point"]], alpha=0.8, label=lab)
        ax[1].plot(c["energy_mJ"], c["height_mm"], color=colour[r["point"]], alpha=0.8)
    ax[0].set_xlabel("axial force F (N)")
    ax[1].set_xlabel("cumulative flow energy (mJ)")
    ax[0].set_ylabel("blade tip height (mm)")
    for a in ax:
        a.grid(alpha=0.3)
    if len(points) <= 12:
        ax[0].legend(fontsize=7)
    fig.suptitle("%s: test traverse of every case" % res.get("study", ""))
    save(fig, out, "study_curves")

    # 1b. Paper style (Figures 1-5 of the reference): F and T against blade height, mean +- SD
    # over the replicates of each design point on a common height grid, and the flow energy.
    if len(points) <= 12:
        paper_figure(d, res, rows, points, colour, resp, out)

    # 2. The response against each factor, mean +- SD over the replicates.
    ps = [r for r in read_csv(os.path.join(an, "point_stats.csv")) if r["response"] == resp]
    fig, ax = plt.subplots(1, len(factors), figsize=(4.2 * len(factors), 3.8), squeeze=False)
    for j, fa in enumerate(factors):
        x = factor_axis(ax[0][j], fa, [r[fa] for r in ps], levels[fa])
        ax[0][j].errorbar(x, [fnum(r["mean"]) for r in ps], yerr=[fnum(r["sd"]) for r in ps], fmt="o", capsize=3)
    ax[0][0].set_ylabel("%s (mean ± SD)" % resp)
    save(fig, out, "response_vs_factors")

    # 3. Main effects and two-factor interactions (factorial designs: level_means.csv).
    lm = [r for r in read_csv(os.path.join(an, "level_means.csv")) if r["response"] == resp]
    main = [r for r in lm if not r["factor_b"]]
    if main:
        fig, ax = plt.subplots(1, len(factors), figsize=(4 * len(factors), 3.6), squeeze=False, sharey=True)
        for j, fa in enumerate(factors):
            mine = [r for r in main if r["factor_a"] == fa]
            x = factor_axis(ax[0][j], fa, [r["level_a"] for r in mine], levels[fa])
            m = sorted(zip(x, (fnum(r["mean"]) for r in mine)))
            if m and levels[fa] is not None:  # a bar per level
                ax[0][j].bar([a for a, _ in m], [b for _, b in m], width=0.6, color="C0", alpha=0.8)
            elif m:
                ax[0][j].plot([a for a, _ in m], [b for _, b in m], "o-")
        ax[0][0].set_ylabel("mean %s" % resp)
        fig.suptitle("main effects")
        save(fig, out, "main_effects")
    pairs = sorted({(r["factor_a"], r["factor_b"]) for r in lm if r["factor_b"]})
    if pairs:
        fig, ax = plt.subplots(1, len(pairs), figsize=(4.2 * len(pairs), 3.6), squeeze=False)
        for j, (fa, fb) in enumerate(pairs):
            cell = [r for r in lm if r["factor_a"] == fa and r["factor_b"] == fb]
            x = factor_axis(ax[0][j], fa, [r["level_a"] for r in cell], levels[fa])
            lbs = levels[fb] if levels[fb] is not None else sorted({fnum(r["level_b"]) for r in cell})
            for lb in lbs:
                same = (lambda r: r["level_b"] == lb) if levels[fb] is not None else (lambda r: fnum(r["level_b"]) == lb)
                m = sorted((xa, fnum(r["mean"])) for xa, r in zip(x, cell) if same(r))
                name = lb if levels[fb] is not None else "%.3g" % lb
                ax[0][j].plot([a for a, _ in m], [b for _, b in m], "o-", label="%s = %s" % (fb, name))
            ax[0][j].legend(fontsize=7)
        ax[0][0].set_ylabel("mean %s" % resp)
        fig.suptitle("two-factor interactions")
        save(fig, out, "interactions")

    # 4. Pareto chart of the effects: pareto_effects for the main response, and
    #    pareto_effects_<response> for each other one (SE, CBD, bed height, ...).
    all_eff = read_csv(os.path.join(an, "effects.csv"))
    for r_name in [resp] + [x for x in responses if x != resp]:
        eff = [r for r in all_eff if r["response"] == r_name]
        if not eff:
            continue
        eff.sort(key=lambda r: -abs(fnum(r["effect"])))
        v = [fnum(r["effect"]) for r in eff]
        scale = max([abs(r["responses"].get(r_name) or 0.0) for r in rows] + [1e-300])
        if r_name != resp and not any(abs(x) > 1e-9 * scale for x in v):
            continue  # a response the factors do not move (e.g. the bed mass of a fill by count)
        fig, ax = plt.subplots(figsize=(6, 0.5 * len(eff) + 1.5))
        # With residual degrees of freedom (analyze's t test): error bars of 2 SE, and the bars
        # of effects not significant at 5 % drawn faded.
        se = [fnum(r.get("effect_se", "")) for r in eff]
        pv = [fnum(r.get("p", "")) for r in eff]
        tested = all(x == x for x in se)  # no NaN
        colors = ["C0" if x >= 0 else "C3" for x in v]
        alpha = [1.0 if not tested or p < 0.05 else 0.35 for p in pv]
        for i in range(len(eff)):
            ax.barh(i, abs(v[i]), color=colors[i], alpha=alpha[i],
                    xerr=2 * se[i] if tested else None, capsize=3 if tested else 0)
        ax.set_yticks(range(len(eff)))
        ax.set_yticklabels([r["term"] for r in eff])
        ax.invert_yaxis()
        ax.set_xlabel("|effect| on %s (low → high; blue +, red −)" % r_name)
        if tested:
            ax.set_title("error bars ± 2 SE (residual, dof %s); faded: p ≥ 0.05" % eff[0].get("dof", "?"),
                         fontsize=8)
        ax.grid(alpha=0.3, axis="x")
        save(fig, out, "pareto_effects" if r_name == resp else "pareto_effects_" + r_name)

    # 5. PCA biplot: scores of the cases and loadings of the variables on PC1-PC2.
    sc = read_csv(os.path.join(an, "pca_scores.csv"))
    ld = read_csv(os.path.join(an, "pca_loadings.csv"))
    var = read_csv(os.path.join(an, "pca_variance.csv"))
    if sc and ld and "PC2" in sc[0]:
        fig, ax = plt.subplots(figsize=(6, 5.5))
        x = np.array([fnum(r["PC1"]) for r in sc])
        y = np.array([fnum(r["PC2"]) for r in sc])
        ax.scatter(x, y, s=18, color="0.5")
        scale = 0.9 * max(np.abs(x).max(), np.abs(y).max(), 1e-12)
        for r in ld:
            lx, ly = fnum(r["PC1"]) * scale, fnum(r["PC2"]) * scale
            ax.annotate("", xy=(lx, ly), xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="C3"))
            ax.text(lx * 1.08, ly * 1.08, r["variable"], color="C3", fontsize=8)
        ex = [100 * fnum(r["explained"]) for r in var]
        ax.set_xlabel("PC1 (%.1f%%)" % ex[0])
        ax.set_ylabel("PC2 (%.1f%%)" % ex[1])
        ax.axhline(0, color="0.8", lw=0.8)
        ax.axvline(0, color="0.8", lw=0.8)
        # Square limits that hold the scores and the arrows: with a degenerate PC2 (e.g. two cases)
        # autoscaling would zoom onto scores that all lie on PC1 and put the arrows off the axes.
        lim = 1.25 * scale / 0.9
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_title("PCA biplot (standardised factors and responses)")
        save(fig, out, "pca_biplot")
    return 0


def combine(specs, out, title):
    """One paper-style figure of design points taken from several studies. Each spec is
    DIR[:P,P...][@LABEL]: the study directory, the design points to take (all if none) and
    text added to their labels (for a factor the study held fixed, e.g. k=1e5)."""
    rows, points = [], []
    for si, spec in enumerate(specs):
        extra = ""
        if "@" in spec:
            spec, extra = spec.split("@", 1)
        sel = None
        if ":" in spec:
            spec, pts = spec.rsplit(":", 1)
            sel = {int(p) for p in pts.split(",") if p}
        with open(os.path.join(spec, "results.json")) as f:
            res = json.load(f)
        for r in res["rows"]:
            if r["status"] != "complete" or (sel is not None and r["point"] not in sel):
                continue
            r2 = dict(r)
            r2["_dir"] = spec
            r2["point"] = (si, r["point"])
            label = point_label(r)
            r2["_label"] = "%s, %s" % (extra, label) if extra else label
            rows.append(r2)
            if r2["point"] not in points:
                points.append(r2["point"])
    if not rows:
        sys.stderr.write("report.py: no complete case in %s\n" % " ".join(specs))
        return 2
    cmap = plt.get_cmap("viridis")
    colour = {p: cmap(i / max(1, len(points) - 1)) for i, p in enumerate(points)}
    paper_figure(None, {"study": title}, rows, points, colour, "flow_energy_mJ", out)
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", nargs="+", help="run or study directory; combine: DIR[:P,P][@LABEL] ...")
    ap.add_argument("--kind", choices=("run", "study", "combine"), required=True)
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--title", default="combined studies", help="combine: the figure title")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    print("report: figures in %s" % a.out)
    if a.kind == "combine":
        return combine(a.dir, a.out, a.title)
    if len(a.dir) != 1:
        ap.error("--kind %s takes one directory" % a.kind)
    return report_run(a.dir[0], a.out) if a.kind == "run" else report_study(a.dir[0], a.out)


if __name__ == "__main__":
    sys.exit(main())
