#!/usr/bin/python3
"""scale.py: particle-steps/s and bytes per particle of `rheodem bench --window` on FT4-like beds
of about 1e3, 1e4, 1e5 (and 1e6) spheres, at 1 and 2 threads (docs/performance.md "Scale").

Each bed: 2 mm spheres in a custom vessel whose bore D grows with N (the settled bed about 1.5 D
tall, as the 25 mm vessel's 25 mL bed is about 2 D), the FT4 blade preset scaled to 0.94 D, the
bench case's materials and contact models (bench/ft4-bench.toml), dt = 1e-5 s. Not a poured bed:
the spheres are put in layers of a triangular lattice, each sphere resting in the hollow of three
below (lattice_bed: contact number about 6, as in a settled random bed), the lattice on the floor with a hole in its two bottom layers at the axis where the case's fill
puts its one sphere (so that the fill's settle keys apply), the case's "settle" step runs
`--settle` s (a short settle: the lattice sinks into contact, the spheres above the hole drop
a little, and the bed's elastic ringing damps; it is not a random packing),
then `rheodem bench --window` drives the blade `--depth` into the bed at 10x the test's axial speed
and times `steps` steps at 1 and 2 threads (its own cache per bed, so a rerun reuses the beds).
Prints a Markdown table: N, D, triangles, steps, wall time, particle-steps/s at 1 and 2 threads,
2t/1t, state bytes per particle, process peak RSS per particle, the load average around each run.

    bench/scale.py                              # 1e3, 1e4, 1e5
    bench/scale.py --sizes 1000,10000 --out out/scale-quick
Run from the repository root after a release build.
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import time

D_SPHERE = 0.002
PHI_SETTLED = 0.65  # solid fraction of the lattice bed, edges included, to size the vessel


def bore_for(n):
    """Bore D [m] such that n spheres at PHI_SETTLED fill 1.5 D of it."""
    v = n * math.pi / 6 * D_SPHERE ** 3 / PHI_SETTLED
    return (v / (1.5 * math.pi / 4)) ** (1 / 3)


def lattice_bed(n, bore, path, seed=1):
    """Writes about n spheres in layers of a triangular lattice (spacing 1.05 d, not touching
    within a layer), each layer in the hollows of the one below (ABC), clipped to the bore: every
    sphere rests on three, contact number about 6 and solid fraction about 0.69 inside (as a
    settled random bed has about 6 and 0.6), stable under gravity. Returns (count, top [m])."""
    rng = random.Random(seed)
    d, r = D_SPHERE, 0.5 * D_SPHERE
    a = 1.05 * d
    dz = math.sqrt((1.001 * d) ** 2 - a * a / 3)  # a 0.1 % gap to the three below
    rmax = 0.5 * bore - r - 0.01 * d
    m = int(rmax / a) + 2
    offsets = [(0.0, 0.0), (0.5 * a, a * math.sqrt(3) / 6), (0.0, a * math.sqrt(3) / 3)]
    # The two bottom layers leave a hole at the axis for the one sphere of the fill (id 0): the
    # fill places it there at random (its insertion region is the bottom sphere layer).
    hole = lambda x, y: math.hypot(x, y) < 1.6 * a
    rows, z, k, layer_no = [], r + 0.001 * d, 1, 0
    while len(rows) < n - 1:
        ox, oy = offsets[layer_no % 3]
        for i in range(-m, m + 1):
            for j in range(-m, m + 1):
                x, y = ox + a * (i + 0.5 * j), oy + a * math.sqrt(3) / 2 * j
                if len(rows) == n - 1 or math.hypot(x, y) > rmax or (layer_no < 2 and hole(x, y)):
                    continue
                rows.append((k, x + rng.uniform(-1e-3, 1e-3) * d, y + rng.uniform(-1e-3, 1e-3) * d, z))
                k += 1
        z += dz
        layer_no += 1
    top = max(zz for _, _, _, zz in rows) + r
    with open(path, "w") as f:
        f.write("id,x,y,z,radius\n")
        for i, x, y, zz in rows:
            f.write(f"{i},{x:.9g},{y:.9g},{zz:.9g},{r}\n")
    return len(rows) + 1, top


def case_text(base, bore, height, bed, settle_s):
    """The bench case with its vessel, blade, particles and program replaced."""
    out, skip = [], False
    for line in base.splitlines():
        st = line.strip()
        if st.startswith("["):
            name = st.strip("[]").strip()
            skip = name in ("vessel", "blade", "program") or name.startswith("particles")
        if not skip:
            out.append(line)
    out += ["", "[vessel]", 'preset = "custom"', f"diameter = {bore:.6g}", f"height = {height:.6g}", "",
            "[blade]", 'preset = "ft4-23.5mm"', f"diameter = {0.94 * bore:.6g}", "",
            "[[particles.files]]", f'path = "{bed}"', "",
            # One sphere of the fill, only so that the fill's settle keys apply (the settle step
            # reads them): it is placed on the floor, below the lattice.
            "[particles.fill]", "count = 1", f"diameter = {D_SPHERE}", "cohesion = false",
            f"settle_min_time = {settle_s}", f"settle_max_time = {settle_s}", "",
            "[program]", 'preset = "custom"', "start_clearance = 0.001",
            "[[program.step]]", 'kind = "fill"', "[[program.step]]", 'kind = "settle"',
            "[[program.step]]", 'kind = "test"', ""]
    # The settle's length: particles.fill's settle keys are read by the settle step.
    return "\n".join(out), settle_s


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="1000,10000,100000")
    ap.add_argument("--out", default="out/scale")
    ap.add_argument("--depth", type=float, default=0.002, help="blade tip depth in the bed at the window's start (m)")
    ap.add_argument("--settle", type=float, default=0.03, help="settle time (s)")
    ap.add_argument("--steps", default="", help="comma list of window steps per size (default 2e7 / N, 200-5000)")
    ap.add_argument("--threads", default="2,1", help="the first prepares the bed")
    ap.add_argument("--rheodem", default="build/release/rheodem")
    args = ap.parse_args()
    exe = os.path.abspath(args.rheodem)
    here = os.path.dirname(os.path.abspath(__file__))
    base = open(os.path.join(here, "ft4-bench.toml")).read()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    sizes = [int(float(x)) for x in args.sizes.split(",")]
    steps_list = [int(x) for x in args.steps.split(",")] if args.steps else [max(200, min(5000, int(2e7 / n))) for n in sizes]
    rows = []
    for n, steps in zip(sizes, steps_list):
        bore = bore_for(n)
        bed = os.path.join(out, f"lattice_{n}.csv")
        count, top = lattice_bed(n, bore, bed)
        height = top + 0.3 * bore + 0.02
        text, settle = case_text(base, bore, height, bed, args.settle)
        case = os.path.join(out, f"scale_{n}.toml")
        with open(case, "w") as f:
            f.write(text)
        for th in [int(t) for t in args.threads.split(",")]:
            js = os.path.join(out, f"scale_{n}_t{th}.json")
            cmd = [exe, "bench", "--window", "--case", case, "--cache", os.path.join(out, "cache"), "--threads",
                   str(th), "--steps", str(steps), "--depth", str(args.depth), "--json", js, "-q",
]
            la0, t0 = os.getloadavg()[0], time.time()
            print(f"[{n} spheres, {th} thread(s)] {' '.join(cmd)}", flush=True)
            rc = subprocess.call(cmd, stdout=open(js + ".log", "w"), stderr=subprocess.STDOUT)
            if rc != 0:
                sys.exit(f"error: rheodem bench exited {rc} (see {js}.log)")
            j = json.load(open(js))
            rows.append(dict(n=j["particles"], bore_mm=1e3 * bore, triangles=j["triangles"], steps=steps, threads=th,
                             wall_s=j["wall_s"], pss=j["particle_steps_per_s"], cpu_s=j.get("cpu_s", float("nan")),
                             bytes_pp=j["memory"]["state_bytes_per_particle_end"],
                             rss_pp=j["memory"]["peak_rss_bytes_per_particle"], prepared=j["prepared_here"],
                             elapsed_s=time.time() - t0, load=(la0, os.getloadavg()[0]), checksum=j["checksum"]))
    with open(os.path.join(out, "scale.json"), "w") as f:
        json.dump(rows, f, indent=2)
    lines = ["| spheres | bore (mm) | blade triangles | steps | threads | wall (s) | particle-steps/s | 2t/1t | "
             "CPU (s) | particle-steps per CPU s | state bytes/particle | peak RSS bytes/particle | load before-after | "
             "command wall (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    by = {(r["n"], r["threads"]): r for r in rows}
    for r in rows:
        one = by.get((r["n"], 1))
        sc = f"{r['pss'] / one['pss']:.2f}" if one and r["threads"] != 1 else ""
        lines.append(f"| {r['n']:,} | {r['bore_mm']:.0f} | {r['triangles']:,} | {r['steps']} | {r['threads']} | "
                     f"{r['wall_s']:.1f} | {r['pss'] / 1e6:.2f} M | {sc} | {r['cpu_s']:.1f} | "
                     f"{r['n'] * r['steps'] / r['cpu_s'] / 1e6:.2f} M | {r['bytes_pp']:.0f} | {r['rss_pp']:.0f} | "
                     f"{r['load'][0]:.1f}-{r['load'][1]:.1f} | {r['elapsed_s']:.0f}{' (with preparation)' if r['prepared'] else ''} |")
    same = all(by[(n, 1)]["checksum"] == r["checksum"] for (n, t), r in by.items() if (n, 1) in by)
    text = "\n".join(lines) + f"\n\n1 and 2 threads, same state checksum: {'yes' if same else 'NO'}\n"
    with open(os.path.join(out, "scale.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
