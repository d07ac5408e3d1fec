// blade.h: the FT4 twisted two-bladed impeller as a closed triangle mesh, from parameters.
//
// Design note. Conventions (also in docs/mesh.md), all in the blade's own frame, metres:
//   * the blade axis is +z; the LOWEST point of the blade, the lower edge of the tips, is at
//     z = 0, so the z of the blade body's position is the "blade tip height";
//   * arm 0 lies along +x; at radius r its plate cross-section in the plane x = r is a
//     chord x thickness rectangle centred on the radial line (y = 0, z = z_c), chord direction
//     d = (0, cos th, sin th) and plate normal m = (0, -sin th, cos th), th = th(r) the face
//     inclination from horizontal: the chord rises towards +y. Arm k is arm 0 rotated by
//     2 pi k / blades about z (for two blades the -x arm is the +x arm turned 180 degrees);
//   * z_c, the height of the plates' centre line, is chosen so that the lowest section corner is
//     at z = 0: z_c = max over sections of (chord/2 sin th + thickness/2 cos th); with the
//     default table that is the tip (th = 64 deg), giving an axial extent of 9.70 mm there;
//   * the outer end of each plate is cut by the cylinder x^2 + y^2 = (diameter/2)^2, so the tip
//     radius is exactly diameter/2; plates start at root_radius inside the hub;
//   * the hub is a cylinder of hub_radius, hub_height, centred at height z_c + hub_offset
//     (assumption: centred on the plates, no public drawing says otherwise); the shaft is a
//     cylinder of shaft_radius from the hub's mid-height to shaft_height above the hub top.
// The mesh is a union of closed, outward-oriented shells (one per plate, hub, shaft) that
// interpenetrate where they join: every edge is shared by exactly two triangles, orientation is
// consistent, and the surface a particle can reach is the union's outer surface (one-sided
// contact ignores the buried faces from outside). mesh_signed_volume counts the overlaps twice.
// Cylinders are inscribed polygons with circumferential_segments sides.
//
// Provenance: the 48 mm numbers are measured from the only public STL of the blade; the
// 23.5 mm blade is the 48 mm one scaled by 23.5/48 in every length and every twist radius and is
// UNVERIFIED (no public CAD exists for it).
#pragma once

#include <utility>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace rheo {

// Face inclination from horizontal [deg] versus radius [m] measured on the 48 mm blade
// (0 deg at r = 5 and 6.5 mm, then 5, 7, 10, 18, ... 64 deg at 23.5 mm).
std::vector<std::pair<double, double>> ft4_twist_table_48mm();

struct BladeParams {
    double diameter = 0.048;        // tip diameter [m]
    int blades = 2;                 // arms, equally spaced about z
    double thickness = 0.8e-3;      // plate thickness [m]
    double chord = 10.4e-3;         // plate width across the arm [m]
    // (r [m], inclination from horizontal [deg]); linear in between, constant beyond the ends.
    std::vector<std::pair<double, double>> twist = ft4_twist_table_48mm();
    double hub_radius = 5.0e-3;
    double hub_height = 6.45e-3;
    double shaft_radius = 3.5e-3;
    double shaft_height = 40.0e-3;  // shaft length above the hub top [m]; 0 for no shaft
    double root_radius = 1.0e-3;    // plates start here, inside the hub [m]
    double hub_offset = 0.0;        // hub centre height above the plates' centre line [m]
    int radial_segments = 80;       // target segments along an arm (table radii are added)
    int chord_segments = 8;         // segments across the chord on each large face
    int circumferential_segments = 48;  // sides of the hub and shaft polygons
};

BladeParams ft4_blade_48mm();
// UNVERIFIED: the 48 mm blade scaled by 23.5/48 (lengths and twist radii; angles unchanged).
BladeParams ft4_blade_23_5mm();
// Every length and every twist radius multiplied by `factor`; angles and segment counts kept.
BladeParams scale_blade(const BladeParams& params, double factor);

double blade_tip_radius(const BladeParams& params);
// Twist table interpolated at radius r [m], degrees.
double blade_twist_deg(const BladeParams& params, double r);
// Height z_c of the plates' centre line above the lowest point.
double blade_plate_centre_height(const BladeParams& params);

// Throws InputError ("blade parameters: ...") for unusable parameters.
void validate_blade(const BladeParams& params);
TriangleMesh generate_blade(const BladeParams& params);

}  // namespace rheo
