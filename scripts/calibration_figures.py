#!/usr/bin/python3
"""Figures of a calibration directory (docs/calibration.md "Figures").

    /usr/bin/python3 scripts/calibration_figures.py DIR [-o OUT]

OUT (default DIR/figures) gets, as PNG and SVG:
  posterior_pairs  the diagonal: a histogram of each parameter's posterior samples with the 5/50/95 %
                   quantiles (dashed) and the MAP (red); below it the pairwise scatter of the samples
                   (every 4th), the MAP marked; log axes for log-scale parameters
  targets          each target: the measured value +- sd (black), the surrogate's posterior band
                   5-95 % (blue bar), the prediction at the MAP (blue dot) and the verification run's
                   mean +- sd (orange), in units of the target's sd about the measured value
Exit 2 with a message for a directory that is not a finished calibration.
"""

import argparse
import json
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    import pandas as pd
except ImportError as e:  # pragma: no cover
    print(f"error: calibration_figures.py needs numpy, pandas and matplotlib (Debian python3-matplotlib, "
          f"python3-pandas): {e}", file=sys.stderr)
    sys.exit(2)


def fail(msg):
    print(f"error: {msg}", file=sys.stderr)
    sys.exit(2)


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110, bbox_inches="tight")
    plt.close(fig)


def pairs(cal, post, out):
    params = cal["parameters"]
    d = len(params)
    fig, axes = plt.subplots(d, d, figsize=(2.6 * d + 0.6, 2.6 * d + 0.6), squeeze=False)
    thin = post.iloc[::4]
    for i, pi in enumerate(params):
        for j, pj in enumerate(params):
            ax = axes[i][j]
            if j > i:
                ax.axis("off")
                continue
            if i == j:
                x = post[pi["label"]]
                bins = np.geomspace(pi["low"], pi["high"], 41) if pi["scale"] == "log" else np.linspace(pi["low"], pi["high"], 41)
                ax.hist(x, bins=bins, color="tab:blue", alpha=0.7)
                for q in ("q05", "q50", "q95"):
                    ax.axvline(pi[q], color="k", ls="--", lw=0.8)
                ax.axvline(pi["map"], color="tab:red", lw=1.2)
                if pi["scale"] == "log":
                    ax.set_xscale("log")
                ax.set_xlim(pi["low"], pi["high"])
                ax.set_yticks([])
            else:
                ax.scatter(thin[pj["label"]], thin[pi["label"]], s=2, alpha=0.3, color="tab:blue")
                ax.plot([pj["map"]], [pi["map"]], "o", color="tab:red", ms=5)
                if pj["scale"] == "log":
                    ax.set_xscale("log")
                if pi["scale"] == "log":
                    ax.set_yscale("log")
                ax.set_xlim(pj["low"], pj["high"])
                ax.set_ylim(pi["low"], pi["high"])
                ax.set_ylabel(pi["label"] if j == 0 else "")
            if i == d - 1:
                ax.set_xlabel(pj["label"])
    fig.suptitle(f"posterior of '{cal['calibration']}' ({cal['simulations']} simulations, {cal['stop_reason']})")
    save(fig, out, "posterior_pairs")


def targets(cal, out):
    ts = cal["targets"]
    fig, ax = plt.subplots(figsize=(max(4, 1.6 * len(ts) + 2), 3.6))
    for k, t in enumerate(ts):
        sd = t["sd"]
        z = lambda v: (v - t["value"]) / sd
        ax.errorbar([k - 0.15], [0], yerr=[1], fmt="s", color="k", capsize=4, label="measured ± sd" if k == 0 else None)
        ax.plot([k, k], [z(t["posterior_band_05"]), z(t["posterior_band_95"])], color="tab:blue", lw=6, alpha=0.5,
                label="surrogate, posterior 5–95 %" if k == 0 else None)
        ax.plot([k], [z(t["predicted_at_map"])], "o", color="tab:blue", label="surrogate at MAP" if k == 0 else None)
        if t.get("simulated_mean") is not None:
            ax.errorbar([k + 0.15], [z(t["simulated_mean"])], yerr=[t.get("simulated_sd", 0) / sd], fmt="D",
                        color="tab:orange", capsize=4, label="simulated at MAP" if k == 0 else None)
    ax.set_xticks(range(len(ts)))
    ax.set_xticklabels([f"{t['response']}\n{t['value']:.4g} ± {t['sd']:.2g}" for t in ts])
    ax.axhline(0, color="0.7", lw=0.8)
    ax.set_ylabel("(value − measured) / measured sd")
    ax.legend(fontsize=8, loc="best")
    ax.set_title("targets against the calibrated predictions")
    save(fig, out, "targets")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("-o", "--out")
    a = ap.parse_args()
    path = os.path.join(a.dir, "calibration.json")
    if not os.path.isfile(path):
        fail(f"{a.dir}: no calibration.json: not a finished calibration directory")
    with open(path) as f:
        cal = json.load(f)
    post = pd.read_csv(os.path.join(a.dir, "posterior.csv"))
    out = a.out or os.path.join(a.dir, "figures")
    os.makedirs(out, exist_ok=True)
    pairs(cal, post, out)
    targets(cal, out)
    print(f"figures in {out}")


if __name__ == "__main__":
    main()
