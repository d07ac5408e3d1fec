#!/usr/bin/python3
"""check_vtk.py: checks the ParaView files of a rheodem run directory without ParaView.

    /usr/bin/python3 tests/check_vtk.py RUN_DIR [--expect NAME ...]

Every NAME.pvd of RUN_DIR: well-formed XML of type Collection whose DataSets list existing files
at strictly increasing times (no frame twice). Every .vtp listed: well-formed PolyData XML;
each DataArray decodes (VTK "binary": base64 of a UInt32 byte count and the raw little-endian
values; or ASCII) to the size its element implies (points x 3, one tuple per point or per cell,
NumberOfTuples for field data, a 0-terminated entry per string); Verts/Polys connectivity and
offsets consistent and within the points; particle and clump files with one vertex cell per
point; mesh files whose per-triangle force sums to their body_force to rounding. With
series.csv, the frame times lie within its time_s range (one clock for every phase).
--expect NAME: NAME.pvd must exist and list at least two frames (or one for the walls).
Exit 0 when all holds; 1 with one line per problem otherwise.
"""

import base64
import csv
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

DTYPES = {"Float64": "<f8", "Float32": "<f4", "Int32": "<i4", "Int64": "<i8", "UInt8": "<u1",
          "UInt32": "<u4", "UInt64": "<u8", "Int8": "<i1"}

problems = []


def problem(msg):
    problems.append(msg)


def decode(arr, where):
    """The values of a DataArray as a flat numpy array (strings: a list of str)."""
    typ, fmt = arr.get("type"), arr.get("format")
    text = (arr.text or "").strip()
    if typ == "String":
        if fmt != "ascii":
            problem(f"{where}: string array '{arr.get('Name')}' not ascii")
            return []
        codes = [int(c) for c in text.split()]
        out, cur = [], []
        for c in codes:
            if c == 0:
                out.append(bytes(cur).decode("utf-8"))
                cur = []
            else:
                cur.append(c)
        if cur:
            problem(f"{where}: string array '{arr.get('Name')}' not 0-terminated")
        return out
    if typ not in DTYPES:
        problem(f"{where}: array '{arr.get('Name')}' of unknown type {typ}")
        return np.zeros(0)
    if fmt == "ascii":
        return np.array([float(v) for v in text.split()]) if text else np.zeros(0)
    if fmt != "binary":
        problem(f"{where}: array '{arr.get('Name')}' of format {fmt}")
        return np.zeros(0)
    raw = base64.b64decode(text)
    nbytes = int(np.frombuffer(raw[:4], "<u4")[0])
    if nbytes != len(raw) - 4:
        problem(f"{where}: array '{arr.get('Name')}': header says {nbytes} bytes, {len(raw) - 4} follow")
    return np.frombuffer(raw[4:4 + nbytes], DTYPES[typ])


def arrays(parent, where):
    out = {}
    if parent is None:
        return out
    for arr in parent.findall("DataArray"):
        out[arr.get("Name")] = (arr, decode(arr, where))
    return out


def check_cells(piece, tag, n_points, where):
    el = piece.find(tag)
    n = int(piece.get(f"NumberOf{tag}", "0"))
    if el is None:
        if n:
            problem(f"{where}: NumberOf{tag} = {n} but no <{tag}>")
        return n
    a = arrays(el, where)
    if "connectivity" not in a or "offsets" not in a:
        problem(f"{where}: <{tag}> without connectivity or offsets")
        return n
    conn, offs = a["connectivity"][1], a["offsets"][1]
    if len(offs) != n:
        problem(f"{where}: {len(offs)} {tag} offsets for NumberOf{tag} = {n}")
    if len(offs) and (np.any(np.diff(offs) <= 0) or offs[-1] != len(conn) or offs[0] <= 0):
        problem(f"{where}: {tag} offsets not increasing to the connectivity's length {len(conn)}")
    if len(conn) and (conn.min() < 0 or conn.max() >= n_points):
        problem(f"{where}: {tag} connectivity outside the {n_points} points")
    return n


