#!/usr/bin/python3
"""report.py: the report of a rheodem run or study directory (PDF, PNG and SVG).

Called by `rheodem report DIR`; needs only Debian's python3-matplotlib and python3-numpy.

    report.py DIR --kind run|study -o OUT
    report.py DIR[:P,P][@LABEL] ... --kind combine -o OUT [--title T]

run (FT4 program):  report.pdf / report.png, one page like the FT4 software's report (title
       block, indices table, energy per test with tip speeds, energy gradient against height,
       warnings) and report.json (the values printed on it); run_curves (F, T and dE/dH against
       blade height for each test traverse) and energy_per_test.
run (FT4 module: summary.json has "compressibility", "shear_cell" or "wall_friction"):
       report.pdf / report.png, one page with a figure and a table per module (compressibility
       % and bulk density against normal stress; the yield locus with its points, fit, Mohr
       circles and indices; the wall yield locus with the angle per point) and warnings,
       report.json (those numbers); compressibility, yield_locus, wall_friction, shear_trace
       and wall_friction_trace (tau against time) as separate figures (docs/ft4-modules.md).
run (plain, no program): report.pdf / report.png (title block and series.csv panels) and
       series (kinetic and rotational energy, contacts, wall and body loads against time).
study: the test traverse of every case overlaid (coloured by design point), the response
       against each factor with replicate SD error bars, main-effect and interaction plots,
       a Pareto chart of the effects and a PCA biplot (tables from DIR/analysis/).
       A categorical factor (results.json "categorical") is plotted by level: points with
       error bars per level, a bar per level in the main effects.
combine: the paper-style figure (F and T against height, mean +- SD; flow energy bars) of
       chosen design points of several studies, e.g. the three studies of Figure 2.

Reads the output formats of every rheodem version: CSV files with or without leading '#'
comment lines (and the trailing '# overload' line of old traverse files), RFC 4180 quoting,
and the old and new key names (summary.json "program" / "program_preset", psd "mean" /
"mean_m", manifest "program" / "software", ...).

Exit codes: 0 done; 2 the directory cannot be reported (not a finished run, a file missing
or unreadable: the message names it).
"""
import argparse
import csv
import json
import os
import re
import sys
import textwrap

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:  # pragma: no cover
    sys.stderr.write("report.py: needs python3-matplotlib and python3-numpy (%s)\n" % e)
    sys.exit(2)


class ReportError(Exception):
    """A directory or file that cannot be reported: exit 2 with the message."""


# ---------------------------------------------------------------------------------------------
# Reading (old and new formats)

def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        raise ReportError("%s: missing" % path)
    except (OSError, ValueError) as e:
        raise ReportError("%s: not readable JSON (%s)" % (path, e))


def read_csv(path):
    """Rows of a CSV file as dicts; [] if the file is missing. RFC 4180 quoting; '#' comment
    lines before the header (old traverse and bed files) and a '# overload' line after the
    data (old traverse files) are skipped."""
    if not os.path.exists(path):
        return []
    try:
        with open(path, newline="") as f:
            lines = f.readlines()
    except OSError as e:
        raise ReportError("%s: cannot read (%s)" % (path, e))
    k = 0
    while k < len(lines) and lines[k].startswith("#"):
        k += 1
    body = [ln for ln in lines[k:] if not ln.startswith("# overload")]
    return list(csv.DictReader(body))


def first(d, *names, default=None):
    """The value of the first of `names` that `d` has (old and new key names)."""
    for n in names:
        if isinstance(d, dict) and n in d:
            return d[n]
    return default


TRAVERSE_COLUMNS = ("height_mm", "force_N", "torque_mNm", "energy_gradient_mJ_per_mm", "energy_mJ", "contacts")


def active_top(curves, margin=2.0):
    """The highest tip height with blade contacts over all `curves`, plus `margin` mm (the
    height axes stop there: above it the blade moves through air); None without contacts."""
    tops = [c["height_mm"][c["contacts"] > 0].max() for c in curves if (c["contacts"] > 0).any()]
    return max(tops) + margin if tops else None


def traverse(run_dir, entry):
    path = os.path.join(run_dir, entry["file"])
    rows = read_csv(path)
    if not rows:
        raise ReportError("%s: missing or empty (traverse %s of summary.json)" % (path, entry.get("index", "?")))
    try:
        return {k: np.array([float(r[k]) for r in rows]) for k in TRAVERSE_COLUMNS}
    except (KeyError, TypeError, ValueError) as e:
        raise ReportError("%s: no number in column %s (columns: %s)" % (path, e, ", ".join(rows[0].keys())))


def test_traverses(summary):
    return [t for t in summary.get("traverses", []) if t.get("kind") == "test"]


