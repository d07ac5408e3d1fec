# paraview_state.py: opens a rheodem run directory in ParaView in one step (docs/paraview.md).
#
#   cd RUN && paraview --script=/path/to/rheodem/scripts/paraview_state.py
#   RHEODEM_RUN=RUN paraview --script=.../paraview_state.py
#   pvpython .../paraview_state.py RUN            (then SaveState or screenshots from the shell)
#
# or File > Load State... on this file in ParaView 5.9 and later (the run directory is then
# RHEODEM_RUN, else the current directory). It loads every NAME.pvd of the run:
#   particles  Point Gaussian spheres of their own radius (array radius, m), coloured by speed (m/s);
#   clumps     small points at the clumps' centres of mass, hidden (the members are particles);
#   blade and other mesh bodies  surfaces coloured by force_magnitude (N, per triangle);
#   vessel (or walls; a mesh vessel too)  a translucent grey surface;
# and sets the animation to the frames' times (seconds of simulated time).
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
                             PVDReader, Render, ResetCamera, Show)


def run_directory():
    if len(sys.argv) > 1 and os.path.isdir(sys.argv[1]):
        return sys.argv[1]
    return os.environ.get("RHEODEM_RUN", os.getcwd())


def main():
    run = os.path.abspath(run_directory())
    names = sorted(f[:-4] for f in os.listdir(run) if f.endswith(".pvd"))
    if "particles" not in names:
        raise SystemExit(f"paraview_state.py: {run} has no particles.pvd (a run with output.vtk_interval > 0?)")
    view = GetActiveViewOrCreate("RenderView")
    coloured = []  # representations whose colour range is set from the frames below
    for name in names:
        reader = PVDReader(registrationName=name, FileName=os.path.join(run, name + ".pvd"))
        shown = Show(reader, view)
        if name == "particles":
            shown.SetRepresentationType("Point Gaussian")
            shown.ShaderPreset = "Sphere"
            shown.ScaleByArray = 1
            shown.SetScaleArray = ["POINTS", "radius"]
            shown.UseScaleFunction = 0  # the radius array as the sphere radius, in metres
            shown.GaussianRadius = 1.0
            ColorBy(shown, ("POINTS", "speed"))
            coloured.append(shown)
            shown.SetScalarBarVisibility(view, True)
            GetColorTransferFunction("speed").ApplyPreset("Viridis (matplotlib)", True)
        elif name == "clumps":
            shown.SetRepresentationType("Points")
            shown.Visibility = 0
        elif name.startswith(("vessel", "walls")):  # the walls' file, or a mesh vessel
            shown.SetRepresentationType("Surface")
            ColorBy(shown, None)
            shown.AmbientColor = [0.7, 0.7, 0.7]
            shown.DiffuseColor = [0.7, 0.7, 0.7]
            shown.Opacity = 0.25
        else:  # a mesh body: the blade
            shown.SetRepresentationType("Surface")
            ColorBy(shown, ("CELLS", "force_magnitude"))
            coloured.append(shown)
            shown.SetScalarBarVisibility(view, True)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    # Colour ranges over the whole run, not the first frame (at rest: all zero): from up to 21
    # frames spread over it.
    times = list(scene.TimeKeeper.TimestepValues)
    if times:
        for t in times[::max(1, len(times) // 20)] + [times[-1]]:
            scene.AnimationTime = t
            for shown in coloured:
                shown.RescaleTransferFunctionToDataRange(True, False)  # extend the range
        scene.AnimationTime = times[0]
    ResetCamera(view)
    Render(view)


main()
