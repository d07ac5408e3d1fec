"""Cases and studies run from Python through the C++ core (docs/python.md).

Each call is the command line's own function (src/python/python_api.h): `Case.validate` is
`rheodem validate`, `Case.run` is `rheodem run`, `resume` is `rheodem run --resume`,
`Study.run` is `rheodem study`, `analyze` is `rheodem analyze`; the exit codes become the
exceptions of rheodem.errors, with the message the command line prints.
"""

import json
import math
import numbers
import os
import shutil

from . import _rheodem
from .errors import InputError, raise_for
from .readers import read_run, read_study


def toml_value(value):
    """A Python value as the TOML text of a --set value: bool, int, float, str, list, dict."""
    if isinstance(value, bool) or type(value).__name__ == "bool_":  # numpy.bool_ too
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string: JSON's escapes are TOML's
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(str(k))} = {toml_value(v)}" for k, v in value.items()) + "}"
    raise InputError(f"set: value {value!r} of type {type(value).__name__} is not a TOML value "
                     "(give a bool, int, float, str, list or dict)")


def _memory(max_memory):
    return "" if max_memory is None else str(max_memory)


def _threads(threads):
    if threads is None:
        return -1
    if isinstance(threads, bool) or not isinstance(threads, numbers.Integral) or not 0 <= threads <= 4096:
        raise InputError(f"threads = {threads!r}: give an integer in [0, 4096] (0 = all cores) or None "
                         "(the case's run.threads)")
    return int(threads)


def _progress_arg(progress):
    if progress is not None and not callable(progress):
        raise InputError(f"progress = {progress!r}: give a function of one argument (a dict) or None")
    return progress


def _run(case_path, out_dir, overrides, threads, quiet, from_bed, resume_dir, overwrite, max_memory, progress):
    args = (case_path, out_dir, list(overrides), _threads(threads), bool(quiet), from_bed, resume_dir,
            bool(overwrite), _memory(max_memory))
    if getattr(_rheodem, "has_progress", False):
        code, message, log, _ = _rheodem.run(*args, _progress_arg(progress))
    else:
        _progress_arg(progress)
        code, message, log, _ = _rheodem.run(*args)
    raise_for(code, message, log)
    return read_run(resume_dir or out_dir)


class Case:
    """A case file with `--set` overrides, validated, resolved and run through the C++ core.

    Case(path, from_bed=None): `path` is read and checked at once (InputError if it is not a
    valid case); `from_bed` a saved bed (bed_settled.csv of an earlier run) as --from-bed.
    """

    def __init__(self, path, from_bed=None):
        self.path = os.path.abspath(os.fspath(path))
        self.from_bed = "" if from_bed is None else os.path.abspath(os.fspath(from_bed))
        self.overrides = []
        self._check(self.overrides)

    def _check(self, overrides):
        code, message, log, text = _rheodem.resolved(self.path, overrides, self.from_bed)
        raise_for(code, message, log)
        return json.loads(text)

    def set(self, key, value):
        """Overrides `key` (a dotted case key, as --set takes it) with `value`; checked at once:
        an unknown key or a bad value raises InputError and leaves the case as it was. Returns
        the case (calls chain)."""
        if not isinstance(key, str) or not key or "=" in key:
            raise InputError(f"set: key {key!r}: give a dotted case key such as "
                             "'pairs.particle-particle.friction'")
        assignment = f"{key}={toml_value(value)}"
        overrides = self.overrides + [assignment]
        self._check(overrides)
        self.overrides = overrides
        return self

    def resolved(self):
        """The resolved configuration (every key after defaults and overrides) as a dict: what
        `rheodem validate --resolved` prints and a run's manifest.json holds as "config"."""
        return self._check(self.overrides)

    def validate(self, max_memory=None):
        """What `rheodem validate` reports, as a dict (particles, clumps, walls, materials, dt_s,
        steps, program_preset, contact, memory_bytes, warnings, ...). The case is compiled (its
        particles placed). InputError as validate exits 2."""
        code, message, log, text = _rheodem.validate(self.path, self.overrides, self.from_bed,
                                                     _memory(max_memory))
        raise_for(code, message, log)
        return json.loads(text)

    def run(self, out_dir, threads=None, progress=None, overwrite=False, quiet=False, max_memory=None):
        """Runs the case into `out_dir` (`rheodem run CASE -o DIR`) and returns it read
        (RunData). The GIL is released while it runs; `progress` (a function) is called from the
        run with a dict (phase, fraction, eta_s, time_s, ...). Ctrl-C stops the run after its
        current step, leaves it resumable (rheodem.resume(out_dir)) and raises
        KeyboardInterrupt. InputError (2), NumericalError (3), OutputError (4)."""
        return _run(self.path, os.fspath(out_dir), self.overrides, threads, quiet, self.from_bed, "",
                    overwrite, max_memory, progress)

    def __repr__(self):
        return f"Case({self.path!r}, overrides={self.overrides})"


