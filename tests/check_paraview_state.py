#!/usr/bin/python3
"""check_paraview_state.py: runs scripts/paraview_state.py on a run directory against a stand-in
for ParaView's paraview.simple module (ParaView is not installed where the tests run) and checks
what it asks ParaView to do: every NAME.pvd of the run opened; particles as Point Gaussian scaled
by their radius array and coloured by speed; mesh bodies coloured by force_magnitude per cell;
the vessel translucent.

    /usr/bin/python3 tests/check_paraview_state.py SCRIPT RUN_DIR

This checks the script's logic and the names it uses against the files, not ParaView itself.
"""

import os
import runpy
import sys
import types


class Proxy:
    def __init__(self, kind, **kw):
        self.__dict__["kind"] = kind
        self.__dict__["props"] = dict(kw)
        self.__dict__["calls"] = []

    def __setattr__(self, k, v):
        self.props[k] = v

    def __getattr__(self, k):
        def call(*a, **kw):
            self.calls.append((k, a))
            if k == "SetRepresentationType":
                self.props["Representation"] = a[0]
        return call


def main(script, run):
    readers, shown = [], {}
    colored = {}
    simple = types.ModuleType("paraview.simple")

    def PVDReader(registrationName, FileName):
        assert os.path.exists(FileName), FileName
        r = Proxy("reader", name=registrationName, file=FileName)
        readers.append(r)
        return r

    def Show(reader, view):
        d = Proxy("display")
        shown[reader.props["name"]] = d
        return d

    def ColorBy(display, what):
        colored[id(display)] = what

    simple.PVDReader = PVDReader
    simple.Show = Show
    simple.ColorBy = ColorBy
    for f in ("GetActiveViewOrCreate", "GetAnimationScene", "GetColorTransferFunction", "Render", "ResetCamera"):
        setattr(simple, f, lambda *a, **kw: Proxy("other"))
    pkg = types.ModuleType("paraview")
    pkg.simple = simple
    sys.modules["paraview"] = pkg
    sys.modules["paraview.simple"] = simple
    sys.argv = [script, run]
    runpy.run_path(script, run_name="__main__")

    pvds = sorted(f[:-4] for f in os.listdir(run) if f.endswith(".pvd"))
    problems = []
    if sorted(r.props["name"] for r in readers) != pvds:
        problems.append(f"opened {[r.props['name'] for r in readers]}, the run has {pvds}")
    p = shown.get("particles")
    if p is None or p.props.get("Representation") != "Point Gaussian" or \
            p.props.get("ScaleArray") != ["POINTS", "radius"] or colored.get(id(p)) != ("POINTS", "speed"):
        problems.append("particles are not Point Gaussian scaled by radius coloured by speed")
    for name, d in shown.items():
        walls = name.startswith(("vessel", "walls"))
        if walls and not d.props.get("Opacity", 1) < 1:
            problems.append(f"{name} is not translucent")
        if not walls and name not in ("particles", "clumps") and colored.get(id(d)) != ("CELLS", "force_magnitude"):
            problems.append(f"{name} is not coloured by force_magnitude")
    for msg in problems:
        print("check_paraview_state:", msg)
    print(f"check_paraview_state: {len(readers)} series opened, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
