#!/usr/bin/python3
"""compare-test.py: rheodem and LIGGGHTS 3.8 side by side on the whole FT4 downward test of
identical cases (docs/validation-liggghts.md; issue 21).

For every corner (mu_s, mu_r, k) and bed (fill seed) rheodem fills and settles the bed once
(bed_settled.csv). For every blade mesh, both codes then run the case's first downward test from
that very bed: rheodem with `run --from-bed`, LIGGGHTS 3.8 with bench/liggghts/in.ft4-test on the
inputs `rheodem export-liggghts` writes (the same bed, the same blade STL at the same start pose,
the same materials, dt, walls and helix). Both codes' blade loads are turned into the FT4 energy
E = sum (T / (R tan|alpha|) + F) dh by the same function here, split into its force and torque
terms, and binned per millimetre of tip height.

Run from the repository root after a release build:
    bench/liggghts/compare-test.py --out out/liggghts-compare              # 6 corners x 3 beds x 2 blades
    bench/liggghts/compare-test.py --modes default,liggghts ...           # also rheodem's LIGGGHTS mode
    bench/liggghts/compare-test.py --corners mu0.05-mr0.05-k1e5 --beds 1 --blades coarse \\
        --set particles.fill.count=600 --out out/lc-quick                   # a quick check
Results (OUT/): results.csv (a row per blade, corner, bed and code), summary.md (replicate means
and SDs per code, the ratio rheodem / LIGGGHTS - 1 of the energy and of its two terms, wall times),
profiles/<blade>_<corner>.csv (F and T per 1-mm bin, mean over the beds, per code). Every step is
skipped when its output exists, so an interrupted comparison continues where it stopped.
Installs the Debian package liggghts when missing (this script only; never a dependency).
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

CORNERS = {  # name -> (mu_s, mu_r, k [J/m^3]) between particles: Figure 1's four, Figure 2's k = 10
    "mu0.05-mr0.05-k1e5": (0.05, 0.05, 1e5),
    "mu0.05-mr0.45-k1e5": (0.05, 0.45, 1e5),
    "mu0.05-mr0.05-k10": (0.05, 0.05, 10.0),
    "mu0.5-mr0.05-k1e5": (0.5, 0.05, 1e5),
    "mu0.5-mr0.45-k1e5": (0.5, 0.45, 1e5),
    "mu0.5-mr0.45-k10": (0.5, 0.45, 10.0),
}
# Blade meshes of the same shape (the generated 23.5 mm blade) at three resolutions, made with
# `rheodem blade`; "builtin" is the case's own generated blade (7,000 triangles).
# rheodem's contact semantics to compare (docs/config.md [contact] mesh_semantics): each mode's
# test runs go to rheodem-NAME/ (the default's to rheodem/) and are labelled so in the results.
MODES = {
    "default": [],
    "liggghts": ["contact.mesh_semantics=liggghts", "neighbor.mesh_contacts_per_particle=16"],
}
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blade_meshes import BLADES, blade_stl  # noqa: E402  (the three resolutions, one place)


def sh(cmd, log=None, env=None, cwd=None):
    """Runs cmd (a list); returns the exit code; output to `log` (a path) or inherited."""
    if log:
        with open(log, "w") as f:
            return subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, env=env, cwd=cwd)
    return subprocess.call(cmd, env=env, cwd=cwd)


def corner_sets(name):
    mu, mr, k = CORNERS[name]
    p = "pairs.particle-particle."
    return [f"{p}friction={mu}", f"{p}rolling_friction={mr}", f"{p}cohesion_energy_density={k}"]


def fill_case(case_text):
    """The case with its [program] replaced by fill + settle (the same bed, no test)."""
    out, skip = [], False
    for line in case_text.splitlines():
        header = re.match(r"\s*\[\[?([^\]]+)\]\]?", line)
        if header:
            skip = header.group(1).strip() == "program" or header.group(1).strip().startswith("program.")
        if not skip:
            out.append(line)
    out += ["", "[program]", 'preset = "custom"', "[[program.step]]", 'kind = "fill"',
            "[[program.step]]", 'kind = "settle"', ""]
    return "\n".join(out)


# ---- the FT4 energy from each code's blade loads (one function for both) -----------------------

def energy_terms(rows, tip_radius_m, tan_alpha):
    """rows: (dh_m, F_N, T_Nm) per interval (F, T resisting, means over the interval).
    Returns (E, E_force, E_torque) in mJ."""
    ef = sum(dh * f for dh, f, _ in rows)
    et = sum(dh * t / (tip_radius_m * tan_alpha) for dh, _, t in rows)
    return 1e3 * (ef + et), 1e3 * ef, 1e3 * et


def rheodem_rows(traverse_csv, start_height_mm):
    """(dh_m, F, T, mid_height_mm, blade contacts) per row of traverse_NN.csv (rows average their
    travel; contacts: particle-triangle contacts after de-duplication at the row's last step)."""
    rows, prev = [], start_height_mm
    with open(traverse_csv) as f:
        lines = [l for l in f if not l.startswith("#")]  # RFC 4180 (old runs: '#' lines)
    for r in csv.DictReader(lines):
        h = float(r["height_mm"])
        rows.append(((prev - h) * 1e-3, float(r["force_N"]), 1e-3 * float(r["torque_mNm"]), 0.5 * (prev + h),
                     float(r["contacts"])))
        prev = h
    return rows


def liggghts_rows(loads_txt, test):
    """(dh_m, F, T, mid_height_mm, particles touching the blade) per row of blade_loads.txt
    (fix ave/time means over out_every steps of the loads of the particles on the blade)."""
    dt, n_every = test["dt_s"], test["output_every"]
    v_ax = 1e-3 * test["axial_speed_mm_per_s"]
    h0 = test["start_height_mm"]
    sense = 1.0 if test["omega_rad_per_s"] >= 0 else -1.0
    rows = []
    with open(loads_txt) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            step, fz, tz = v[0], v[3], v[6]
            h_end = h0 - 1e3 * v_ax * step * dt
            dh = v_ax * n_every * dt
            # Resisting loads: the bed pushes a descending blade up (+z); the torque of the
            # particles on the blade opposes its rotation (-sense).
            rows.append((dh, fz, -sense * tz, h_end + 0.5e3 * dh, v[7] if len(v) > 7 else float("nan")))
    return rows


def liggghts_loop_time(log):
    with open(log) as f:
        for line in f:
            m = re.match(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", line)
            if m:
                return float(m.group(1))
    return float("nan")


def bins(rows, width_mm=1.0):
    """1-mm bins of tip height: {bin_low_mm: (mean F, mean T [N m])}, weighted by travel."""
    acc = {}
    for dh, f, t, hm, _ in rows:
        b = math.floor(hm / width_mm) * width_mm
        a = acc.setdefault(b, [0.0, 0.0, 0.0])
        a[0] += dh
        a[1] += dh * f
        a[2] += dh * t
    return {b: (a[1] / a[0], a[2] / a[0]) for b, a in acc.items() if a[0] > 0}


def mean_contacts(rows):
    """Travel-weighted mean of the blade contact count over the rows where it is non-zero."""
    touching = [(r[0], r[4]) for r in rows if r[4] > 0]
    dh = sum(d for d, _ in touching)
    return sum(d * n for d, n in touching) / dh if dh > 0 else 0.0


def mean_sd(xs):
    xs = [x for x in xs if not math.isnan(x)]
    if not xs:
        return float("nan"), float("nan")
    return statistics.mean(xs), (statistics.stdev(xs) if len(xs) > 1 else 0.0)


# ---- the runs ----------------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="bench/liggghts/ft4-test.toml")
    ap.add_argument("--out", default="out/liggghts-compare")
    ap.add_argument("--corners", default=",".join(CORNERS), help="comma list of: " + ", ".join(CORNERS))
    ap.add_argument("--beds", type=int, default=3, help="beds (fill seeds 1..N) per corner")
    ap.add_argument("--blades", default="coarse,builtin",
                    help="comma list of: " + ", ".join(BLADES) + ", builtin, or NAME=FILE.stl (in mm)")
    ap.add_argument("--set", action="append", default=[], help="extra case override for both codes")
    ap.add_argument("--rheodem-set", action="append", default=[],
                    help="override for rheodem's test runs only, every mode (a semantic switch under study)")
    ap.add_argument("--modes", default="default",
                    help="comma list of rheodem modes, each run from the same beds against the same LIGGGHTS "
                         "runs: " + ", ".join(MODES) + ", or NAME=key=value;key=value (a mode of your own)")
    ap.add_argument("--threads", type=int, default=1, help="rheodem threads (LIGGGHTS: 1 rank)")
    ap.add_argument("--every", type=int, default=100, help="steps per LIGGGHTS load row")
    ap.add_argument("--codes", default="rheodem,liggghts")
    ap.add_argument("--rheodem", default="build/release/rheodem")
    args = ap.parse_args()

    exe = os.path.abspath(args.rheodem)
    case = os.path.abspath(args.case)
    deck = os.path.abspath(os.path.join(os.path.dirname(__file__), "in.ft4-test"))
    out = os.path.abspath(args.out)
    codes = args.codes.split(",")
    modes = {}
    for m in args.modes.split(","):
        if "=" in m:
            name, sets_text = m.split("=", 1)
            modes[name] = [x for x in sets_text.split(";") if x]
        elif m in MODES:
            modes[m] = MODES[m]
        else:
            sys.exit(f"error: --modes: unknown mode '{m}' (known: {', '.join(MODES)}, or NAME=key=value;...)")
    corners = args.corners.split(",")
    for c in corners:
        if c not in CORNERS:
            sys.exit(f"error: --corners: unknown corner '{c}' (known: {', '.join(CORNERS)})")
    if "liggghts" in codes and not shutil.which("liggghts"):
        print("installing the Debian package liggghts (comparison only)", file=sys.stderr)
        subprocess.check_call(["apt-get", "install", "-y", "-qq", "liggghts"])
    os.makedirs(out, exist_ok=True)

    # Blade meshes.
    blades = {}
    for b in args.blades.split(","):
        if "=" in b:
            name, path = b.split("=", 1)
            blades[name] = ["blade.preset=stl", f"blade.stl={os.path.abspath(path)}", "blade.scale=0.001"]
        elif b == "builtin":
            blades[b] = []
        elif b in BLADES:
            stl = blade_stl(exe, out, b)
            blades[b] = ["blade.preset=stl", f"blade.stl={stl}", "blade.scale=0.001"]
        else:
            sys.exit(f"error: --blades: unknown blade '{b}' (coarse, medium, fine, builtin or NAME=FILE.stl)")

    with open(case) as f:
        fill_text = fill_case(f.read())
    fill_path = os.path.join(out, "fill-case.toml")
    with open(fill_path, "w") as f:
        f.write(fill_text)

    rows_out = []
    for corner in corners:
        for seed in range(1, args.beds + 1):
            sets = [f"run.seed={seed}"] + corner_sets(corner) + args.set
            bed_dir = os.path.join(out, "beds", corner, f"s{seed}")
            bed = os.path.join(bed_dir, "bed_settled.csv")
            if not os.path.exists(bed):
                shutil.rmtree(bed_dir, ignore_errors=True)
                os.makedirs(os.path.dirname(bed_dir), exist_ok=True)
                cmd = [exe, "run", fill_path, "-o", bed_dir, "-q", "--threads", str(args.threads)]
                for s in sets:
                    cmd += ["--set", s]
                print(f"[{corner} s{seed}] fill and settle", flush=True)
                if sh(cmd, log=bed_dir + ".log") != 0:
                    sys.exit(f"error: the fill of {bed_dir} failed (see {bed_dir}.log)")
            for blade, bsets in blades.items():
                run_dir = os.path.join(out, blade, corner, f"s{seed}")
                os.makedirs(run_dir, exist_ok=True)
                csets = sets + bsets
                # LIGGGHTS inputs (also give rheodem's test geometry: heights, speeds).
                ldir = os.path.join(run_dir, "liggghts")
                if not os.path.exists(os.path.join(ldir, "test.json")):
                    cmd = [exe, "export-liggghts", case, "--from-bed", bed, "-o", ldir, "--every", str(args.every)]
                    for s in csets:
                        cmd += ["--set", s]
                    if sh(cmd, log=os.path.join(run_dir, "export.log")) != 0:
                        sys.exit(f"error: export-liggghts failed (see {run_dir}/export.log)")
                with open(os.path.join(ldir, "test.json")) as f:
                    test = json.load(f)
                R, tan_a = 1e-3 * test["tip_radius_mm"], test["tan_alpha"]
                for mode, msets in (modes.items() if "rheodem" in codes else []):
                    label = "rheodem" if mode == "default" else f"rheodem-{mode}"
                    rdir = os.path.join(run_dir, label)
                    if not os.path.exists(os.path.join(rdir, "summary.json")):
                        shutil.rmtree(rdir, ignore_errors=True)
                        cmd = [exe, "run", case, "--from-bed", bed, "-o", rdir, "-q", "--threads", str(args.threads)]
                        for s in csets + args.rheodem_set + msets:
                            cmd += ["--set", s]
                        print(f"[{blade} {corner} s{seed}] {label}", flush=True)
                        if sh(cmd, log=rdir + ".log") != 0:
                            print(f"  rheodem failed (see {rdir}.log)", file=sys.stderr)
                            continue
                    with open(os.path.join(rdir, "summary.json")) as f:
                        summ = json.load(f)
                    tr = [t for t in summ["traverses"] if t["kind"] == "test"][0]
                    rows = rheodem_rows(os.path.join(rdir, tr["file"]), tr["start_height_mm"])
                    e, ef, et = energy_terms([(r[0], r[1], r[2]) for r in rows], R, tan_a)
                    rows_out.append(dict(blade=blade, corner=corner, bed=seed, code=label, energy_mJ=e,
                                         force_term_mJ=ef, torque_term_mJ=et, reported_energy_mJ=tr["energy_mJ"],
                                         wall_s=summ["wall_time_s"], blade_contacts=mean_contacts(rows), start_height_mm=tr["start_height_mm"],
                                         stop_height_mm=tr["stop_height_mm"], bins=bins(rows)))
                if "liggghts" in codes:
                    loads = os.path.join(ldir, "blade_loads.txt")
                    log = os.path.join(ldir, "log.lammps")
                    if not (os.path.exists(log) and liggghts_loop_time(log) == liggghts_loop_time(log)):
                        print(f"[{blade} {corner} s{seed}] LIGGGHTS", flush=True)
                        env = dict(os.environ, OMP_NUM_THREADS="1")
                        code = sh(["liggghts", "-var", "dir", ldir, "-in", deck, "-log", log, "-echo", "none"],
                                  log=os.path.join(ldir, "screen.txt"), env=env, cwd=ldir)
                        if code != 0:
                            print(f"  LIGGGHTS failed (see {ldir}/screen.txt)", file=sys.stderr)
                            continue
                    rows = liggghts_rows(loads, test)
                    e, ef, et = energy_terms([(r[0], r[1], r[2]) for r in rows], R, tan_a)
                    rows_out.append(dict(blade=blade, corner=corner, bed=seed, code="liggghts", energy_mJ=e,
                                         force_term_mJ=ef, torque_term_mJ=et, reported_energy_mJ=float("nan"),
                                         wall_s=liggghts_loop_time(log), blade_contacts=mean_contacts(rows), start_height_mm=test["start_height_mm"],
                                         stop_height_mm=test["stop_height_mm"], bins=bins(rows)))
    write_results(out, rows_out)


def write_results(out, rows):
    keys = ["blade", "corner", "bed", "code", "energy_mJ", "force_term_mJ", "torque_term_mJ",
            "reported_energy_mJ", "wall_s", "blade_contacts", "start_height_mm", "stop_height_mm"]
    with open(os.path.join(out, "results.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for r in rows:
            w.writerow([r[k] for k in keys])
    groups = {}
    for r in rows:
        groups.setdefault((r["blade"], r["corner"]), {}).setdefault(r["code"], []).append(r)
    os.makedirs(os.path.join(out, "profiles"), exist_ok=True)
    lines = ["| blade | corner | rheodem mode | beds | rheodem E (mJ) | LIGGGHTS E (mJ) | E | F term | T term | "
             "blade contacts (rheodem / LIGGGHTS) | rheodem wall (s) | LIGGGHTS loop (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    fmt = lambda m, s: f"{m:.2f} ± {s:.2f}"
    for (blade, corner), by in groups.items():
        stat = {c: {k: mean_sd([r[k] for r in rs]) for k in ("energy_mJ", "force_term_mJ", "torque_term_mJ", "wall_s", "blade_contacts")}
                for c, rs in by.items()}
        lg = stat.get("liggghts")
        rcodes = sorted(c for c in by if c != "liggghts") or ["rheodem"]
        for rc in rcodes:
            rd = stat.get(rc)
            rel = lambda k: (f"{100 * (rd[k][0] / lg[k][0] - 1):+.1f} %" if rd and lg and lg[k][0] else "–")
            n = max(len(rs) for rs in by.values())
            e = lambda st, k: fmt(*st[k]) if st else "–"
            wall = lambda st: f"{st['wall_s'][0]:.0f}" if st else "–"
            nc = lambda st: f"{st['blade_contacts'][0]:.1f}" if st else "–"
            mode = "default" if rc == "rheodem" else rc[len("rheodem-"):]
            lines.append(f"| {blade} | {corner} | {mode} | {n} | {e(rd, 'energy_mJ')} | {e(lg, 'energy_mJ')} | "
                         f"{rel('energy_mJ')} | {rel('force_term_mJ')} | {rel('torque_term_mJ')} | "
                         f"{nc(rd)} / {nc(lg)} | {wall(rd)} | {wall(lg)} |")
        # Profiles: mean over the beds of each 1-mm bin, per code.
        with open(os.path.join(out, "profiles", f"{blade}_{corner}.csv"), "w", newline="") as f:
            w = csv.writer(f)
            cs = sorted(c for c in by if c != "liggghts") + ["liggghts"]
            w.writerow(["height_mm"] + [f"{c.replace('-', '_')}_{q}" for c in cs for q in ("force_N", "torque_mNm")])
            allbins = sorted({b for rs in by.values() for r in rs for b in r["bins"]}, reverse=True)
            for b in allbins:
                row = [f"{b:.1f}"]
                for c in cs:
                    vals = [r["bins"][b] for r in by.get(c, []) if b in r["bins"]]
                    row += ([f"{statistics.mean(v[0] for v in vals):.6g}", f"{1e3 * statistics.mean(v[1] for v in vals):.6g}"]
                            if vals else ["", ""])
                w.writerow(row)
    text = ("# rheodem and LIGGGHTS 3.8 on identical FT4 tests\n\nMean ± SD over the beds; E, F term, T term: "
            "rheodem / LIGGGHTS - 1. Energies from each code's blade loads by the same integral "
            "(bench/liggghts/compare-test.py).\n\n" + "\n".join(lines) + "\n")
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
