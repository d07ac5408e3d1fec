"""`rheodem calibrate` from Python (docs/python.md, docs/calibration.md): run a calibration and
read its directory into pandas DataFrames."""

import json
import os
import subprocess

import pandas as pd

from .errors import InputError, raise_for


class CalibrationData:
    """A calibration directory read back (read_calibration(dir)).

    .posterior    posterior.csv: the MCMC samples (chain, draw, one column per parameter label,
                  log_posterior)
    .parameters   one row per parameter: key, label, low, high, scale, q05, q50, q95, mean, map,
                  width_ratio, rhat (index: the label)
    .correlation  the posterior correlation matrix (mapped space), labels as index and columns
    .targets      one row per target: measured value and sd, the surrogate at the MAP, the
                  posterior band, z, the verification run's mean and sd
    .convergence  convergence.csv: per round, simulations used and each parameter's interval
    .identifiability, .json   calibration.json's identifiability section, and the whole file
    .best_case    the path of best.toml (None if absent)
    """

    def __init__(self, out_dir):
        self.dir = os.fspath(out_dir)
        path = os.path.join(self.dir, "calibration.json")
        if not os.path.isfile(path):
            raise InputError(f"{self.dir}: no calibration.json: not a finished calibration directory")
        with open(path) as f:
            self.json = json.load(f)
        self.posterior = pd.read_csv(os.path.join(self.dir, "posterior.csv"))
        self.convergence = pd.read_csv(os.path.join(self.dir, "convergence.csv"))
        self.parameters = pd.DataFrame(self.json["parameters"]).set_index("label", drop=False)
        corr = self.json["correlation"]
        self.correlation = pd.DataFrame(corr["matrix"], index=corr["labels"], columns=corr["labels"])
        self.targets = pd.DataFrame(self.json["targets"])
        self.identifiability = self.json["identifiability"]
        best = os.path.join(self.dir, "best.toml")
        self.best_case = best if os.path.isfile(best) else None

    def __repr__(self):
        return f"CalibrationData({self.dir!r}: {len(self.parameters)} parameters, {self.json['simulations']} simulations)"


def read_calibration(out_dir):
    """The calibration directory `out_dir` read (CalibrationData)."""
    return CalibrationData(out_dir)


def calibrate(path, out_dir, jobs=1, threads_per_job=1, resume=False, quiet=True, max_memory=None, exe=None,
              shard=None, shard_takeover=None, shard_wait=None):
    """`rheodem calibrate path -o out_dir --jobs N [--resume]` with the rheodem executable (as
    Study.run finds it); returns the directory read (CalibrationData). Bad input: InputError
    (exit 2); Ctrl-C or a killed case: KeyboardInterrupt (resume=True continues). `shard`
    ("I/N" or (I, N)), `shard_takeover` and `shard_wait` (seconds) are --shard, --shard-takeover
    and --shard-wait (docs/calibration.md "Clusters"): one of N processes on one directory."""
    from .runner import _exe  # the executable lookup of the studies

    for name, v in (("jobs", jobs), ("threads_per_job", threads_per_job)):
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            raise InputError(f"{name} = {v!r}: give an integer in [1, 4096]")
    args = [_exe(exe), "calibrate", os.fspath(path), "-o", os.fspath(out_dir), "--jobs", str(jobs),
            "--threads-per-job", str(threads_per_job)]
    if resume:
        args.append("--resume")
    if quiet:
        args.append("-q")
    if max_memory is not None:
        args += ["--max-memory", str(max_memory)]
    if shard is not None:
        if isinstance(shard, (tuple, list)):
            if len(shard) != 2 or not all(isinstance(x, int) and not isinstance(x, bool) for x in shard):
                raise InputError(f"shard = {shard!r}: give \"I/N\" or a pair of integers (I, N), 0 <= I < N")
            shard = f"{shard[0]}/{shard[1]}"
        args += ["--shard", str(shard)]
    for flag, v in (("--shard-takeover", shard_takeover), ("--shard-wait", shard_wait)):
        if v is None:
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 <= v <= 1e9:
            raise InputError(f"{flag[2:].replace('-', '_')} = {v!r}: give seconds in [0, 1e9]")
        args += [flag, repr(float(v))]
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        lines = p.stderr.rstrip("\n").split("\n")
        at = [i for i, l in enumerate(lines) if l.startswith("error: ")]
        message = "\n".join(lines[at[-1]:])[len("error: "):] if at else p.stderr.strip()
        raise_for(p.returncode, message, p.stderr)
    return CalibrationData(out_dir)
