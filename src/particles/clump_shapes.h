// clump_shapes.h: the paper's Table 2 multisphere shapes, generated from the ideal shape.
//
// Each generator takes the volume-equivalent diameter d_v OF THE IDEAL SHAPE (default 3 mm, as in
// the paper) and builds an inscribed lattice of equal spheres: the outer members touch the ideal
// shape's faces, so the clump fits inside it. Ideal sizes from V_ideal = pi d_v^3 / 6:
//   sphere       1 sphere of diameter d_v.
//   cylinder     l = H = (2/3)^(1/3) d_v (2.621 mm); 3 layers x (1 on the axis + 8 on a ring of
//                radius d0), d0 = H / 3 (0.874 mm): layers touch, the ring touches the axis
//                sphere and the mantle. N = 27.
//   cube         a = (pi/6)^(1/3) d_v (2.418 mm); 4 x 4 x 4 simple cubic lattice, spacing
//                (a - d0) / 3, d0 = 0.644 / 2.418 a (0.644 mm; the ratio is taken from Table 2,
//                see docs/particles.md). N = 64.
//   tetrahedron  c = (6 sqrt 2 V)^(1/3) (4.932 mm); 6-layer tetrahedral lattice (1+3+6+10+15+21),
//                centres on a tetrahedron of edge c - sqrt(6) d0, d0 = 0.940 / 4.932 c (0.940 mm;
//                ratio from Table 2). N = 56. Vertices along (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1).
//   tetrahedron-pyramid  the same 56 members of 0.940 mm with the lattice's corner centres AT the
//                ideal vertices (edge c): a pyramid of nearly touching balls (spacing c/5 = 0.986
//                mm, 1.05 d0), the reading of Table 2 under which its tetrahedron's members are
//                spaced like its cylinder's (touching) and cube's (0.92 d0) rather than
//                overlapping to 0.56 d0. Its union (24.3 mm^3, d_v 3.60 mm) is larger than the
//                ideal shape: the members protrude by d0/2 (docs/particles.md section 4).
// The ideal-shape sphericity is computed from the ideal V and A: 1, 1.5^(-1/3) = 0.874,
// (pi/6)^(1/3) = 0.806, (pi/2)^(1/3) / sqrt 3 = 0.671 (printed 1.0, 0.87, 0.81, 0.67). The union of the members has a smaller volume than the ideal
// shape (the members do not fill it); the template's d_equivalent is that of the union.
#pragma once

#include <string>

#include "particles/clump_template.h"

namespace rheo {

inline constexpr double kTable2EquivalentDiameter = 3e-3;  // [m]

ClumpTemplate sphere_template(double d_v = kTable2EquivalentDiameter);
ClumpTemplate cylinder_template(double d_v = kTable2EquivalentDiameter);
ClumpTemplate cube_template(double d_v = kTable2EquivalentDiameter);
ClumpTemplate tetrahedron_template(double d_v = kTable2EquivalentDiameter);
ClumpTemplate tetrahedron_pyramid_template(double d_v = kTable2EquivalentDiameter);

// The ideal shape's size for d_v: sphere d, cylinder H (= l), cube a, tetrahedron (and
// tetrahedron-pyramid) edge c [m].
double ideal_shape_size(const std::string& name, double d_v = kTable2EquivalentDiameter);

// "sphere" | "cylinder" | "cube" | "tetrahedron" | "tetrahedron-pyramid"; anything else throws InputError naming `key`,
// the value and the allowed names.
ClumpTemplate template_by_name(const std::string& name, double d_v = kTable2EquivalentDiameter,
                               const std::string& key = "template");

}  // namespace rheo