def fnum(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return float("nan")


# ---------------------------------------------------------------------------------------------
# Names and units

# Last component of a case key -> (readable name, unit); "-" for dimensionless.
KEY_NAMES = {
    "friction": ("sliding friction μ_s", "–"),
    "rolling_friction": ("rolling friction μ_r", "–"),
    "rolling_damping": ("rolling damping", "–"),
    "rolling_stiffness": ("rolling stiffness", "–"),
    "restitution": ("restitution e", "–"),
    "cohesion_energy_density": ("cohesion energy density k", "J/m³"),
    "surface_energy": ("surface energy γ", "J/m²"),
    "youngs_modulus": ("Young's modulus E", "Pa"),
    "poisson_ratio": ("Poisson's ratio ν", "–"),
    "density": ("density ρ", "kg/m³"),
    "diameter": ("diameter d", "m"),
    "count": ("particle count", "–"),
    "mass": ("bed mass", "kg"),
    "bed_height": ("bed height", "m"),
    "packing_fraction": ("packing fraction", "–"),
    "insertion_fraction": ("insertion solid fraction", "–"),
    "settle_speed": ("settle speed", "m/s"),
    "settle_min_time": ("minimum settle time", "s"),
    "settle_max_time": ("maximum settle time", "s"),
    "shape": ("particle shape", ""),
    "cohesion": ("cohesion model", ""),
    "dt": ("time step dt", "s"),
    "rayleigh_fraction": ("time step / Rayleigh time", "–"),
    "test_tip_speed": ("test tip speed", "m/s"),
    "conditioning_tip_speed": ("conditioning tip speed", "m/s"),
    "test_helix_angle_deg": ("test helix angle", "deg"),
    "up_helix_angle_deg": ("upward helix angle", "deg"),
    "conditioning_helix_angle_deg": ("conditioning helix angle", "deg"),
    "stop_height": ("stop height", "m"),
    "start_clearance": ("start clearance", "m"),
    "split_height": ("split height", "m"),
    "row_spacing": ("row spacing", "m"),
    "scale": ("coarse-graining scale s", "–"),
}
# Keys whose name depends on the table they are in.
FULL_KEY_NAMES = {
    "particles.fill.cohesion": ("cohesion while filling", ""),
    "contact.cohesion": ("cohesion model", ""),
    "contact.rolling": ("rolling model", ""),
    "particles.fill.diameter": ("particle diameter d", "m"),
    "coarse_grain.scale": ("coarse-graining scale s", "–"),
}


def factor_name(key, label=None):
    """Axis label of a factor: readable name and unit from its case key, the study's label
    after it in parentheses when it differs; the key itself when the key is not known."""
    parts = key.split(".")
    known = FULL_KEY_NAMES.get(key) or KEY_NAMES.get(parts[-1])
    if known is None:
        text = key
    else:
        name, unit = known
        if parts[0] == "pairs" and len(parts) == 3:
            name = "%s %s" % (parts[1].replace("-", "–"), name)
        elif parts[0] == "materials" and len(parts) == 3:
            name = "%s %s" % (parts[1], name)
        text = "%s [%s]" % (name, unit) if unit else name
    if label and label != key:
        text += " (%s)" % label
    return text


RESPONSE_NAMES = {
    "flow_energy_mJ": ("flow energy (last test)", "mJ"),
    "bfe_mJ": ("basic flowability energy BFE", "mJ"),
    "si": ("stability index SI", "–"),
    "fri": ("flow rate index FRI", "–"),
    "se_mJ_per_g": ("specific energy SE", "mJ/g"),
    "cbd_g_per_mL": ("conditioned bulk density CBD", "g/mL"),
    "bed_height_mm": ("bed height", "mm"),
    "bed_mass_g": ("bed mass", "g"),
    "cohesion_kPa": ("cohesion c", "kPa"),
    "ffc": ("flow function coefficient ffc", "–"),
    "unconfined_yield_strength_kPa": ("unconfined yield strength σc", "kPa"),
    "major_principal_stress_kPa": ("major principal stress σ1", "kPa"),
    "angle_internal_friction_deg": ("angle of internal friction φ", "deg"),
    "wall_friction_angle_deg": ("wall friction angle φw", "deg"),
}
UNIT_SUFFIXES = (("_mJ_per_mm", "mJ/mm"), ("_mJ_per_g", "mJ/g"), ("_g_per_mL", "g/mL"), ("_mJ", "mJ"),
                 ("_mm", "mm"), ("_mNm", "mN m"), ("_Nm", "N m"), ("_N", "N"), ("_J", "J"), ("_g", "g"),
                 ("_mL", "mL"), ("_s", "s"), ("_m", "m"), ("_W", "W"), ("_kPa", "kPa"), ("_Pa", "Pa"),
                 ("_kg_per_m3", "kg/m³"), ("_pct", "%"), ("_deg", "deg"))


def response_name(key):
    if key in RESPONSE_NAMES:
        return "%s [%s]" % RESPONSE_NAMES[key]
    at = ""
    m = re.search(r"_at_([0-9p]+)kPa$", key)  # compressibility_pct_at_0p5kPa: the unit is before it
    if m:
        at, key = " at %s kPa" % m.group(1).replace("p", "."), key[: m.start()]
    for suf, unit in UNIT_SUFFIXES:
        if key.endswith(suf) and len(key) > len(suf):
            return "%s%s [%s]" % (key[: -len(suf)].replace("_", " "), at, unit)
    return key + at


def colours(n, cmap="viridis"):
    """n distinct colours: the tab10 cycle up to 10, else n samples of an ordered colormap
    (never a repeated colour)."""
    if n <= 10:
        return [plt.get_cmap("tab10")(i) for i in range(n)]
    cm = plt.get_cmap(cmap)
    return [cm(0.9 * i / max(1, n - 1)) for i in range(n)]


def save(fig, out, name, exts=("png", "svg")):
    for ext in exts:
        fig.savefig(os.path.join(out, "%s.%s" % (name, ext)), dpi=120, bbox_inches="tight")
    plt.close(fig)
    print("  " + ", ".join("%s.%s" % (name, e) for e in exts))


def fmt_level(v):
    """A numeric factor level for a legend: plain digits from 1e-3 to 1e6, else 3 significant."""
    if v != v:
        return "?"
    if 1e3 <= abs(v) < 1e6:
        return "%.0f" % v
    return "%.3g" % v


def fmt_value(v, digits=4):
    if v is None:
        return "n/a"
    if isinstance(v, bool) or isinstance(v, str):
        return str(v)
    if isinstance(v, int):
        return str(v)
    if v == 0 or 1e-3 <= abs(v) < 1e5:
        return "%.*g" % (digits, v)
    return "%.*e" % (digits - 1, v)


# ---------------------------------------------------------------------------------------------
# Run reports

# index key, short name, unit, one-line definition (docs/ft4.md §7)
INDICES = (
    ("bfe_mJ", "BFE", "mJ", "Basic Flowability Energy: E(test 7), downward test energy"),
    ("si", "SI", "–", "Stability Index: E(test 7) / E(test 1)"),
    ("fri", "FRI", "–", "Flow Rate Index: E(test 11) / E(test 8), slowest over fastest"),
    ("se_mJ_per_g", "SE", "mJ/g", "Specific Energy: mean upward energy, last 2 tests / split mass"),
    ("cbd_g_per_mL", "CBD", "g/mL", "Conditioned Bulk Density: split mass / split volume"),
    ("flow_energy_mJ", "FE", "mJ", "flow energy: energy of the last downward test of the run"),
)
# Why an index is absent (the key is not in summary.json at all): what the program lacks.
ABSENT = {
    "bfe_mJ": "no test 7 in this program",
    "si": "no tests 1 and 7 in this program",
    "fri": "no tests 8 and 11 (SVFR preset)",
    "se_mJ_per_g": "specific-energy preset only",
    "cbd_g_per_mL": "the program has no split",
    "flow_energy_mJ": "no downward test ran",
}


def index_rows(s):
    """(key, name, value text, unit, definition, value or None, note) for each index."""
    notes = s.get("index_notes") or {}
    rows = []
    for key, name, unit, definition in INDICES:
        if key in s and s[key] is not None:
            rows.append((key, name, fmt_value(s[key]), unit, definition, s[key], None))
        else:
            why = notes.get(key) if isinstance(notes, dict) else None
            why = why or (ABSENT[key] if key not in s else "not computed")
            rows.append((key, name, "n/a", unit, definition, None, why))
    return rows


def config_summary(cfg):
    """(label, text) of the case's contact models, materials and pair coefficients (manifest
    config)."""
    lines = []
    if not isinstance(cfg, dict):
        return lines
    c = cfg.get("contact") or {}
    if c:
        lines.append(("contact models", "normal %s, tangential %s, cohesion %s, rolling %s" % (
            c.get("normal", "?"), c.get("tangential", "?"), c.get("cohesion", "?"), c.get("rolling", "?"))))
    mats = cfg.get("materials") or {}
    for name, m in (mats.items() if isinstance(mats, dict) else []):
        if isinstance(m, dict):
            lines.append(("material " + name, "Young's modulus E %s Pa, Poisson's ratio ν %s, density ρ %s kg/m³" % (
                fmt_value(first(m, "youngs_modulus_Pa", "youngs_modulus")), fmt_value(first(m, "poisson_ratio")), fmt_value(first(m, "density_kg_per_m3", "density")))))
    pairs = cfg.get("pairs") or {}
    for name, p in (pairs.items() if isinstance(pairs, dict) else []):
        if isinstance(p, dict):
            lines.append(("pair " + name, "restitution e %s, friction μ_s %s, rolling friction μ_r %s, "
                          "cohesion k %s J/m³, surface energy γ %s J/m²" % (
                fmt_value(p.get("restitution")), fmt_value(p.get("friction")),
                fmt_value(p.get("rolling_friction")),
                fmt_value(first(p, "cohesion_energy_density_J_per_m3", "cohesion_energy_density")),
                fmt_value(first(p, "surface_energy_J_per_m2", "surface_energy")))))
    return lines


def title_lines(d, man, s):
    """The title block of a run: (label, value) pairs."""
    cfg = man.get("config") or {}
    prog = cfg.get("program") or {}
    preset = first(s, "program_preset", default=None)
    if preset is None:  # old summary.json: "program" is the preset
        preset = s.get("program") if isinstance(s.get("program"), str) else None
    if preset is None:
        preset = prog.get("preset", "none") if isinstance(prog, dict) else "none"
    fill = ((cfg.get("particles") or {}).get("fill") or {}) if isinstance(cfg.get("particles"), dict) else {}
    psd = s.get("psd") or {}
    dmean = first(psd, "mean_m", "mean")
    out = [
        ("run directory", os.path.abspath(d)),
        ("case", man.get("case_file", "?")),
        ("preset", preset),
        ("date (UTC)", "%s → %s" % (man.get("start_time", "?"), man.get("end_time") or "?")),
        ("rheodem", "%s (%s)" % (man.get("version", "?"), man.get("git_revision", "?"))),
        ("--set overrides", ", ".join(man.get("overrides") or []) or "none"),
        ("status", man.get("status", "?")),
        ("seed, threads", "%s, %s" % (man.get("seed", "?"), man.get("threads", "?"))),
        ("particles", "%s%s" % (s.get("particles", man.get("particles", "?")),
                                ", mean diameter %.4g mm" % (dmean * 1e3) if isinstance(dmean, (int, float)) else "")),
    ]
    if "bed_mass_g" in s:
        out.append(("bed mass", "%.4g g" % s["bed_mass_g"]))
    if "bed_height_mm" in s:
        out.append(("bed height", "%.4g mm" % s["bed_height_mm"]))
    if isinstance(fill, dict) and fill.get("shape"):
        out.append(("particle shape", str(fill.get("shape"))))
    dt = first(s, "dt_s", "dt", default=first(man, "dt_s", "dt"))
    steps = s.get("steps", man.get("steps"))
    if dt is not None:
        out.append(("time step, steps", "%.4g s, %s" % (dt, steps if steps is not None else "?")))
    sim = first(s, "simulated_time_s", "simulated_time")
    if sim is not None:
        out.append(("simulated time", "%.4g s" % sim))
    if "wall_time_s" in s:
        out.append(("wall time", "%.1f s" % s["wall_time_s"]))
    return out


def title_height(lines, extra):
    """Height ratio of the title block in the page's grid (the other rows sum to about 5): room
    for the title and every text line."""
    return 0.35 + 0.085 * (len(lines) + len(extra))


def draw_title_block(ax, title, lines, extra):
    """Title, then `lines` ((label, value) pairs) and `extra` ((label, value) pairs of the
    case's configuration) as two aligned text columns."""
    ax.axis("off")
    ax.text(0.0, 1.0, title, fontsize=13, weight="bold", va="top", transform=ax.transAxes)
    rows = list(lines) + list(extra)
    kw = dict(fontsize=7, va="top", transform=ax.transAxes, linespacing=1.35)
    ax.text(0.0, 0.86, "\n".join(lab for lab, _ in rows), weight="bold", **kw)
    ax.text(0.17, 0.86, "\n".join(textwrap.shorten(str(v), 118) for _, v in rows), **kw)


def draw_warnings(ax, s, extra=()):
    ax.axis("off")
    warns = list(s.get("warnings") or [])
    ov = s.get("overload")
    if isinstance(ov, dict):
        warns.append("overload (%s) in traverse %s (%s, test %s) at tip height %s mm: the program ended there" % (
            ov.get("kind", "?"), ov.get("traverse", "?"), ov.get("traverse_kind", "?"), ov.get("test_number", "?"),
            fmt_value(ov.get("height_mm"))))
    if s.get("particles_lost"):
        warns.append("%s particles left the vessel (particles_lost)" % s["particles_lost"])
    warns += list(extra)
    ax.text(0.0, 1.0, "Warnings", fontsize=9, weight="bold", va="top", transform=ax.transAxes)
    text = []
    for w in warns[:8] or ["none"]:
        text.extend(textwrap.wrap(str(w), 112, initial_indent="• " if warns else "", subsequent_indent="   "))
    if len(warns) > 8:
        text.append("… and %d more (summary.json warnings)" % (len(warns) - 8))
    ax.text(0.0, 0.82, "\n".join(text[:14]), fontsize=6.5, va="top", transform=ax.transAxes, family="monospace")
    return warns


def energy_bars(ax, tests):
    """Energy of each downward test against the test number, a bar per test coloured by tip
    speed (legend), the speed written on the bar; integer test-number ticks."""
    n = [t["test_number"] for t in tests]
    e = [t["energy_mJ"] for t in tests]
    speeds = sorted({t.get("tip_speed_mm_per_s") for t in tests if t.get("tip_speed_mm_per_s") is not None},
                    reverse=True)
    cols = dict(zip(speeds, colours(len(speeds), "plasma")))
    done = set()
    for t in tests:
        v = t.get("tip_speed_mm_per_s")
        lab = "%g mm/s" % v if v is not None and v not in done else None
        done.add(v)
        ax.bar(t["test_number"], t["energy_mJ"], width=0.7, color=cols.get(v, "C0"), label=lab,
               edgecolor="k", lw=0.4)
    top = max(e + [0.0])
    for t in tests:
        if t.get("tip_speed_mm_per_s") is not None:
            ax.text(t["test_number"], t["energy_mJ"] + 0.01 * (top or 1), "%g" % t["tip_speed_mm_per_s"],
                    ha="center", va="bottom", fontsize=6)
    ax.set_xticks(n)
    lo, hi = min(n) - 0.7, max(n) + 0.7
    pad = max(0.0, (6.0 - (hi - lo)) / 2)  # a few tests: bars of the usual width, centred
    ax.set_xlim(lo - pad, hi + pad)
    ax.set_ylim(0, (top or 1.0) * 1.15)
    ax.set_xlabel("test number")
    ax.set_ylabel("flow energy [mJ]")
    ax.grid(alpha=0.3, axis="y")
    if speeds:
        ax.legend(fontsize=7, loc="lower right", bbox_to_anchor=(1.0, 1.0), ncol=len(speeds), frameon=False,
                  borderaxespad=0.2, handlelength=1.0)


def gradient_curves(ax, d, tests, curves):
    cols = colours(len(tests))
    for t, c, col in zip(tests, curves, cols):
        ax.plot(c["height_mm"], c["energy_gradient_mJ_per_mm"], color=col, lw=1.0,
                label="test %d (%g mm/s)" % (t["test_number"], t.get("tip_speed_mm_per_s", float("nan"))))
    ax.set_xlabel("blade tip height [mm]")
    top = active_top(curves)
    if top is not None:
        ax.set_xlim(right=top)
    ax.set_ylabel("energy gradient dE/dH [mJ/mm]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6, ncol=2 if len(tests) > 6 else 1)


def report_program_run(d, out, man, s):
    tests = test_traverses(s)
    if not tests:
        raise ReportError("%s: summary.json has no test traverse (kind \"test\") to report" % d)
    curves = [traverse(d, t) for t in tests]
    idx = index_rows(s)
    preset = dict(title_lines(d, man, s)).get("preset")

    # The one-page report (A4 portrait).
    head, conf = title_lines(d, man, s), config_summary(man.get("config"))
    fig = plt.figure(figsize=(8.27, 11.69))
    gs = fig.add_gridspec(5, 2, height_ratios=[title_height(head, conf), 1.0, 1.45, 1.65, 0.7], hspace=0.42,
                          wspace=0.28, left=0.08, right=0.96, top=0.965, bottom=0.03)
    ax = fig.add_subplot(gs[0, :])
    draw_title_block(ax, "rheodem FT4 report: %s" % os.path.basename(os.path.abspath(d)), head, conf)
    ax = fig.add_subplot(gs[1, :])
    ax.axis("off")
    # A long reason (an overload's, from index_notes) goes to the warnings panel in full.
    long_notes = ["%s n/a: %s" % (name, note) for _, name, _, _, _, _, note in idx if note and len(note) > 36]
    cells = [[name, val, unit, definition, (note if len(note) <= 36 else "see Warnings") if note else ""]
             for _, name, val, unit, definition, _, note in idx]
    tb = ax.table(cellText=cells, colLabels=["index", "value", "unit", "definition", "why n/a"],
                  loc="upper center", cellLoc="left", colLoc="left", colWidths=[0.07, 0.1, 0.06, 0.5, 0.27])
    style_table(tb, 1.25)
    ax.set_title("Indices", fontsize=9, weight="bold", loc="left")
    ax = fig.add_subplot(gs[2, :])
    energy_bars(ax, tests)
    ax.set_title("Energy per test (downward traverses; tip speed in mm/s)", fontsize=9,
                 loc="left")
    ax = fig.add_subplot(gs[3, 0])
    gradient_curves(ax, d, tests, curves)
    ax.set_title("Energy gradient against height", fontsize=9, loc="left")
    ax = fig.add_subplot(gs[3, 1])
    cols = colours(len(tests))
    for t, c, col in zip(tests, curves, cols):
        ax.plot(c["height_mm"], c["energy_mJ"], color=col, lw=1.0)
    ax.set_xlabel("blade tip height [mm]")
    top = active_top(curves)
    if top is not None:
        ax.set_xlim(right=top)
    ax.set_ylabel("cumulative energy E [mJ]")
    ax.grid(alpha=0.3)
    ax.set_title("Energy from the start height", fontsize=9, loc="left")
    ax = fig.add_subplot(gs[4, :])
    warns = draw_warnings(ax, s, long_notes)
    fig.savefig(os.path.join(out, "report.pdf"), metadata={"Title": "rheodem FT4 report", "Creator": "rheodem report"})
    fig.savefig(os.path.join(out, "report.png"), dpi=110)
    plt.close(fig)
    print("  report.pdf, report.png")
    write_report_json(out, {
        "kind": "program run", "run": os.path.abspath(d), "preset": preset,
        "indices": {k: v for k, _, _, _, _, v, _ in idx},
        "index_notes": {k: n for k, _, _, _, _, v, n in idx if v is None},
        "tests": [{"test_number": t["test_number"], "tip_speed_mm_per_s": t.get("tip_speed_mm_per_s"),
                   "energy_mJ": t["energy_mJ"], "file": t["file"]} for t in tests],
        "warnings": warns,
    })

    # The per-run figures.
    fig, ax = plt.subplots(1, 3, figsize=(13, 4.4), sharey=True)
    for t, c, col in zip(tests, curves, cols):
        lab = "test %d (%g mm/s)" % (t["test_number"], t.get("tip_speed_mm_per_s", float("nan")))
        ax[0].plot(c["force_N"], c["height_mm"], color=col, label=lab)
        ax[1].plot(c["torque_mNm"], c["height_mm"], color=col, label=lab)
        ax[2].plot(c["energy_gradient_mJ_per_mm"], c["height_mm"], color=col, label=lab)
    for a, xl in zip(ax, ("axial force F [N]", "torque T [mN m]", "energy gradient dE/dH [mJ/mm]")):
        a.set_xlabel(xl)
        a.grid(alpha=0.3)
    ax[0].set_ylabel("blade tip height [mm]")
    top = active_top(curves)
    if top is not None:
        ax[0].set_ylim(top=top)
    ax[2].legend(fontsize=7, ncol=2 if len(tests) > 8 else 1)
    fig.suptitle("%s: %s, downward test traverses" % (os.path.basename(os.path.abspath(d)), preset))
    save(fig, out, "run_curves")

    fig, ax = plt.subplots(figsize=(6.5, 4))
    energy_bars(ax, tests)
    ax.set_title("%s: energy per test" % os.path.basename(os.path.abspath(d)), fontsize=10, loc="left")
    save(fig, out, "energy_per_test")
    return 0


def write_report_json(out, j):
    tmp = os.path.join(out, "report.json.tmp")
    with open(tmp, "w") as f:
        json.dump(j, f, indent=2)
        f.write("\n")
    os.replace(tmp, os.path.join(out, "report.json"))
    print("  report.json")


# ---------------------------------------------------------------------------------------------
# FT4 module runs: compressibility, shear cell, wall friction (docs/ft4-modules.md "Report")

MODULE_KEYS = ("compressibility", "shear_cell", "wall_friction")


def is_module_run(s):
    return isinstance(s, dict) and any(isinstance(s.get(k), dict) for k in MODULE_KEYS)


def num(v):
    """A JSON number as float; NaN for null, a missing key or a text."""
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else float("nan")


def ffc_text(sc):
    """ffc as printed: the number, "∞" where summary.json says ffc_infinite, n/a otherwise."""
    if sc.get("ffc_infinite"):
        return "∞"
    return fmt_value(sc.get("ffc"))


def flow_class(sc):
    """Jenike's classes of ffc (docs/ft4-modules.md): < 1 not flowing, 1-2 very cohesive, 2-4
    cohesive, 4-10 easy-flowing, > 10 free-flowing; None without an ffc."""
    if sc.get("ffc_infinite"):
        return "free-flowing"
    f = num(sc.get("ffc"))
    if f != f:
        return None
    for top, name in ((1, "not flowing"), (2, "very cohesive"), (4, "cohesive"), (10, "easy-flowing")):
        if f < top:
            return name
    return "free-flowing"


def mohr_circles(sc):
    """(centre, radius) [kPa] of the unconfined yield strength circle and of the major principal
    stress circle, None where there is none. The MPS circle is summary.json's
    mps_circle_centre_kPa / mps_circle_radius_kPa; a summary without them gets it computed as
    src/ft4/yield_locus.cpp does (the circle through the pre-shear point tangent to the locus at
    or left of it)."""
    uys = num(sc.get("unconfined_yield_strength_kPa"))
    c1 = (uys / 2, uys / 2) if uys == uys and uys > 0 else None
    sm, r = num(sc.get("mps_circle_centre_kPa")), num(sc.get("mps_circle_radius_kPa"))
    if "mps_circle_centre_kPa" not in sc:
        m, c = num(sc.get("slope")), num(sc.get("cohesion_kPa"))
        sp, tp = num(sc.get("pre_shear_normal_stress_kPa")), num(sc.get("pre_shear_shear_stress_kPa"))
        sm = r = float("nan")
        if m > 0 and abs(tp) <= c + m * sp:
            phi = np.arctan(m)
            s, k = np.sin(phi), np.cos(phi)
            b = sp + s * c * k
            disc = max(b * b - k * k * (sp * sp + tp * tp - c * c * k * k), 0.0)
            sm = (b - np.sqrt(disc)) / (k * k)
            r = sm * s + c * k
    c2 = (sm, r) if sm == sm and r == r and r > 0 else None
    return c1, c2


def circle(ax, centre, radius, **kw):
    t = np.linspace(0, np.pi, 181)
    ax.plot(centre + radius * np.cos(t), radius * np.sin(t), **kw)


def compressibility_plot(ax, c):
    """Compressibility % against normal stress as the FT4 software plots it, bulk density on the
    right axis; steps whose hold ended before the bed was steady drawn hollow."""
    steps = c.get("steps") or []
    x = np.array([num(p.get("normal_stress_kPa")) for p in steps])
    y = np.array([num(p.get("compressibility_pct")) for p in steps])
    rho = np.array([num(p.get("bulk_density_kg_per_m3")) for p in steps])
    steady = np.array([p.get("steady", True) is not False for p in steps], dtype=bool)
    ax.plot(x, y, "-", color="C0", lw=1.2)
    ax.plot(x[steady], y[steady], "o", color="C0", label="compressibility")
    if (~steady).any():
        ax.plot(x[~steady], y[~steady], "o", mfc="white", color="C0", label="hold ended before steady")
    ax.set_xlabel("applied normal stress [kPa]")
    ax.set_ylabel("compressibility [%]")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    a2 = ax.twinx()
    a2.plot(x, rho, "s--", color="C1", ms=4, lw=0.8, label="bulk density")
    a2.set_ylabel("bulk density [kg/m³]", color="C1")
    a2.tick_params(axis="y", colors="C1")
    ax.set_zorder(a2.get_zorder() + 1)  # the compressibility points over the density curve
    ax.patch.set_visible(False)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = a2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="lower right")


def yield_locus_plot(ax, sc):
    """The failure points, the pre-shear point, the fitted locus, the two Mohr circles and the
    effective yield locus; equal scales on both axes, so that the circles are circles."""
    pts = sc.get("points") or []
    sx = [num(p.get("normal_stress_kPa")) for p in pts]
    tx = [num(p.get("shear_stress_kPa")) for p in pts]
    sp, tp = num(sc.get("pre_shear_normal_stress_kPa")), num(sc.get("pre_shear_shear_stress_kPa"))
    c1, c2 = mohr_circles(sc)
    right = max([v for v in sx + [sp] if v == v] + [1e-9])
    if c2:
        right = max(right, c2[0] + c2[1])
    right *= 1.05
    m, c = num(sc.get("slope")), num(sc.get("cohesion_kPa"))
    if m == m and c == c:
        xs = np.array([0.0, right])
        ax.plot(xs, c + m * xs, "-", color="C0", lw=1.2, label="yield locus τ = c + σ tan φ")
    if c1:
        circle(ax, c1[0], c1[1], color="C2", lw=1.0, label="σc circle")
    if c2:
        circle(ax, c2[0], c2[1], color="C3", lw=1.0, label="σ1 circle")
        pe = num(sc.get("effective_angle_deg"))
        if pe == pe:
            ax.plot([0, right], [0, right * np.tan(np.radians(pe))], ":", color="0.4", lw=0.9,
                    label="effective yield locus")
    ax.plot(sx, tx, "o", color="C0", label="failure points")
    ax.plot([sp], [tp], "D", color="C3", ms=6, label="pre-shear (mean)")
    top = max([v for v in tx + [tp] if v == v] + [c2[1] if c2 else 0.0, c1[1] if c1 else 0.0, 1e-9]) * 1.25
    ax.set_xlim(0, right)
    ax.set_ylim(0, top)
    ax.set_xlabel("normal stress σ [kPa]")
    # Equal scales draw the circles round; a flat locus (tau range under a third of sigma's)
    # would leave a sliver of a plot, so it gets free scales and says so.
    if top >= right / 3:
        ax.set_aspect("equal", adjustable="box")
        ax.set_ylabel("shear stress τ [kPa]")
    else:
        ax.set_ylabel("shear stress τ [kPa]\n(not to the σ scale)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6, loc="best", framealpha=0.7)


def wall_friction_plot(ax, wf):
    """Wall shear stress against normal stress, the wall yield locus and the angle per point."""
    pts = wf.get("points") or []
    sx = np.array([num(p.get("normal_stress_kPa")) for p in pts])
    tx = np.array([num(p.get("shear_stress_kPa")) for p in pts])
    slope = num(wf.get("locus_slope"))
    if slope != slope:
        slope = np.tan(np.radians(num(wf.get("locus_angle_deg"))))
    adh = num(wf.get("adhesion_kPa"))
    right = 1.08 * max([v for v in sx if v == v] + [1e-9])
    if slope == slope and adh == adh:
        xs = np.array([0.0, right])
        ax.plot(xs, adh + slope * xs, "-", color="C0", lw=1.2,
                label="wall yield locus, φw = %s°" % fmt_value(wf.get("locus_angle_deg"), 3))
    ax.plot(sx, tx, "o", color="C0", label="steady sliding")
    for p, x, y in zip(pts, sx, tx):
        if p.get("wall_friction_angle_deg") is not None and x == x and y == y:
            ax.annotate("%.1f°" % p["wall_friction_angle_deg"], (x, y), textcoords="offset points", xytext=(4, -10),
                        fontsize=6)
    ax.set_xlim(0, right)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("normal stress σw [kPa]")
    ax.set_ylabel("wall shear stress τw [kPa]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")


def module_rows(name, m):
    """(quantity, value text, unit) rows of one module's table."""
    if name == "compressibility":
        steps = m.get("steps") or []
        rows = [("split height", fmt_value(m.get("initial_height_mm")), "mm"),
                ("initial bulk density", fmt_value(m.get("initial_bulk_density_kg_per_m3")), "kg/m³"),
                ("steps", str(len(steps)), "–"),
                ("steps not steady", str(sum(1 for p in steps if p.get("steady") is False)), "–")]
        if steps:
            last = steps[-1]
            at = fmt_value(last.get("normal_stress_kPa"))
            rows += [("compressibility at %s kPa" % at, fmt_value(last.get("compressibility_pct")), "%"),
                     ("bulk density at %s kPa" % at, fmt_value(last.get("bulk_density_kg_per_m3")), "kg/m³")]
        return rows
    if name == "shear_cell":
        cls = flow_class(m)
        return [("pre-shear σ, τ", "%s, %s" % (fmt_value(m.get("pre_shear_normal_stress_kPa")),
                                              fmt_value(m.get("pre_shear_shear_stress_kPa"))), "kPa"),
                ("failure points", str(len(m.get("points") or [])), "–"),
                ("cohesion c", fmt_value(m.get("cohesion_kPa")) + (" (negative)" if m.get("negative_cohesion") else ""),
                 "kPa"),
                ("angle of internal friction φ", fmt_value(m.get("angle_internal_friction_deg")), "deg"),
                ("unconfined yield strength σc", fmt_value(m.get("unconfined_yield_strength_kPa")), "kPa"),
                ("major principal stress σ1", fmt_value(m.get("major_principal_stress_kPa")), "kPa"),
                ("ffc = σ1/σc", ffc_text(m), "–"),
                ("flow class (Jenike)", cls or "n/a", ""),
                ("effective angle φe", fmt_value(m.get("effective_angle_deg")), "deg"),
                ("r² of the fit", fmt_value(m.get("r_squared")), "–")]
    rows = [("wall material", str(m.get("wall_material", "?")), ""),
            ("wall friction angle φw (locus)", fmt_value(m.get("locus_angle_deg")), "deg"),
            ("adhesion", fmt_value(m.get("adhesion_kPa")), "kPa"),
            ("r² of the fit", fmt_value(m.get("r_squared")), "–")]
    for p in (m.get("points") or [])[:6]:
        rows.append(("φw at %s kPa" % fmt_value(p.get("normal_stress_kPa")), fmt_value(p.get("wall_friction_angle_deg")),
                     "deg"))
    return rows


def style_table(tb, row_scale):
    """The report's table look: 7 pt text, rows stretched by row_scale, a bold grey header row."""
    tb.auto_set_font_size(False)
    tb.set_fontsize(7)
    tb.scale(1, row_scale)
    for (r, _), cell in tb.get_celld().items():
        if r == 0:
            cell.set_text_props(weight="bold")
            cell.set_facecolor("0.9")


def draw_module_table(ax, title, rows):
    ax.axis("off")
    tb = ax.table(cellText=[list(r) for r in rows], colLabels=["quantity", "value", "unit"], loc="upper center",
                  cellLoc="left", colLoc="left", colWidths=[0.55, 0.3, 0.15])
    style_table(tb, 1.2)
    ax.set_title(title, fontsize=9, weight="bold", loc="left")


TRACE_STYLES = {"pre-shear": "--", "shear": "-", "wall-shear": "-"}  # other phases (load, relax): dotted


def trace_plot(ax, rows):
    """Shear stress against time, a colour per step: solid for shear to failure and wall
    sliding, dashed for the pre-shear, dotted for the other phases (loading, relaxing)."""
    t = np.array([fnum(r.get("time_s")) for r in rows])
    tau = np.array([fnum(r.get("shear_stress_Pa")) for r in rows]) * 1e-3
    step = [r.get("step", "") for r in rows]
    phase = [r.get("phase", "") for r in rows]
    steps = list(dict.fromkeys(step))
    cols = dict(zip(steps, colours(len(steps))))
    segs = []
    for i in range(len(rows)):
        if not segs or (step[i], phase[i]) != segs[-1][0]:
            segs.append(((step[i], phase[i]), [i]))
        else:
            segs[-1][1].append(i)
    for (st, ph), idx in segs:
        ax.plot(t[idx], tau[idx], TRACE_STYLES.get(ph, ":"), color=cols[st], lw=0.9)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("shear stress τ [kPa]")
    ax.grid(alpha=0.3)
    if len(steps) <= 12:  # one solid line per step, whatever phase it began with
        ax.legend([matplotlib.lines.Line2D([], [], color=cols[st]) for st in steps],
                  ["step %s" % st for st in steps], fontsize=6, ncol=2)


MODULE_TITLES = {"compressibility": "Compressibility", "shear_cell": "Shear cell: yield locus and Mohr circles",
                 "wall_friction": "Wall friction"}
MODULE_PLOTS = {"compressibility": compressibility_plot, "shear_cell": yield_locus_plot,
                "wall_friction": wall_friction_plot}
MODULE_FIGURES = {"compressibility": "compressibility", "shear_cell": "yield_locus", "wall_friction": "wall_friction"}
MODULE_TRACES = {"shear_cell": "shear_trace", "wall_friction": "wall_friction_trace"}
TRACE_KEYS = {"shear_trace": "dashed: pre-shear, dotted: load, relax", "wall_friction_trace": "dotted: load"}


def module_report_json(name, m):
    """The numbers of one module as report.json holds them (those printed and plotted)."""
    if name == "compressibility":
        return {"initial_height_mm": m.get("initial_height_mm"),
                "initial_bulk_density_kg_per_m3": m.get("initial_bulk_density_kg_per_m3"),
                "steps": [{k: p.get(k) for k in ("normal_stress_kPa", "compressibility_pct", "bulk_density_kg_per_m3",
                                                 "steady")} for p in m.get("steps") or []]}
    if name == "shear_cell":
        c1, c2 = mohr_circles(m)
        j = {k: m.get(k) for k in ("pre_shear_normal_stress_kPa", "pre_shear_shear_stress_kPa", "cohesion_kPa",
                                   "angle_internal_friction_deg", "unconfined_yield_strength_kPa",
                                   "major_principal_stress_kPa", "ffc", "effective_angle_deg", "r_squared")}
        j.update({"ffc_infinite": bool(m.get("ffc_infinite")), "flow_class": flow_class(m),
                  "points": len(m.get("points") or []),
                  "uys_circle_kPa": list(c1) if c1 else None, "mps_circle_kPa": list(c2) if c2 else None})
        return j
    return {"wall_material": m.get("wall_material"), "locus_angle_deg": m.get("locus_angle_deg"),
            "adhesion_kPa": m.get("adhesion_kPa"), "r_squared": m.get("r_squared"),
            "points": [{k: p.get(k) for k in ("normal_stress_kPa", "shear_stress_kPa", "wall_friction_angle_deg")}
                       for p in m.get("points") or []]}


def report_module_run(d, out, man, s):
    """The report of a compressibility, shear cell or wall friction run: one page (title block, a
    figure and a table per module, warnings) and a figure per module, a figure per trace."""
    mods = [k for k in MODULE_KEYS if isinstance(s.get(k), dict)]
    head, conf = title_lines(d, man, s), config_summary(man.get("config"))
    preset = dict(head).get("preset")
    notes = []
    for k in mods:
        notes += ["%s: %s" % (k.replace("_", " "), n) for n in (s[k].get("notes") or [])]
    unsteady = [p for p in (s.get("compressibility") or {}).get("steps") or [] if p.get("steady") is False]
    if unsteady:
        notes.append("compressibility: the hold at %s kPa ended (maximum hold time) before the bed height was steady"
                     % ", ".join(fmt_value(p.get("normal_stress_kPa")) for p in unsteady))
    # A run of one module (every real run) also gets its trace on the page, full width.
    traces = {}
    for k in mods:
        name = MODULE_TRACES.get(k)
        traces[k] = read_csv(os.path.join(d, name + ".csv")) if name else []
    page_trace = traces[mods[0]] if len(mods) == 1 else []
    fig = plt.figure(figsize=(8.27, 11.69))
    ratios = [title_height(head, conf)] + [1.7] * len(mods) + ([1.2] if page_trace else []) + [0.7]
    gs = fig.add_gridspec(len(ratios), 2, height_ratios=ratios, hspace=0.42, wspace=0.3, left=0.08, right=0.96,
                          top=0.965, bottom=0.03)
    draw_title_block(fig.add_subplot(gs[0, :]), "rheodem FT4 report: %s" % os.path.basename(os.path.abspath(d)),
                     head, conf)
    for i, k in enumerate(mods):
        ax = fig.add_subplot(gs[1 + i, 0])
        MODULE_PLOTS[k](ax, s[k])
        ax.set_title(MODULE_TITLES[k], fontsize=9, loc="left")
        draw_module_table(fig.add_subplot(gs[1 + i, 1]), "Results", module_rows(k, s[k]))
    if page_trace:
        ax = fig.add_subplot(gs[1 + len(mods), :])
        trace_plot(ax, page_trace)
        tn = MODULE_TRACES[mods[0]]
        ax.set_title("%s.csv: shear stress against time (%s)" % (tn, TRACE_KEYS[tn]), fontsize=9, loc="left")
    warns = draw_warnings(fig.add_subplot(gs[len(ratios) - 1, :]), s, notes)
    fig.savefig(os.path.join(out, "report.pdf"), metadata={"Title": "rheodem FT4 report", "Creator": "rheodem report"})
    fig.savefig(os.path.join(out, "report.png"), dpi=110)
    plt.close(fig)
    print("  report.pdf, report.png")

    figures = []
    name = os.path.basename(os.path.abspath(d))
    for k in mods:
        fig, ax = plt.subplots(figsize=(6.5, 4.6))
        MODULE_PLOTS[k](ax, s[k])
        ax.set_title("%s: %s" % (name, MODULE_TITLES[k].lower()), fontsize=10, loc="left")
        save(fig, out, MODULE_FIGURES[k])
        figures.append(MODULE_FIGURES[k])
        trace = MODULE_TRACES.get(k)
        rows = traces[k]
        if rows:
            fig, ax = plt.subplots(figsize=(8, 4))
            trace_plot(ax, rows)
            ax.set_title("%s: %s.csv (%s)" % (name, trace, TRACE_KEYS[trace]), fontsize=10, loc="left")
            save(fig, out, trace)
            figures.append(trace)
    j = {"kind": "module run", "run": os.path.abspath(d), "preset": preset}
    for k in mods:
        j[k] = module_report_json(k, s[k])
    j["figures"] = figures
    j["warnings"] = warns
    write_report_json(out, j)
    return 0


def series_panels(axs, rows, cols):
    """Energies, contacts and wall / body loads of series.csv against time on three axes."""
    t = np.array([fnum(r["time_s"]) for r in rows])

    def col(name):
        return np.array([fnum(r[name]) for r in rows])
    a = axs[0]
    for name, lab in (("kinetic_energy_J", "kinetic ½mv²"), ("rotational_energy_J", "rotational ½Iω²")):
        if name in cols:
            y = col(name)
            a.plot(t, np.where(y > 0, y, np.nan), label=lab)  # log axis: zeros (at rest) left out
    if any(np.nanmax(col(n)) > 0 for n in ("kinetic_energy_J", "rotational_energy_J") if n in cols):
        a.set_yscale("log")
    a.set_ylabel("energy [J]")
    a.legend(fontsize=7)
    a = axs[1]
    cnames = [c for c in cols if c in ("pair_contacts", "wall_contacts") or c.endswith("_contacts")]
    for c, colr in zip(cnames, colours(len(cnames))):
        a.plot(t, col(c), label=c.replace("_", " "), color=colr)
    a.set_ylabel("contacts [–]")
    a.legend(fontsize=7)
    a = axs[2]
    loads = [c for c in cols if c.endswith("_Fz_N") or c.endswith("_F_axial_N")]
    if not loads:
        loads = [c for c in cols if c.endswith("_N")]
    for c, colr in zip(loads, colours(len(loads))):
        a.plot(t, col(c), label=c[:-2].replace("_", " "), color=colr)
    a.set_ylabel("force of the particles [N]")
    if loads:
        a.legend(fontsize=7, ncol=2 if len(loads) > 5 else 1)
    else:
        a.text(0.5, 0.5, "no wall or body in this run", ha="center", transform=a.transAxes)
    for a in axs:
        a.set_xlabel("time [s]")
        a.grid(alpha=0.3)


def report_plain_run(d, out, man):
    path = os.path.join(d, "series.csv")
    rows = read_csv(path)
    if not rows:
        raise ReportError("%s: missing or empty: a plain run's report plots series.csv (run status: %s)" % (
            path, man.get("status", "?")))
    cols = list(rows[0].keys())
    if "time_s" not in cols:
        raise ReportError("%s: no time_s column (columns: %s)" % (path, ", ".join(cols)))
    s = {}
    if os.path.exists(os.path.join(d, "summary.json")):
        s = read_json(os.path.join(d, "summary.json"))
    head, conf = title_lines(d, man, s), config_summary(man.get("config"))
    fig = plt.figure(figsize=(8.27, 11.69))
    gs = fig.add_gridspec(5, 1, height_ratios=[title_height(head, conf), 1.3, 1.3, 1.3, 0.6], hspace=0.45,
                          left=0.1, right=0.96, top=0.965, bottom=0.04)
    draw_title_block(fig.add_subplot(gs[0]), "rheodem run report: %s" % os.path.basename(os.path.abspath(d)),
                     head, conf)
    series_panels([fig.add_subplot(gs[i]) for i in (1, 2, 3)], rows, cols)
    warns = draw_warnings(fig.add_subplot(gs[4]), s)
    fig.savefig(os.path.join(out, "report.pdf"), metadata={"Title": "rheodem run report", "Creator": "rheodem report"})
    fig.savefig(os.path.join(out, "report.png"), dpi=110)
    plt.close(fig)
    print("  report.pdf, report.png")
    write_report_json(out, {"kind": "plain run", "run": os.path.abspath(d), "series_rows": len(rows),
                            "warnings": warns})
    fig, ax = plt.subplots(1, 3, figsize=(15, 4))
    series_panels(ax, rows, cols)
    fig.suptitle("%s: series.csv" % os.path.basename(os.path.abspath(d)))
    fig.tight_layout()
    save(fig, out, "series")
    return 0


def is_program_run(man, s):
    if s is not None and (s.get("traverses") or "program_preset" in s or isinstance(s.get("program"), str)):
        return True
    prog = (man.get("config") or {}).get("program") if isinstance(man.get("config"), dict) else None
    return isinstance(prog, dict) and prog.get("preset", "none") != "none"


def report_run(d, out):
    man = read_json(os.path.join(d, "manifest.json"))
    spath = os.path.join(d, "summary.json")
    s = read_json(spath) if os.path.exists(spath) else None
    if is_module_run(s):
        return report_module_run(d, out, man, s)
    if is_program_run(man, s):
        if s is None:
            raise ReportError("%s: missing: the FT4 program run has not finished (manifest status: %s)" % (
                spath, man.get("status", "?")))
        return report_program_run(d, out, man, s)
    return report_plain_run(d, out, man)


# ---------------------------------------------------------------------------------------------
# Study figures

def point_label(r):
    return ", ".join("%s=%s" % (k, v if isinstance(v, str) else fmt_level(v)) for k, v in r["factors"].items())


def level_order(rows, factor):
    """The level texts of a categorical factor in order of first appearance in results.json."""
    seen = []
    for r in rows:
        v = str(r["factors"][factor])
        if v not in seen:
            seen.append(v)
    return seen


class FactorInfo:
    """What the figures need of a factor: axis label, log axis, categorical levels."""

    def __init__(self, label, key, log, levels):
        self.label, self.key, self.log, self.levels = label, key, log, levels
        self.name = factor_name(key, label)


def study_factors(d, res):
    labels = res["factors"]
    keys = res.get("factor_keys") or labels
    plan = {}
    sp = os.path.join(d, "study.json")
    if os.path.exists(sp):
        for f in read_json(sp).get("factors", []):
            plan[f.get("label", f.get("key"))] = f
    out = {}
    for lab, key in zip(labels, keys):
        levels = level_order(res["rows"], lab) if lab in res.get("categorical", []) else None
        log = False
        if levels is None:
            p = plan.get(lab, {})
            log = bool(p.get("log", False))
            # A factorial design has no scale key: levels over two decades or more are log-spaced.
            vals = [fnum(r["factors"].get(lab)) for r in res["rows"]]
            vals = [v for v in vals if v == v]
            if not log and vals and min(vals) > 0 and max(vals) >= 100 * min(vals):
                log = True
        out[lab] = FactorInfo(lab, key, log, levels)
    return out


def factor_axis(ax, fi, values):
    """x positions of `values` on axis `ax`: the numbers themselves (log axis for a log factor),
    or, for a categorical factor, the level's index with the level texts as tick labels."""
    ax.set_xlabel(fi.name, fontsize=8)
    ax.grid(alpha=0.3)
    if fi.levels is None:
        if fi.log:
            ax.set_xscale("log")
        return [fnum(v) for v in values]
    ax.set_xticks(range(len(fi.levels)))
    ax.set_xticklabels(fi.levels, rotation=30 if len(fi.levels) > 4 else 0)
    ax.set_xlim(-0.6, len(fi.levels) - 0.4)
    return [fi.levels.index(v) if v in fi.levels else float("nan") for v in values]


def paper_figure(d, res, rows, points, colour, resp, out, fig_name="paper_figure"):
    """F(h) and T(h), mean +- SD band per design point, and the response per point (bars).
    A row may carry "_dir" (its study directory, instead of d) and "_label" (combine)."""
    curves = {p: [] for p in points}
    labels = {}
    for r in rows:
        cdir = os.path.join(r.get("_dir", d), "cases", r["case"])
        tests = test_traverses(read_json(os.path.join(cdir, "summary.json")))
        if tests:
            curves[r["point"]].append(traverse(cdir, tests[-1]))
        labels[r["point"]] = r.get("_label") or point_label(r)
    hs = [c["height_mm"] for cs in curves.values() for c in cs if len(c["height_mm"]) > 1]
    if not hs:
        return
    lo, hi = max(min(h.min() for h in hs), 0.0), min(h.max() for h in hs)
    grid = np.linspace(lo, hi, 80)
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.5), gridspec_kw={"width_ratios": [1, 1, 0.8]})
    for p in points:
        if not curves[p]:
            continue
        for k, (col, name) in enumerate((("force_N", "axial force F [N]"), ("torque_mNm", "torque T [mN m]"))):
            ys = []
            for c in curves[p]:
                order = np.argsort(c["height_mm"])
                ys.append(np.interp(grid, c["height_mm"][order], c[col][order]))
            ys = np.array(ys)
            mean, sd = ys.mean(axis=0), ys.std(axis=0, ddof=1) if len(ys) > 1 else np.zeros_like(grid)
            ax[k].plot(mean, grid, color=colour[p], label="%s (n=%d)" % (labels[p], len(ys)))
            ax[k].fill_betweenx(grid, mean - sd, mean + sd, color=colour[p], alpha=0.25, lw=0)
            ax[k].set_xlabel(name)
    ax[0].set_ylabel("blade tip height [mm]")
    ax[0].legend(fontsize=7)
    vals = {p: [r["responses"].get(resp) for r in rows if r["point"] == p and r["responses"].get(resp) is not None]
            for p in points}
    xs = np.arange(len(points))
    means = [np.mean(vals[p]) if vals[p] else np.nan for p in points]
    sds = [np.std(vals[p], ddof=1) if len(vals[p]) > 1 else 0.0 for p in points]
    ax[2].bar(xs, means, yerr=sds, capsize=4, color=[colour[p] for p in points])
    ax[2].set_xticks(xs)
    if len(points) <= 4:
        ax[2].set_xticklabels([labels[p].replace(", ", "\n") for p in points], fontsize=7)
    else:  # many points: one line each, slanted
        ax[2].set_xticklabels([labels[p] for p in points], fontsize=6, rotation=35, ha="right")
    ax[2].set_ylabel("%s (mean ± SD)" % response_name(resp))
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("%s: force and torque against blade height (mean ± SD over replicates)" % res.get("study", ""))
    save(fig, out, fig_name)


