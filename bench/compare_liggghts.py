#!/usr/bin/python3
"""compare_liggghts.py: rheodem (1 and 2 threads) and LIGGGHTS 3.8 (1 rank) on the whole FT4
downward test of one identical case, one run after the other, repeated (docs/performance.md,
issue 24).

For every blade (a coarse STL made with `rheodem blade`, and the case's built-in blade) the three
runs start from the same settled bed (`rheodem bench`'s cache), with the same blade triangles at
the same start pose, the same materials, dt, analytic walls and helix: `rheodem bench --blade STL`
times the whole test in three thirds and writes the LIGGGHTS inputs (`--liggghts`), which
bench/liggghts/in.ft4-whole runs in the same three thirds. Repeats alternate the order of the
codes (1t, 2t, LIGGGHTS; then LIGGGHTS, 2t, 1t; ...), so a change of the machine's load falls on
all of them. Prints, per blade and repeat, the wall times (rheodem: its timed part; LIGGGHTS:
the sum of its three "Loop time"s), particle-steps/s, the ratios rheodem-1t / LIGGGHTS and
rheodem-2t / rheodem-1t (speed ratios), their range over the repeats, the per-third times of
both codes and rheodem's stage times per third; writes OUT/results.json and OUT/summary.md.

    bench/compare_liggghts.py                                 # full bed, coarse + built-in blade, 1 repeat
    bench/compare_liggghts.py --repeat 3 --blades coarse
    bench/compare_liggghts.py --set particles.fill.count=300 --out out/cmp-quick   # a quick check
    bench/compare_liggghts.py --window 10000                  # the old 10,000-step window instead

Run from the repository root after a release build. The load average before and after each run
is recorded: the machine's other work changes every wall time. Installs the Debian package
liggghts when missing (this script only; never a dependency of rheodem).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "liggghts"))
from blade_meshes import BLADES, blade_stl  # noqa: E402  (the blade resolutions of the force harness)
STAGES = ["neighbor", "pair_forces", "wall_forces", "mesh_forces", "gather", "integrate", "kinematics", "checks",
          "step_total"]


def run(cmd, log, env=None, cwd=None):
    """Runs cmd with stdout+stderr to `log`; returns (exit code, peak RSS of the child in bytes,
    its CPU time in s: user + system, the whole process, setup included)."""
    with open(log, "w") as f:
        p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=env, cwd=cwd)
        _, status, ru = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, 1024 * ru.ru_maxrss, ru.ru_utime + ru.ru_stime


def loadavg():
    return os.getloadavg()[0]


def liggghts_loops(log):
    """[(T, procs, steps, atoms)] of every "Loop time of" line of a LIGGGHTS log."""
    out = []
    with open(log) as f:
        for line in f:
            m = re.match(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", line)
            if m:
                out.append((float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))))
    return out


def rng(xs):
    xs = [x for x in xs if x == x]
    return (min(xs), max(xs)) if xs else (float("nan"), float("nan"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="bench/ft4-bench.toml")
    ap.add_argument("--out", default="out/compare-liggghts")
    ap.add_argument("--cache", default="out/bench", help="rheodem bench's cache of prepared beds")
    ap.add_argument("--blades", default="coarse,builtin",
                    help="comma list of: coarse (1,528 triangles), builtin (the case's blade), NAME=FILE.stl (mm)")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--set", action="append", default=[],
                    help="case override for the whole case, bed included (rheodem bench --case-set)")
    ap.add_argument("--window", type=int, default=0, help="time the window of this many steps instead")
    ap.add_argument("--codes", default="r1,r2,liggghts", help="comma list of: r1, r2 (rheodem threads), liggghts")
    ap.add_argument("--rheodem", default="build/release/rheodem")
    args = ap.parse_args()
    if args.repeat < 1:
        sys.exit("error: --repeat must be at least 1")
    codes = args.codes.split(",")
    for c in codes:
        if c not in ("r1", "r2", "liggghts"):
            sys.exit(f"error: --codes: unknown code '{c}' (r1, r2, liggghts)")
    exe = os.path.abspath(args.rheodem)
    here = os.path.dirname(os.path.abspath(__file__))
    deck = os.path.join(here, "liggghts", "in.ft4-bench" if args.window else "in.ft4-whole")
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    if "liggghts" in codes and not shutil.which("liggghts"):
        print("installing the Debian package liggghts (comparison only)", file=sys.stderr)
        subprocess.check_call(["apt-get", "install", "-y", "-qq", "liggghts"])

    blades = {}
    for b in args.blades.split(","):
        if "=" in b:
            name, path = b.split("=", 1)
            blades[name] = os.path.abspath(path)
        elif b == "builtin":
            blades[b] = ""
        elif b in BLADES:
            blades[b] = blade_stl(exe, out, b, quiet=True)
        else:
            sys.exit(f"error: --blades: unknown blade '{b}' (coarse, medium, fine, builtin or NAME=FILE.stl)")

    results = {"case": args.case, "set": args.set, "window_steps": args.window, "blades": {}}
    for blade, stl in blades.items():
        bdir = os.path.join(out, blade)
        ldir = os.path.join(bdir, "liggghts")
        os.makedirs(ldir, exist_ok=True)
        common = [exe, "bench", "--case", args.case, "--cache", os.path.abspath(args.cache), "-q"]
        for s in args.set:
            common += ["--case-set", s]
        if stl:
            common += ["--blade", stl]
        if args.window:
            common += ["--window", "--steps", str(args.window)]
        reps = []
        for k in range(1, args.repeat + 1):
            order = codes if k % 2 == 1 else list(reversed(codes))
            if k == 1 and "liggghts" in order:  # rheodem writes LIGGGHTS's inputs first
                order = [c for c in order if c != "liggghts"] + ["liggghts"]
                if not any(c in order for c in ("r1", "r2")):
                    order = ["r1"] + order
            rep = {}
            for code in order:
                la0 = loadavg()
                if code in ("r1", "r2"):
                    threads = 1 if code == "r1" else 2
                    js = os.path.join(bdir, f"{code}_rep{k}.json")
                    cmd = common + ["--threads", str(threads), "--json", js]
                    if k == 1 and code == order[0]:
                        cmd += ["--liggghts", ldir]
                    print(f"[{blade} repeat {k}] rheodem {threads} thread(s)", flush=True)
                    rc, rss, cpu = run(cmd, os.path.join(bdir, f"{code}_rep{k}.log"))
                    if rc != 0:
                        sys.exit(f"error: rheodem bench exited {rc} (see {bdir}/{code}_rep{k}.log)")
                    with open(js) as f:
                        j = json.load(f)
                    rep[code] = {"wall_s": j["wall_s"], "particle_steps_per_s": j["particle_steps_per_s"],
                                 "cpu_s": j["cpu_s"], "children_cpu_s": cpu,
                                 "particles": j["particles"], "steps": j["steps"], "triangles": j["triangles"],
                                 "checksum": j["checksum"], "peak_rss_bytes": rss,
                                 "thirds_wall_s": [t["wall_s"] for t in j.get("thirds", [])],
                                 "thirds_stages_s": [t["stages_s"] for t in j.get("thirds", [])],
                                 "stages_s": j["timed"]["stages_s"], "neighbour_builds": j["timed"]["neighbour_builds"]}
                else:
                    log = os.path.join(ldir, f"log_rep{k}.lammps")
                    print(f"[{blade} repeat {k}] LIGGGHTS 1 rank", flush=True)
                    env = dict(os.environ, OMP_NUM_THREADS="1")
                    rc, rss, cpu = run(["liggghts", "-var", "dir", ldir, "-in", deck, "-log", log, "-echo", "none"],
                                  os.path.join(ldir, f"screen_rep{k}.txt"), env=env, cwd=ldir)
                    loops = liggghts_loops(log) if os.path.exists(log) else []
                    if rc != 0 or not loops:
                        sys.exit(f"error: LIGGGHTS exited {rc} (see {ldir}/screen_rep{k}.txt)")
                    wall = sum(t for t, _, _, _ in loops)
                    steps = sum(n for _, _, n, _ in loops)
                    rep[code] = {"wall_s": wall, "particle_steps_per_s": sum(n * a for _, _, n, a in loops) / wall,
                                 "particles": loops[-1][3], "steps": steps, "peak_rss_bytes": rss,
                                 "children_cpu_s": cpu,
                                 "thirds_wall_s": [t for t, _, _, _ in loops] if len(loops) == 3 else []}
                rep[code]["load_before"], rep[code]["load_after"] = la0, loadavg()
            if "r1" in rep and "liggghts" in rep:
                rep["r1_over_liggghts"] = rep["liggghts"]["wall_s"] / rep["r1"]["wall_s"]
            if "r1" in rep and "r2" in rep:
                rep["r2_over_r1"] = rep["r1"]["wall_s"] / rep["r2"]["wall_s"]
                rep["same_bits"] = rep["r1"]["checksum"] == rep["r2"]["checksum"]
            reps.append(rep)
        results["blades"][blade] = reps
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump(results, f, indent=2)
    text = summary(results)
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(text)
    print(text)


def summary(res):
    what = f"window of {res['window_steps']} steps" if res["window_steps"] else "whole downward test"
    lines = [f"# rheodem and LIGGGHTS 3.8: {what}, {res['case']} {' '.join(res['set'])}", "",
             "Speed ratios from wall times of the same repeat: rheodem-1t / LIGGGHTS = T_LIGGGHTS / T_1t, "
             "2t / 1t = T_1t / T_2t. Load: 1-minute load average before each run. Process CPU: user + "
             "system time of the whole process (setup and, for the first rheodem run, the preparation "
             "included).", ""]
    name = {"r1": "rheodem 1 thread", "r2": "rheodem 2 threads", "liggghts": "LIGGGHTS 1 rank"}
    for blade, reps in res["blades"].items():
        tri = next((r[c]["triangles"] for r in reps for c in ("r1", "r2") if c in r), "?")
        first = reps[0]
        code0 = next(iter(c for c in ("r1", "r2", "liggghts") if c in first))
        lines += [f"## blade {blade} ({tri} triangles), {first[code0]['particles']} particles, "
                  f"{first[code0]['steps']} steps", "",
                  "| repeat | code | wall (s) | particle-steps/s | peak RSS (MB) | load | thirds wall (s) |",
                  "|---|---|---|---|---|---|---|"]
        for k, rep in enumerate(reps, 1):
            for c in ("r1", "r2", "liggghts"):
                if c in rep:
                    r = rep[c]
                    th = " / ".join(f"{t:.1f}" for t in r["thirds_wall_s"])
                    lines.append(f"| {k} | {name[c]} | {r['wall_s']:.1f} | {r['particle_steps_per_s'] / 1e6:.2f} M | "
                                 f"{r['children_cpu_s']:.1f} | {r['peak_rss_bytes'] / 1e6:.1f} | {r['load_before']:.1f} | {th} |")
        lines.append("")
        for key, label in (("r1_over_liggghts", "rheodem-1t / LIGGGHTS"), ("r2_over_r1", "rheodem-2t / rheodem-1t")):
            xs = [rep[key] for rep in reps if key in rep]
            if xs:
                lo, hi = rng(xs)
                lines.append(f"- {label}: " + ", ".join(f"{x:.2f}" for x in xs) + f" (range {lo:.2f}-{hi:.2f})")
        same = [rep["same_bits"] for rep in reps if "same_bits" in rep]
        if same:
            lines.append(f"- 1 and 2 threads, same state checksum: {'yes' if all(same) else 'NO'}")
        # Per third: rheodem's stages (mean over the repeats) and LIGGGHTS's loop time.
        for c in ("r1", "r2"):
            rs = [rep[c] for rep in reps if c in rep and rep[c]["thirds_stages_s"]]
            if not rs:
                continue
            lines += ["", f"{name[c]}, stage times per third (s, mean over {len(rs)} repeat(s)):", "",
                      "| stage | top | middle | bottom | whole |", "|---|---|---|---|---|"]
            for st in STAGES:
                v = [sum(r["thirds_stages_s"][t][st] for r in rs) / len(rs) for t in range(3)]
                lines.append(f"| {st} | " + " | ".join(f"{x:.2f}" for x in v) + f" | {sum(v):.2f} |")
            nb = sum(r["neighbour_builds"] for r in rs) / len(rs)
            lines.append(f"| neighbour builds (whole) | | | | {nb:.0f} |")
        ls = [rep["liggghts"] for rep in reps if "liggghts" in rep and rep["liggghts"]["thirds_wall_s"]]
        if ls:
            v = [sum(r["thirds_wall_s"][t] for r in ls) / len(ls) for t in range(3)]
            lines += ["", f"LIGGGHTS loop time per third (s, mean over {len(ls)} repeat(s)): "
                      f"top {v[0]:.2f}, middle {v[1]:.2f}, bottom {v[2]:.2f}"]
        lines.append("")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
