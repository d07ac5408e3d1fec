#!/usr/bin/python3
"""check_bench_compare.py RHEODEM SOURCE_DIR WORK_DIR: bench/compare_liggghts.py on a tiny bed
without LIGGGHTS (--codes r1,r2): it runs, writes results.json and summary.md with the
2t / 1t ratio, the same state checksum at 1 and 2 threads, and the per-third stage table."""
import json
import os
import shutil
import subprocess
import sys

exe, src, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
out = os.path.join(work, "out")
cmd = [sys.executable, os.path.join(src, "bench", "compare_liggghts.py"), "--rheodem", exe,
       "--case", os.path.join(src, "bench", "ft4-bench.toml"), "--cache", os.path.join(work, "cache"),
       "--out", out, "--codes", "r1,r2", "--blades", "coarse",
       "--set", "particles.fill.count=300", "--set", "program.test_tip_speed=0.5"]
p = subprocess.run(cmd, capture_output=True, text=True)
if p.returncode != 0:
    sys.exit(f"compare_liggghts.py exited {p.returncode}:\n{p.stdout}\n{p.stderr}")
res = json.load(open(os.path.join(out, "results.json")))
reps = res["blades"]["coarse"]
assert len(reps) == 1, reps
rep = reps[0]
assert rep["r1"]["triangles"] == 1528, rep["r1"]
assert rep["r1"]["particles"] == 300, rep["r1"]
assert rep["same_bits"] is True, rep
assert rep["r2_over_r1"] > 0, rep
assert len(rep["r1"]["thirds_wall_s"]) == 3, rep["r1"]
text = open(os.path.join(out, "summary.md")).read()
for needle in ("rheodem-2t / rheodem-1t", "same state checksum: yes", "stage times per third", "| mesh_forces |"):
    assert needle in text, (needle, text)
print("ok")
