"""Readers of rheodem's run and study directories into pandas (docs/python.md, docs/outputs.md).

They read the files as rheodem writes them now (RFC 4180 CSV with the header first, JSON
sidecars, the unit in every name) and as older versions wrote them (leading `#` comment lines in
traverse and bed files, a trailing `# overload` line, summary.json `program` for the preset).
"""

import glob
import io
import json
import os
import re

import pandas as pd

# Unit suffixes of column and key names, longest first (docs/outputs.md "Units").
_SUFFIXES = [
    ("_mJ_per_mm", "mJ/mm"), ("_mJ_per_g", "mJ/g"), ("_g_per_mL", "g/mL"), ("_mm_per_s", "mm/s"),
    ("_m_per_s", "m/s"), ("_rad_per_s", "rad/s"), ("_per_s", "1/s"), ("_kg_per_m3", "kg/m^3"),
    ("_mNm", "mN m"), ("_Nm", "N m"), ("_mJ", "mJ"), ("_mW", "mW"), ("_mm", "mm"), ("_mL", "mL"),
    ("_pct", "%"), ("_deg", "deg"), ("_kPa", "kPa"), ("_Pa", "Pa"), ("_kg", "kg"), ("_J", "J"), ("_W", "W"), ("_N", "N"),
    ("_s", "s"), ("_m", "m"), ("_g", "g"),
]

# The FT4 indices of summary.json (docs/ft4.md): name -> key.
INDEX_KEYS = {"BFE": "bfe_mJ", "SI": "si", "FRI": "fri", "SE": "se_mJ_per_g", "CBD": "cbd_g_per_mL"}

# The FT4 modules' tables (docs/ft4-modules.md): attribute -> (CSV file, summary.json object,
# the object's list the table is made of when the CSV is absent).
MODULE_TABLES = {
    "compressibility": ("compressibility.csv", "compressibility", "steps"),
    "shear_cell": ("shear_cell.csv", "shear_cell", "points"),
    "shear_trace": ("shear_trace.csv", None, None),
    "wall_friction": ("wall_friction.csv", "wall_friction", "points"),
    "wall_friction_trace": ("wall_friction_trace.csv", None, None),
}


# A per-step response key of the FT4 modules ends in the step's stress after the unit:
# compressibility_pct_at_0p5kPa, wall_friction_angle_deg_at_15kPa (docs/ft4-modules.md).
_AT_STRESS = re.compile(r"_at_[0-9p]+kPa$")


def unit_of(name):
    """The unit a column or key name carries in its suffix ("height_mm" -> "mm"), "" if none;
    a trailing "_at_<X>kPa" of a per-step key is not the unit ("compressibility_pct_at_15kPa"
    -> "%")."""
    name = _AT_STRESS.sub("", name)
    for suffix, unit in _SUFFIXES:
        if name.endswith(suffix) and len(name) > len(suffix):
            return unit
    return ""


def _units(columns):
    return {c: unit_of(c) for c in columns}


def _read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def _directory_json(directory, name, what):
    """DIR/NAME read as JSON; InputError naming the file when DIR is not a WHAT directory."""
    path = os.path.join(directory, name)
    if not os.path.exists(path):
        from .errors import InputError
        raise InputError(f"{path}: not a {what} directory (no {name})")
    return _read_json(path)


def _optional_csv(directory, name):
    path = os.path.join(directory, name)
    return read_csv(path) if os.path.exists(path) else None


def read_csv(path):
    """A CSV file rheodem wrote, as a DataFrame.

    Leading and trailing `#` lines (older traverse and bed files) are left out of the table and
    kept in `df.attrs["comments"]`; `df.attrs["units"]` maps each column to the unit its name
    carries ("" for a dimensionless one or one without a suffix).
    """
    with open(path, encoding="utf-8", newline="") as f:
        lines = f.read().splitlines(keepends=True)
    head = 0
    while head < len(lines) and lines[head].startswith("#"):
        head += 1
    tail = len(lines)
    while tail > head and (lines[tail - 1].startswith("#") or not lines[tail - 1].strip()):
        tail -= 1
    comments = [l.rstrip("\r\n") for l in lines[:head] + lines[tail:] if l.startswith("#")]
    text = "".join(lines[head:tail])
    df = pd.read_csv(io.StringIO(text)) if text.strip() else pd.DataFrame()
    df.attrs["file"] = os.fspath(path)
    df.attrs["comments"] = comments
    df.attrs["units"] = _units(df.columns)
    return df


