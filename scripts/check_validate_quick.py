#!/usr/bin/python3
"""check_validate_quick.py: the direction check of `make validate-quick` (docs/validation.md).

    check_validate_quick.py STUDY_DIR [--response flow_energy_mJ] [--factors mu_s mu_r]

Reads STUDY_DIR/results.json (written by `rheodem study` / `rheodem analyze`) of a study over two
numeric factors at two levels each (examples/paper/quick/fig1-quick.toml: mu_s and mu_r),
prints the response's mean, SD (n - 1) and n per design point, and checks the paper's Figure 1
finding: the response (flow energy) rises with each factor. The check is on the main effects:
the mean over every complete case at a factor's high level minus the mean at its low level
(over both levels of the other factor) must be > 0. The simple effects (at each level of the
other factor) and each main effect's ratio to its standard error (from the replicate SD pooled
over the points) are printed for information.

Exit 0: PASS; 1: FAIL (an effect <= 0, or a case not complete, or a point without two complete
replicates); 2: unreadable input. Standard library only.
"""
import argparse
import json
import math
import os
import sys


def mean_sd(v):
    n = len(v)
    m = sum(v) / n if n else float("nan")
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1)) if n > 1 else 0.0
    return m, sd, n


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--response", default="flow_energy_mJ")
    ap.add_argument("--factors", nargs=2, default=["mu_s", "mu_r"])
    a = ap.parse_args()
    path = os.path.join(a.dir, "results.json")
    try:
        with open(path) as f:
            res = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write("check_validate_quick: cannot read %s (%s)\n" % (path, e))
        return 2
    fa, fb = a.factors
    for name in (fa, fb):
        if name not in res.get("factors", []):
            sys.stderr.write("check_validate_quick: %s: no factor '%s' (factors: %s)\n"
                             % (path, name, ", ".join(res.get("factors", []))))
            return 2
    ok = True
    rows = []
    for r in res["rows"]:
        y = r.get("responses", {}).get(a.response)
        if r["status"] != "complete" or y is None:
            print("case %s: status %s, no %s" % (r["case"], r["status"], a.response))
            ok = False
            continue
        rows.append((float(r["factors"][fa]), float(r["factors"][fb]), float(y)))
    if not rows:
        print("FAIL: no complete case")
        return 1
    la = sorted({x for x, _, _ in rows})
    lb = sorted({x for _, x, _ in rows})
    if len(la) != 2 or len(lb) != 2:
        sys.stderr.write("check_validate_quick: %s: needs two levels of %s and of %s, got %s and %s\n"
                         % (path, fa, fb, la, lb))
        return 2

    print("%s per design point (mean, SD over replicates, n):" % a.response)
    print("  %8s %8s %12s %10s %3s" % (fa, fb, "mean", "SD", "n"))
    for xa in la:
        for xb in lb:
            m, sd, n = mean_sd([y for p, q, y in rows if p == xa and q == xb])
            print("  %8g %8g %12.4f %10.4f %3d" % (xa, xb, m, sd, n))
            if n < 2:
                print("  ^ fewer than 2 complete replicates")
                ok = False

    # Replicate (within-point) variance, pooled over the points: the noise of a point mean.
    dof, ss = 0, 0.0
    for xa in la:
        for xb in lb:
            v = [y for p, q, y in rows if p == xa and q == xb]
            if len(v) > 1:
                m = sum(v) / len(v)
                ss += sum((y - m) ** 2 for y in v)
                dof += len(v) - 1
    pooled_sd = math.sqrt(ss / dof) if dof else float("nan")
    print("pooled replicate SD: %.4f (%d degrees of freedom)" % (pooled_sd, dof))

    def main_effect(index, levels):
        lo = [r[2] for r in rows if r[index] == levels[0]]
        hi = [r[2] for r in rows if r[index] == levels[1]]
        se = pooled_sd * math.sqrt(1.0 / len(lo) + 1.0 / len(hi)) if lo and hi else float("nan")
        return mean_sd(hi)[0] - mean_sd(lo)[0], se

    for name, idx, lev, other, olev in ((fa, 0, la, fb, lb), (fb, 1, lb, fa, la)):
        eff, se = main_effect(idx, lev)
        verdict = "rises" if eff > 0 else "does NOT rise"
        print("%s %s with %s: main effect %s %g -> %g = %+.4f (%.1f standard errors)"
              % (a.response, verdict, name, name, lev[0], lev[1], eff, eff / se if se > 0 else float("nan")))
        for ol in olev:
            sub = [r for r in rows if r[1 - idx] == ol]
            lo = mean_sd([r[2] for r in sub if r[idx] == lev[0]])[0]
            hi = mean_sd([r[2] for r in sub if r[idx] == lev[1]])[0]
            print("    (info) at %s = %g: %+.4f" % (other, ol, hi - lo))
        ok = ok and eff > 0
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
