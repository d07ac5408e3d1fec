#!/usr/bin/python3
"""adopt-runs.py: place finished single runs (`rheodem run -o RUN ...`) into a study directory as
the cases they are, so that `rheodem analyze` / `rheodem report` (and `rheodem study --resume`,
which then runs only the cases still missing) treat them as the study's own.

    scripts/adopt-runs.py STUDY_DIR RUN_DIR [RUN_DIR ...]

STUDY_DIR must already hold the study's plan (study.json), e.g. from
    rheodem study STUDY.toml -o STUDY_DIR --shard 100/101      (a shard with no case: plans only)
A run is adopted as case C only if it ran C's base case with C's settings: every key that either
sets (the run's --set overrides, the case's overrides) must give the same value, a key set on one
side only must equal the base case file's value there, and the seed must match. Anything else is
refused with the key and both values (exit 2). The run's files are copied (not moved) into
cases/C/, and case_status.json is written from the run's own manifest.json (status, wall time):
exit code 0 for "complete", 3 for "failed" (the overlap guard and other numerical stops), as the
study runner records them; "adopted_from" names the run directory.

A run made with --from-bed (fill and settle skipped) is adopted only if it is the run the case
would have been: the bed must be a bed_settled.csv whose run directory's manifest.json shows the
same bed-changing settings as this run (every key of the resolved configuration except the blade's,
the particle-blade pair's, output, program and run.threads, and the pair cohesion energies when the
fill is without cohesion: the study runner's rule for shared beds, docs/studies.md), and the
study's base case must itself fill and settle. The bed is recorded as "from_bed".

Last, the whole resolved case is compared: `rheodem validate --resolved` on the base case text
the study planned with (study.json) and the case's overrides must give the configuration the
run's manifest.json recorded, key for key (run.threads aside), so a run of a base case file that
was edited since (same name, other content) is refused. The executable is $RHEODEM, else
build/release/rheodem of this repository. A key that only one side has (a key added to rheodem
between the run and now) is reported and taken as equal.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path


def fail(msg):
    print(f"adopt-runs.py: {msg}", file=sys.stderr)
    sys.exit(2)


def parse_value(text):
    """A --set value as the case reader sees it: TOML scalar syntax."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text  # a bare word; compared as text


def overrides(items):
    out = {}
    for o in items:
        key, _, value = o.partition("=")
        out[key.strip()] = parse_value(value.strip())
    return out


def base_value(base, key):
    node = base
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def same(a, b):
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return float(a) == float(b)
    return a == b


def mismatch(case_set, run_set, base):
    for key in sorted(set(case_set) | set(run_set)):
        want = case_set[key] if key in case_set else base_value(base, key)
        have = run_set[key] if key in run_set else base_value(base, key)
        if not same(want, have):
            return f"{key}: case {want!r}, run {have!r}"
    return None


# Keys that cannot change a settled bed (src/study/study_file.cpp, bed_relevant_key; here
# program.preset too: both runs settled, which the bed file's name and the base case check).
NOT_BED = ("blade.", "pairs.particle-blade.", "pairs.blade-particle.", "materials.blade.", "output.",
           "program.")


def bed_relevant(key, fill_cohesion):
    if not fill_cohesion and key.startswith("pairs.") and key.endswith(".cohesion_energy_density"):
        return False
    return not key.startswith(NOT_BED) and key not in ("run.threads", "from_bed")


def flatten(node, prefix=""):
    out = {}
    for k, v in node.items():
        if isinstance(v, dict):
            out.update(flatten(v, prefix + k + "."))
        else:
            out[prefix + k] = v
    return out


def base_settles(base):
    prog = base.get("program", {})
    preset = prog.get("preset", "none")
    if preset in ("none", "custom"):
        kinds = [st.get("kind", "traverse") for st in prog.get("step", [])]
        return "fill" in kinds and "settle" in kinds
    return True


def check_bed(run, man, base, base_name):
    """None for a full run; else the bed file, after checking that it is the case's own bed."""
    bed = man.get("from_bed", "")
    if not bed:
        return None
    bed = Path(bed)
    if not base_settles(base):
        fail(f"{run}: started from {bed}, but the base case {base_name} does not fill and settle, "
             "so a full run of its cases would not start from a settled bed")
    if bed.name != "bed_settled.csv":
        fail(f"{run}: started from {bed}: only a bed_settled.csv written by a run can be checked "
             "(its run's manifest.json gives the settings that made it)")
    try:
        bed_man = json.loads((bed.parent / "manifest.json").read_text())
    except (OSError, json.JSONDecodeError) as e:
        fail(f"{run}: started from {bed}, whose run cannot be checked: {e}")
    a, b = flatten(man.get("config", {})), flatten(bed_man.get("config", {}))
    fill_cohesion = bool(a.get("particles.fill.cohesion", False))
    for key in sorted(set(a) | set(b)):
        if bed_relevant(key, fill_cohesion) and not same(a.get(key), b.get(key)):
            fail(f"{run}: started from {bed}, filled with {key} = {b.get(key)!r}; this run has "
                 f"{a.get(key)!r}: not the bed the case fills")
    return str(bed)