def read_bed(path):
    """A saved bed (bed_settled.csv, bed_split.csv) as a DataFrame in SI units; `attrs` holds
    the sidecar (bed_settled.json: spheres, clumps, units) where there is one."""
    df = read_csv(path)
    sidecar = os.path.splitext(os.fspath(path))[0] + ".json"
    if os.path.exists(sidecar):
        meta = _read_json(sidecar)
        df.attrs.update({k: v for k, v in meta.items() if k != "units"})
        df.attrs["units"] = {c: meta.get("units", {}).get(c, df.attrs["units"].get(c, "")) for c in df.columns}
    else:
        m = re.match(r"# rheodem bed: (\d+) spheres, (\d+) clumps", "\n".join(df.attrs["comments"]))
        if m:
            df.attrs["spheres"], df.attrs["clumps"] = int(m.group(1)), int(m.group(2))
        si = {"x": "m", "y": "m", "z": "m", "radius": "m", "vx": "m/s", "vy": "m/s", "vz": "m/s",
              "wx": "rad/s", "wy": "rad/s", "wz": "rad/s"}
        df.attrs["units"] = {c: si.get(c, df.attrs["units"].get(c, "")) for c in df.columns}
    return df


def _read_traverse(dirpath, entry, fname):
    df = read_csv(os.path.join(dirpath, fname))
    meta = dict(entry or {})
    sidecar = os.path.join(dirpath, os.path.splitext(fname)[0] + ".json")
    if os.path.exists(sidecar):
        meta.update(_read_json(sidecar))
    units = dict(df.attrs["units"])
    for col in meta.get("columns", []) or []:
        if isinstance(col, dict) and col.get("name") in units:
            units[col["name"]] = col.get("unit", units[col["name"]]) or ""
    for k, v in meta.items():
        if k not in ("units", "comments", "file"):
            df.attrs[k] = v
    df.attrs["file"] = os.path.join(dirpath, fname)
    df.attrs["units"] = units
    if not os.path.exists(sidecar) and df.attrs["comments"]:
        # older files: the description was in the comment lines
        df.attrs["description"] = "\n".join(c.lstrip("# ") for c in df.attrs["comments"])
        for c in df.attrs["comments"]:
            if "overload" in c.lower() and "overload" not in df.attrs:
                df.attrs["overload"] = c.lstrip("# ")
        m = re.search(r"R = ([0-9.]+) mm", df.attrs["description"])
        if m and "tip_radius_mm" not in df.attrs:
            df.attrs["tip_radius_mm"] = float(m.group(1))
    return df


def _module_table(directory, summary, fname, key, rows_key):
    """One FT4 module table: its CSV, else the summary object's list of rows; None if neither.
    `.attrs` holds the summary object's other entries (the indices, notes, ...) and "units"."""
    obj = (summary or {}).get(key) if key else None
    obj = obj if isinstance(obj, dict) else None
    df = _optional_csv(directory, fname)
    if df is None and obj is not None and isinstance(obj.get(rows_key), list):
        df = pd.DataFrame(obj[rows_key])
        if rows_key == "points":
            df.insert(0, "point", range(1, len(df) + 1))
        df.attrs["file"] = None
        df.attrs["comments"] = []
        df.attrs["units"] = _units(df.columns)
    if df is None:
        return None
    for k, v in (obj or {}).items():
        if k != rows_key:
            df.attrs[k] = v
    df.attrs["units"] = dict(df.attrs.get("units", {}))
    df.attrs["units"].update({k: unit_of(k) for k in (obj or {}) if k != rows_key})
    return df


