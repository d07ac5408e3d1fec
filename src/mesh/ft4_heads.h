// ft4_heads.h: the heads of the FT4 modules as closed triangle meshes (docs/ft4.md section 12,
// docs/mesh.md "FT4 heads"): the vented piston and the wall friction head (flat discs) and the
// shear head (a disc with radial vanes under it).
//
// Conventions, in the head's own frame, metres: the axis is +z and the LOWEST point of the head
// is at z = 0, so the z of the body's position is the height of the face that touches the powder
// (the piston face, the wall coupon, the vane tips); discs are inscribed polygons of `segments`
// sides (vertices at the radius R, so the body's largest radius about its axis is exactly R).
// Each part is a closed, outward-oriented shell; the vanes reach into the disc (buried faces are
// never reached from outside, as with the blade's plates and hub).
//
// The piston's vents are not modelled: without air they change nothing in DEM. The FT4's head
// geometries are not published; every default is an unverified value (docs/ft4.md section 12).
#pragma once

#include "mesh/triangle_mesh.h"

namespace rheo {

// A flat disc of diameter d and thickness t: the piston and the wall friction head.
TriangleMesh generate_disc_head(double diameter, double thickness, int segments = 64);

struct ShearHeadParams {
    double diameter = 0.024;        // [m] of the disc and of the vanes' outer ends
    double disc_thickness = 2e-3;   // [m]
    int vanes = 18;                 // radial vanes, equally spaced (the first along +x)
    double vane_height = 5e-3;      // [m] below the disc face (10/48 of the diameter: the 48 mm mesh)
    double vane_thickness = 0.5e-3; // [m]
    double vane_inner_radius = 1.5e-3;  // [m] where the vanes start
    int segments = 64;              // sides of the disc polygon
};

// Throws InputError ("shear head: ...") for parameters that give no head.
void validate_shear_head(const ShearHeadParams& p);
// Disc from z = vane_height to vane_height + disc_thickness, vanes from z = 0 into the disc.
TriangleMesh generate_shear_head(const ShearHeadParams& p);

}  // namespace rheo
