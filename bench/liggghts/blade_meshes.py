"""blade_meshes.py: the generated 23.5 mm blade at three resolutions of the same shape, written
by `rheodem blade`, shared by bench/liggghts/compare-test.py (forces) and bench/compare_liggghts.py
(speed), so both compare the same meshes."""
import os
import subprocess

# name -> (radial, chord, circumferential segments); "builtin" is the case's own blade (7,000).
BLADES = {
    "coarse": (24, 3, 24),     # 1,528 triangles
    "medium": (50, 6, 40),     # 4,064 triangles
    "fine": (90, 9, 48),       # 7,816 triangles
}


def blade_stl(exe, out, name, quiet=False):
    """OUT/meshes/NAME.stl for a name of BLADES (written by `exe blade` if missing, in mm)."""
    stl = os.path.join(out, "meshes", f"{name}.stl")
    if not os.path.exists(stl):
        os.makedirs(os.path.dirname(stl), exist_ok=True)
        r, c, s = BLADES[name]
        subprocess.check_call([exe, "blade", "--diameter", "23.5", "--radial-segments", str(r),
                               "--chord-segments", str(c), "--circumferential-segments", str(s), "-o", stl],
                              stdout=subprocess.DEVNULL if quiet else None)
    return stl
