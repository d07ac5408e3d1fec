#!/usr/bin/python3
"""check_paraview_state.py: runs scripts/paraview_state.py on a run directory against a stand-in
for ParaView's paraview.simple module (ParaView is not installed where the tests run) and checks
what it asks ParaView to do: every NAME.pvd of the run opened; particles as Point Gaussian scaled
by their radius array and coloured by speed; mesh bodies coloured by force_magnitude per cell;
the vessel translucent.

    /usr/bin/python3 tests/check_paraview_state.py SCRIPT RUN_DIR

This checks the script's logic and the names it uses against the files; the property names
themselves were checked once in ParaView 5.11 (Debian 12 python3-paraview, pvbatch under
xvfb-run: docs/paraview.md), which this stand-in cannot do.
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


class Scene:
    """GetAnimationScene(): the frames' times and the animation time the script sets."""

    def __init__(self):
        self.TimeKeeper = types.SimpleNamespace(TimestepValues=[0.0, 0.01, 0.02])
        self.AnimationTime = None
        self.times_set = []

    def __setattr__(self, k, v):
        if k == "AnimationTime" and v is not None:
            self.times_set.append(v)
        object.__setattr__(self, k, v)

    def UpdateAnimationUsingDataTimeSteps(self):
        pass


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
    scene = Scene()
    simple.GetAnimationScene = lambda: scene
    for f in ("GetActiveViewOrCreate", "GetColorTransferFunction", "Render", "ResetCamera"):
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
            p.props.get("SetScaleArray") != ["POINTS", "radius"] or colored.get(id(p)) != ("POINTS", "speed"):
        problems.append("particles are not Point Gaussian scaled by radius coloured by speed")
    for name, d in shown.items():
        walls = name.startswith(("vessel", "walls"))
        if walls and not d.props.get("Opacity", 1) < 1:
            problems.append(f"{name} is not translucent")
        if not walls and name not in ("particles", "clumps") and colored.get(id(d)) != ("CELLS", "force_magnitude"):
            problems.append(f"{name} is not coloured by force_magnitude")
    # Colour ranges from frames over the whole run (the first frame is at rest), then back to it.
    if scene.times_set[:1] != [0.0] or 0.02 not in scene.times_set or scene.AnimationTime != 0.0:
        problems.append(f"colour ranges not taken over the run's frames (times set: {scene.times_set})")
    rescaled = [d for d in shown.values() if any(c[0] == "RescaleTransferFunctionToDataRange" for c in d.calls)]
    if p is not None and p not in rescaled:
        problems.append("the particles' colour range is never set")
    for msg in problems:
        print("check_paraview_state:", msg)
    print(f"check_paraview_state: {len(readers)} series opened, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