def rheodem_exe():
    exe = os.environ.get("RHEODEM") or str(Path(__file__).resolve().parent.parent / "build" / "release" / "rheodem")
    if not Path(exe).is_file():
        fail(f"{exe}: no rheodem executable to resolve the case with (build it, or set RHEODEM=PATH)")
    return exe


def resolved_case(plan, case_overrides, bed):
    """The case's resolved configuration: the planned base case text (written beside the base case
    file, so relative paths in it resolve as they did) with the case's overrides."""
    base_path = Path(plan["base_case"])
    with tempfile.NamedTemporaryFile("w", suffix=".toml", prefix=".adopt-", dir=base_path.parent,
                                     delete=False) as f:
        f.write(plan["base_case_text"])
        tmp = f.name
    try:
        cmd = [rheodem_exe(), "validate", tmp, "--resolved"]
        for o in case_overrides:
            cmd += ["--set", o]
        if bed:
            cmd += ["--from-bed", bed]
        r = subprocess.run(cmd, capture_output=True, text=True)
    finally:
        os.unlink(tmp)
    if r.returncode != 0:
        fail(f"{base_path}: the planned base case does not resolve: {r.stderr.strip()}")
    return json.loads(r.stdout)


def check_resolved(run, man, plan, case_overrides, bed, found):
    want = flatten(resolved_case(plan, case_overrides, bed))
    have = flatten(man.get("config", {}))
    for key in sorted(set(want) | set(have)):
        if key in ("run.threads", "from_bed"):
            continue
        if key not in have or key not in want:
            side = "this run's" if key not in have else "this rheodem's"
            print(f"adopt-runs.py: {run}: {key} is not in {side} resolved case (a key added or removed "
                  "between the run and now); taken as equal", file=sys.stderr)
        elif not same(want[key], have[key]):
            fail(f"{run}: ran {key} = {have[key]!r}, case {found} resolves to {want[key]!r} (the base case "
                 "file was changed since the run, or another rheodem resolved it)")


def main():
    if len(sys.argv) < 3:
        fail("usage: scripts/adopt-runs.py STUDY_DIR RUN_DIR [RUN_DIR ...]")
    study_dir = Path(sys.argv[1])
    try:
        plan = json.loads((study_dir / "study.json").read_text())
    except (OSError, json.JSONDecodeError) as e:
        fail(f"{study_dir / 'study.json'}: {e} (create the plan with rheodem study ... --shard 100/101)")
    base = tomllib.loads(plan["base_case_text"])
    base_name = Path(plan["base_case"]).name
    cases = [(c["id"], overrides(c["overrides"]), c["overrides"]) for c in plan["cases"]]
    for run in map(Path, sys.argv[2:]):
        try:
            man = json.loads((run / "manifest.json").read_text())
        except (OSError, json.JSONDecodeError) as e:
            fail(f"{run / 'manifest.json'}: {e}")
        if Path(man["case_file"]).name != base_name:
            fail(f"{run}: ran {man['case_file']}, the study's base case is {base_name}")
        run_set = overrides(man.get("overrides", []))
        found, why = None, []
        for cid, case_set, case_list in cases:
            m = mismatch(case_set, run_set, base)
            if m is None:
                found, found_overrides = cid, case_list
                break
            why.append(f"{cid}: {m}")
        if found is None:
            fail(f"{run}: matches no case of {study_dir} (closest reasons: {'; '.join(why[:3])})")
        from_bed = check_bed(run, man, base, base_name)
        check_resolved(run, man, plan, found_overrides, from_bed, found)
        status = man.get("status", "")
        if status not in ("complete", "failed"):
            fail(f"{run}: status '{status}' (only finished runs, complete or failed, are adopted)")
        if status == "complete" and not (run / "summary.json").exists():
            fail(f"{run}: status complete but no summary.json")
        dest = study_dir / "cases" / found
        if (dest / "case_status.json").exists():
            fail(f"{dest} already holds a finished case")
        dest.mkdir(parents=True, exist_ok=True)
        for f in run.iterdir():
            if f.is_file():
                shutil.copy2(f, dest / f.name)
        record = {"case": found, "status": status, "exit_code": 0 if status == "complete" else 3,
                  "wall_time_s": man.get("wall_time_s", 0.0), "from_bed": from_bed or "",
                  "adopted_from": str(run)}
        (dest / "case_status.json").write_text(json.dumps(record, indent=2) + "\n")
        print(f"{run} -> {found} ({status})")


if __name__ == "__main__":
    main()