def report_study(d, out):
    res = read_json(os.path.join(d, "results.json"))
    factors, responses = res["factors"], res["responses"]
    rows = [r for r in res["rows"] if r["status"] == "complete"]
    if not rows or not responses:
        raise ReportError("%s has no complete case with responses yet" % d)
    fis = study_factors(d, res)
    resp = "flow_energy_mJ" if "flow_energy_mJ" in responses else responses[0]
    rname = response_name(resp)
    an = os.path.join(d, "analysis")
    points = sorted({r["point"] for r in rows})
    colour = dict(zip(points, colours(len(points))))

    # 1. The last test traverse of every case, overlaid.
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for r in rows:
        cdir = os.path.join(d, "cases", r["case"])
        tests = test_traverses(read_json(os.path.join(cdir, "summary.json")))
        if not tests:
            continue
        c = traverse(cdir, tests[-1])
        lab = point_label(r) if r["replicate"] == 0 else None
        ax[0].plot(c["force_N"], c["height_mm"], color=colour[r["point"]], alpha=0.8, label=lab)
        ax[1].plot(c["energy_mJ"], c["height_mm"], color=colour[r["point"]], alpha=0.8)
    ax[0].set_xlabel("axial force F [N]")
    ax[1].set_xlabel("cumulative flow energy [mJ]")
    ax[0].set_ylabel("blade tip height [mm]")
    for a in ax:
        a.grid(alpha=0.3)
    if len(points) <= 12:
        ax[0].legend(fontsize=7)
    fig.suptitle("%s: test traverse of every case" % res.get("study", ""))
    save(fig, out, "study_curves")

    # 1b. Paper style (Figures 1-5 of the reference): F and T against blade height, mean +- SD
    # over the replicates of each design point on a common height grid, and the flow energy.
    if len(points) <= 12:
        paper_figure(d, res, rows, points, colour, resp, out)

    # 2. The response against each factor, mean +- SD over the replicates; with two or more
    #    factors the points are coloured by the level of another factor (legend).
    ps = [r for r in read_csv(os.path.join(an, "point_stats.csv")) if r.get("response") == resp]
    fig, ax = plt.subplots(1, len(factors), figsize=(4.6 * len(factors), 4.0), squeeze=False)
    for j, fa in enumerate(factors):
        a = ax[0][j]
        x = factor_axis(a, fis[fa], [r.get(fa) for r in ps])
        others = [o for o in factors if o != fa and len({r.get(o) for r in ps}) <= 12]
        if others:
            ob = others[0]
            lv = list(dict.fromkeys(r.get(ob) for r in ps))
            if fis[ob].levels is None:
                lv.sort(key=fnum)
            cl = dict(zip(lv, colours(len(lv))))
            for v in lv:
                sel = [(xi, r) for xi, r in zip(x, ps) if r.get(ob) == v]
                sel.sort(key=lambda p: p[0])
                a.errorbar([p[0] for p in sel], [fnum(p[1]["mean"]) for p in sel],
                           yerr=[fnum(p[1]["sd"]) for p in sel], fmt="o-", capsize=3, color=cl[v], lw=0.8,
                           label=v if fis[ob].levels is not None else fmt_level(fnum(v)))
            a.legend(title=fis[ob].label, fontsize=7, title_fontsize=7, loc="best")
        else:
            a.errorbar(x, [fnum(r["mean"]) for r in ps], yerr=[fnum(r["sd"]) for r in ps], fmt="o", capsize=3)
    ax[0][0].set_ylabel("%s\n(mean ± SD over replicates)" % rname)
    fig.tight_layout()
    save(fig, out, "response_vs_factors")

    # 3. Main effects and two-factor interactions (factorial designs: level_means.csv).
    lm = [r for r in read_csv(os.path.join(an, "level_means.csv")) if r.get("response") == resp]
    main = [r for r in lm if not r["factor_b"]]
    if main:
        fig, ax = plt.subplots(1, len(factors), figsize=(4.3 * len(factors), 3.8), squeeze=False, sharey=True)
        for j, fa in enumerate(factors):
            mine = [r for r in main if r["factor_a"] == fa]
            x = factor_axis(ax[0][j], fis[fa], [r["level_a"] for r in mine])
            m = sorted(zip(x, (fnum(r["mean"]) for r in mine)))
            if m and fis[fa].levels is not None:  # a bar per level
                ax[0][j].bar([a for a, _ in m], [b for _, b in m], width=0.6, color="C0", alpha=0.8)
            elif m:
                ax[0][j].plot([a for a, _ in m], [b for _, b in m], "o-")
        ax[0][0].set_ylabel("mean %s" % rname)
        fig.suptitle("main effects")
        fig.tight_layout()
        save(fig, out, "main_effects")
    pairs = sorted({(r["factor_a"], r["factor_b"]) for r in lm if r["factor_b"]})
    if pairs:
        fig, ax = plt.subplots(1, len(pairs), figsize=(4.6 * len(pairs), 3.9), squeeze=False)
        for j, (fa, fb) in enumerate(pairs):
            cell = [r for r in lm if r["factor_a"] == fa and r["factor_b"] == fb]
            x = factor_axis(ax[0][j], fis[fa], [r["level_a"] for r in cell])
            cat = fis[fb].levels is not None
            lbs = fis[fb].levels if cat else sorted({fnum(r["level_b"]) for r in cell})
            for lb, colr in zip(lbs, colours(len(lbs))):
                same = (lambda r: r["level_b"] == lb) if cat else (lambda r: fnum(r["level_b"]) == lb)
                m = sorted((xa, fnum(r["mean"])) for xa, r in zip(x, cell) if same(r))
                ax[0][j].plot([a for a, _ in m], [b for _, b in m], "o-", color=colr,
                              label=lb if cat else fmt_level(lb))
            ax[0][j].legend(title=fis[fb].label, fontsize=7, title_fontsize=7, loc="best")
            ax[0][j].set_ylabel("mean %s" % rname, fontsize=8)
        fig.suptitle("two-factor interactions")
        fig.tight_layout()
        save(fig, out, "interactions")

    # 4. Pareto chart of the effects: pareto_effects for the main response, and
    #    pareto_effects_<response> for each other one (SE, CBD, bed height, ...).
    all_eff = read_csv(os.path.join(an, "effects.csv"))
    for r_name in [resp] + [x for x in responses if x != resp]:
        eff = [r for r in all_eff if r.get("response") == r_name]
        if not eff:
            continue
        eff.sort(key=lambda r: -abs(fnum(r["effect"])))
        v = [fnum(r["effect"]) for r in eff]
        scale = max([abs(r["responses"].get(r_name) or 0.0) for r in rows] + [1e-300])
        if r_name != resp and not any(abs(x) > 1e-9 * scale for x in v):
            continue  # a response the factors do not move (e.g. the bed mass of a fill by count)
        fig, ax = plt.subplots(figsize=(6.5, 0.5 * len(eff) + 1.6))
        # With residual degrees of freedom (analyze's t test): error bars of 2 SE, and the bars
        # of effects not significant at 5 % drawn faded.
        se = [fnum(r.get("effect_se", "")) for r in eff]
        pv = [fnum(r.get("p", "")) for r in eff]
        tested = all(x == x for x in se)  # no NaN
        cl = ["C0" if x >= 0 else "C3" for x in v]
        alpha = [1.0 if not tested or p < 0.05 else 0.35 for p in pv]
        for i in range(len(eff)):
            ax.barh(i, abs(v[i]), color=cl[i], alpha=alpha[i],
                    xerr=2 * se[i] if tested else None, capsize=3 if tested else 0)
        ax.set_yticks(range(len(eff)))
        ax.set_yticklabels([r["term"] for r in eff])
        ax.invert_yaxis()
        ax.set_xlabel("|effect| on %s, low → high level\n(blue: increases it, red: decreases it)"
                      % response_name(r_name))
        if tested:
            ax.set_title("error bars ± 2 SE (residual, dof %s); faded: p ≥ 0.05" % eff[0].get("dof", "?"),
                         fontsize=8)
        ax.grid(alpha=0.3, axis="x")
        save(fig, out, "pareto_effects" if r_name == resp else "pareto_effects_" + r_name)

    # 5. PCA biplot: scores of the cases and loadings of the variables on PC1-PC2.
    sc = read_csv(os.path.join(an, "pca_scores.csv"))
    ld = read_csv(os.path.join(an, "pca_loadings.csv"))
    var = read_csv(os.path.join(an, "pca_variance.csv"))
    if sc and ld and "PC2" in sc[0]:
        fig, ax = plt.subplots(figsize=(6, 5.5))
        x = np.array([fnum(r["PC1"]) for r in sc])
        y = np.array([fnum(r["PC2"]) for r in sc])
        ax.scatter(x, y, s=18, color="0.5")
        scale = 0.9 * max(np.abs(x).max(), np.abs(y).max(), 1e-12)
        for r in ld:
            lx, ly = fnum(r["PC1"]) * scale, fnum(r["PC2"]) * scale
            ax.annotate("", xy=(lx, ly), xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="C3"))
            ax.text(lx * 1.08, ly * 1.08, r["variable"], color="C3", fontsize=8)
        ex = [100 * fnum(r["explained"]) for r in var]
        ax.set_xlabel("PC1 (%.1f%% of the variance)" % ex[0])
        ax.set_ylabel("PC2 (%.1f%% of the variance)" % ex[1])
        ax.axhline(0, color="0.8", lw=0.8)
        ax.axvline(0, color="0.8", lw=0.8)
        # Square limits that hold the scores and the arrows: with a degenerate PC2 (e.g. two cases)
        # autoscaling would zoom onto scores that all lie on PC1 and put the arrows off the axes.
        lim = 1.25 * scale / 0.9
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_title("PCA biplot (standardised factors and responses)")
        save(fig, out, "pca_biplot")
    write_report_json(out, {"kind": "study", "study": res.get("study", ""), "response": resp,
                            "factors": [{"label": f.label, "key": f.key, "axis": f.name, "log": f.log,
                                         "categorical": f.levels is not None} for f in fis.values()]})
    return 0


