# paraview_snapshot.py: PNG pictures of a rheodem run directory without the ParaView window,
# with the scene of scripts/paraview_state.py (particles as spheres coloured by speed, the blade
# coloured by the force on each triangle, the vessel translucent). docs/paraview.md.
#
#   pvbatch scripts/paraview_snapshot.py RUN [-o PREFIX] [--frames N] [--size W H]
#   xvfb-run -a pvbatch scripts/paraview_snapshot.py RUN ...     (a machine without a display)
#
# Writes PREFIX_NNN.png (default RUN/snapshot_NNN.png) at N times spread evenly over the run's
# frames (default 4: the first, the last and two between), and prints each file with its
# simulated time and what the scene holds (points, cells and arrays of each series).
import argparse
import os
import runpy
import sys

parser = argparse.ArgumentParser(prog="paraview_snapshot.py")
parser.add_argument("run")
parser.add_argument("-o", "--out", default=None, help="file prefix (default RUN/snapshot)")
parser.add_argument("--frames", type=int, default=4)
parser.add_argument("--size", type=int, nargs=2, default=[900, 700])
args = parser.parse_args()
if args.frames < 1:
    sys.exit("paraview_snapshot.py: --frames must be at least 1")

here = os.path.dirname(os.path.abspath(__file__))
sys.argv = [os.path.join(here, "paraview_state.py"), args.run]
runpy.run_path(sys.argv[0], run_name="__main__")

from paraview.simple import FindSource, GetActiveViewOrCreate, GetAnimationScene, GetSources, Render, SaveScreenshot  # noqa: E402

scene = GetAnimationScene()
times = list(scene.TimeKeeper.TimestepValues)
picks = [times[round(k * (len(times) - 1) / max(1, args.frames - 1))] for k in range(args.frames)] if times else [0.0]
for (name, _), src in sorted(GetSources().items()):
    src.UpdatePipeline(picks[-1])
    info = src.GetDataInformation()
    print(f"{name}: {info.GetNumberOfPoints()} points, {info.GetNumberOfCells()} cells; point arrays "
          f"{sorted(src.PointData.keys())}, cell arrays {sorted(src.CellData.keys())}")
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = args.size
view.ResetCamera()
# An oblique view from the side and a little above (z up), fitted to the scene.
fp = list(view.CameraFocalPoint)
dist = sum((a - b) ** 2 for a, b in zip(view.CameraPosition, fp)) ** 0.5
view.CameraPosition = [fp[0] + 0.6 * dist, fp[1] - 0.6 * dist, fp[2] + 0.3 * dist]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
prefix = args.out or os.path.join(args.run, "snapshot")
for k, t in enumerate(picks):
    scene.AnimationTime = t
    Render(view)
    path = f"{prefix}_{k:03d}.png"
    SaveScreenshot(path, view, ImageResolution=args.size)
    print(f"{path}: t = {t:.6g} s")