def resume(run_dir, threads=None, progress=None, quiet=False, max_memory=None):
    """Continues the interrupted run in `run_dir` from its checkpoint (`rheodem run --resume
    DIR`); returns it read (RunData). Errors and Ctrl-C as Case.run."""
    return _run("", "", [], threads, quiet, "", os.fspath(run_dir), False, max_memory, progress)


def _exe(exe):
    """The rheodem executable that runs a study's cases: `exe`, $RHEODEM_EXE, the one installed
    beside this package (PREFIX/bin for PREFIX/lib/python3/dist-packages/rheodem), the one built
    with this module, or rheodem on PATH."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [exe, os.environ.get("RHEODEM_EXE"),
                  os.path.normpath(os.path.join(here, "..", "..", "..", "..", "bin", "rheodem")),
                  getattr(_rheodem, "build_exe", ""), shutil.which("rheodem")]
    for c in candidates:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    raise InputError("rheodem study: no rheodem executable found to run the cases (give exe=PATH or set "
                     "RHEODEM_EXE)")


def analyze(study_dir, model="auto"):
    """`rheodem analyze DIR [--model M]`: results refreshed from the case directories, then
    DIR/analysis/; returns the study read (StudyData). M: auto, linear, interaction, quadratic."""
    return _analyze(study_dir, model)


def _analyze(study_dir, model):
    code, message, log, _ = _rheodem.analyze(os.fspath(study_dir), str(model))
    raise_for(code, message, log)
    return read_study(study_dir)


class Study:
    """A study file (docs/studies.md); Study(path).run(dir) runs it as `rheodem study`."""

    def __init__(self, path):
        self.path = os.path.abspath(os.fspath(path))
        if not os.path.isfile(self.path):
            raise InputError(f"{self.path}: study file not found")

    def run(self, out_dir, jobs=1, threads_per_job=1, resume=False, overwrite=False, quiet=False,
            max_memory=None, analyze=False, exe=None):
        """Runs every unfinished case (`rheodem study STUDY -o DIR --jobs N --threads-per-job T`),
        each a child process of the rheodem executable; with `analyze`, then `rheodem analyze`.
        Returns the study read (StudyData). A failed case: NumericalError (exit 3) after the
        others ran; Ctrl-C stops the cases and raises KeyboardInterrupt (resume=True continues)."""
        out_dir = os.fspath(out_dir)
        for name, v in (("jobs", jobs), ("threads_per_job", threads_per_job)):
            if isinstance(v, bool) or not isinstance(v, numbers.Integral):
                raise InputError(f"{name} = {v!r}: give an integer in [1, 4096]")
        code, message, log, _ = _rheodem.study(self.path, out_dir, int(jobs), int(threads_per_job), bool(resume),
                                               bool(overwrite), bool(quiet), _memory(max_memory), _exe(exe))
        raise_for(code, message, log)
        if analyze:
            return _analyze(out_dir, "auto")
        return read_study(out_dir)

    def __repr__(self):
        return f"Study({self.path!r})"


def run_study(study_file, out_dir, **kwargs):
    """Study(study_file).run(out_dir, **kwargs)."""
    return Study(study_file).run(out_dir, **kwargs)