def check_vtp(path, kind):
    where = path
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        problem(f"{where}: not well-formed XML: {e}")
        return
    if root.tag != "VTKFile" or root.get("type") != "PolyData":
        problem(f"{where}: not a VTKFile of type PolyData")
        return
    poly = root.find("PolyData")
    pieces = poly.findall("Piece") if poly is not None else []
    if len(pieces) != 1:
        problem(f"{where}: {len(pieces)} pieces, 1 expected")
        return
    piece = pieces[0]
    field = arrays(poly.find("FieldData"), where)
    for name, (el, v) in field.items():
        tuples = int(el.get("NumberOfTuples", "-1"))
        comps = 1 if el.get("type") == "String" else int(el.get("NumberOfComponents", "1"))
        if len(v) != tuples * comps:
            problem(f"{where}: field data '{name}' has {len(v)} values for {tuples} x {comps}")
    n_points = int(piece.get("NumberOfPoints"))
    pts = arrays(piece.find("Points"), where)
    if len(pts) != 1 or len(next(iter(pts.values()))[1]) != 3 * n_points:
        problem(f"{where}: Points is not one array of 3 x {n_points} values")
    n_cells = sum(check_cells(piece, tag, n_points, where) for tag in ("Verts", "Lines", "Strips", "Polys"))
    point_data = arrays(piece.find("PointData"), where)
    cell_data = arrays(piece.find("CellData"), where)
    for data, count, what in ((point_data, n_points, "point"), (cell_data, n_cells, "cell")):
        for name, (el, v) in data.items():
            comps = int(el.get("NumberOfComponents", "1"))
            if len(v) != comps * count:
                problem(f"{where}: {what} data '{name}' has {len(v)} values for {count} x {comps}")
    if kind in ("particles", "clumps"):
        if int(piece.get("NumberOfVerts")) != n_points:
            problem(f"{where}: NumberOfVerts = {piece.get('NumberOfVerts')}, NumberOfPoints = {n_points}")
        want = ["velocity", "speed", "angular_velocity", "material", "id"]
        if kind == "particles":
            want += ["radius", "diameter", "mass", "force", "torque", "body", "contacts"]
        for name in want:
            if name not in point_data:
                problem(f"{where}: no point data '{name}'")
        if kind == "particles" and "material_names" in field and len(point_data.get("material", (0, []))[1]):
            if point_data["material"][1].max() >= len(field["material_names"][1]):
                problem(f"{where}: a material index outside material_names")
    if "force" in cell_data and "body_force" in field:
        total = cell_data["force"][1].reshape(-1, 3).sum(axis=0)
        body = np.asarray(field["body_force"][1], float)
        scale = np.abs(cell_data["force"][1]).sum() + 1e-300
        if np.any(np.abs(total - body) > 1e-9 * scale + 1e-300):
            problem(f"{where}: triangle forces sum to {total}, body_force is {body}")
        if "contacts" in cell_data and "body_contacts" in field:
            if cell_data["contacts"][1].sum() != field["body_contacts"][1][0]:
                problem(f"{where}: triangle contacts sum to {cell_data['contacts'][1].sum()}, "
                        f"body_contacts is {field['body_contacts'][1][0]}")


def series_range(run):
    path = os.path.join(run, "series.csv")
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    if not rows or "time_s" not in rows[0]:
        return None
    k = rows[0].index("time_s")
    times = [float(r[k]) for r in rows[1:] if len(r) > k]
    return (min(times), max(times)) if times else None


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    run = argv[1]
    expect = [argv[i + 1] for i in range(2, len(argv) - 1) if argv[i] == "--expect"]
    trange = series_range(run)
    pvds = sorted(f for f in os.listdir(run) if f.endswith(".pvd"))
    for name in expect:
        if name + ".pvd" not in pvds:
            problem(f"{run}: no {name}.pvd")
    frames = 0
    for pvd in pvds:
        where = os.path.join(run, pvd)
        try:
            root = ET.parse(where).getroot()
        except ET.ParseError as e:
            problem(f"{where}: not well-formed XML: {e}")
            continue
        sets = root.findall("./Collection/DataSet") if root.get("type") == "Collection" else None
        if sets is None:
            problem(f"{where}: not a VTKFile of type Collection")
            continue
        times = [float(d.get("timestep")) for d in sets]
        files = [d.get("file") for d in sets]
        if any(b <= a for a, b in zip(times, times[1:])):
            problem(f"{where}: times not strictly increasing")
        if len(set(files)) != len(files):
            problem(f"{where}: a file listed twice")
        stem = pvd[:-4]
        if stem in expect and len(sets) < (1 if stem in ("vessel", "walls") else 2):
            problem(f"{where}: {len(sets)} frames")
        if trange and stem not in ("vessel", "walls") and times:
            dt_slack = 1e-3 * (trange[1] - trange[0]) + 1e-9
            if times[0] < -1e-12 or times[-1] > trange[1] + dt_slack:
                problem(f"{where}: frame times {times[0]}..{times[-1]} outside series.csv's 0..{trange[1]}")
        kind = "particles" if stem == "particles" else "clumps" if stem == "clumps" else "mesh"
        for f in files:
            path = os.path.join(run, f)
            if not os.path.exists(path):
                problem(f"{where}: lists {f}, which does not exist")
                continue
            check_vtp(path, kind)
            frames += 1
    for p in problems:
        print("check_vtk:", p)
    print(f"check_vtk: {len(pvds)} collections, {frames} files, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