class RunData:
    """A run directory read (read_run): manifest, summary, series, traverses, indices, units.

    manifest   dict: manifest.json
    summary    dict: summary.json (None while the run is not complete)
    series     DataFrame: series.csv (None if absent), SI units in the column names
    traverses  list of DataFrames: traverse_NN.csv in order; each .attrs holds the traverse's
               metadata (index, kind, test_number, direction, tip_speed_mm_per_s, ..., energy_mJ,
               file) and "units" (column -> unit)
    indices    dict: the FT4 indices present in the summary (BFE, SI, FRI, SE, CBD; None where
               the summary has the key as null, e.g. after an overload)
    units      dict: every column and summary key with a unit -> the unit
    beds       list of the bed files' paths (read each with read_bed)
    compressibility, shear_cell, shear_trace, wall_friction, wall_friction_trace
               DataFrames of the FT4 module tables (docs/ft4-modules.md), None where the run
               has none: compressibility.csv (one row per normal stress step), shear_cell.csv
               (one row per failure point), shear_trace.csv, wall_friction.csv,
               wall_friction_trace.csv; a table whose CSV is missing is made from its
               summary.json object. `.attrs` of compressibility / shear_cell / wall_friction
               holds the rest of that object (e.g. cohesion_kPa, ffc, ffc_infinite, notes,
               locus_angle_deg, wall_material) and "units"
    """

    def __init__(self, path):
        self.path = os.fspath(path)
        self.manifest = _directory_json(self.path, "manifest.json", "run")
        spath = os.path.join(self.path, "summary.json")
        self.summary = _read_json(spath) if os.path.exists(spath) else None
        self.series = _optional_csv(self.path, "series.csv")
        entries = list((self.summary or {}).get("traverses", []) or [])
        files = sorted(os.path.basename(p) for p in glob.glob(os.path.join(self.path, "traverse_*.csv")))
        by_file = {e.get("file"): e for e in entries if isinstance(e, dict)}
        self.traverses = [_read_traverse(self.path, by_file.get(f), f) for f in files]
        self.beds = sorted(glob.glob(os.path.join(self.path, "bed_*.csv")))
        for attr, (fname, key, rows_key) in MODULE_TABLES.items():
            setattr(self, attr, _module_table(self.path, self.summary, fname, key, rows_key))
        s = self.summary or {}
        self.indices = {name: s[key] for name, key in INDEX_KEYS.items() if key in s}
        self.units = {}
        for k in s:
            if unit_of(k):
                self.units[k] = unit_of(k)
        if self.series is not None:
            self.units.update({c: u for c, u in self.series.attrs["units"].items() if u})
        for t in self.traverses:
            self.units.update({c: u for c, u in t.attrs["units"].items() if u})
        for attr in MODULE_TABLES:
            t = getattr(self, attr)
            if t is not None:
                self.units.update({c: u for c, u in t.attrs["units"].items() if u})

    @property
    def status(self):
        """The manifest's status: "complete", "running", "failed", "interrupted"."""
        return self.manifest.get("status")

    @property
    def program_preset(self):
        """The FT4 program preset of the run (summary.json "program_preset"; "program" in older
        runs), None for a plain run or an unfinished one."""
        s = self.summary or {}
        return s.get("program_preset", s.get("program"))

    @property
    def flow_energy_mJ(self):
        return (self.summary or {}).get("flow_energy_mJ")

    def __repr__(self):
        return (f"RunData({self.path!r}, status={self.status!r}, traverses={len(self.traverses)}, "
                f"indices={self.indices})")


def read_run(path):
    """Reads the run directory `path` (rheodem run -o DIR) into a RunData."""
    return RunData(path)


class StudyData:
    """A study directory read (read_study).

    study        dict: study.json (the plan: factors, cases with their overrides and seeds)
    results      DataFrame: results.csv, one row per case (factor columns by label, responses
                 with their units in their names, wall_time_s, status)
    point_stats  DataFrame: analysis/point_stats.csv (None before `rheodem analyze`)
    analysis     dict of DataFrames: every analysis/*.csv by file stem (point_stats,
                 level_means, effects, surface, pca_variance, ...)
    analysis_json  dict: analysis/analysis.json (None before analyze)
    units        dict: results column -> unit
    """

    def __init__(self, path):
        self.path = os.fspath(path)
        self.study = _directory_json(self.path, "study.json", "study")
        self.results = _optional_csv(self.path, "results.csv")
        adir = os.path.join(self.path, "analysis")
        self.analysis = {os.path.splitext(os.path.basename(p))[0]: read_csv(p)
                         for p in sorted(glob.glob(os.path.join(adir, "*.csv")))}
        self.point_stats = self.analysis.get("point_stats")
        ajson = os.path.join(adir, "analysis.json")
        self.analysis_json = _read_json(ajson) if os.path.exists(ajson) else None
        self.units = dict(self.results.attrs["units"]) if self.results is not None else {}

    @property
    def cases(self):
        """The case ids in study order."""
        return [c.get("id") for c in self.study.get("cases", [])]

    def run(self, case_id):
        """The run directory of one case, read (RunData)."""
        return read_run(os.path.join(self.path, "cases", case_id))

    def __repr__(self):
        n = 0 if self.results is None else len(self.results)
        return f"StudyData({self.path!r}, cases={len(self.cases)}, results={n} rows)"


def read_study(path):
    """Reads the study directory `path` (rheodem study -o DIR) into a StudyData."""
    return StudyData(path)