def combine(specs, out, title):
    """One paper-style figure of design points taken from several studies. Each spec is
    DIR[:P,P...][@LABEL]: the study directory, the design points to take (all if none) and
    text added to their labels (for a factor the study held fixed, e.g. k=1e5)."""
    rows, points = [], []
    for si, spec in enumerate(specs):
        extra = ""
        if "@" in spec:
            spec, extra = spec.split("@", 1)
        sel = None
        if ":" in spec:
            spec, pts = spec.rsplit(":", 1)
            sel = {int(p) for p in pts.split(",") if p}
        res = read_json(os.path.join(spec, "results.json"))
        for r in res["rows"]:
            if r["status"] != "complete" or (sel is not None and r["point"] not in sel):
                continue
            r2 = dict(r)
            r2["_dir"] = spec
            r2["point"] = (si, r["point"])
            label = point_label(r)
            r2["_label"] = "%s, %s" % (extra, label) if extra else label
            rows.append(r2)
            if r2["point"] not in points:
                points.append(r2["point"])
    if not rows:
        raise ReportError("no complete case in %s" % " ".join(specs))
    colour = dict(zip(points, colours(len(points))))
    paper_figure(None, {"study": title}, rows, points, colour, "flow_energy_mJ", out)
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", nargs="+", help="run or study directory; combine: DIR[:P,P][@LABEL] ...")
    ap.add_argument("--kind", choices=("run", "study", "combine"), required=True)
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("--title", default="combined studies", help="combine: the figure title")
    a = ap.parse_args()
    if a.kind != "combine" and len(a.dir) != 1:
        ap.error("--kind %s takes one directory" % a.kind)
    try:
        os.makedirs(a.out, exist_ok=True)
        print("report: writing to %s" % a.out)
        if a.kind == "combine":
            return combine(a.dir, a.out, a.title)
        return report_run(a.dir[0], a.out) if a.kind == "run" else report_study(a.dir[0], a.out)
    except ReportError as e:
        sys.stderr.write("report.py: %s\n" % e)
        return 2
    except OSError as e:
        sys.stderr.write("report.py: %s\n" % e)
        return 2


if __name__ == "__main__":
    sys.exit(main())
