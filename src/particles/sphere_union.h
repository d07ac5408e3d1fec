// sphere_union.h: volume, centroid, inertia and surface area of a UNION of (overlapping) spheres.
//
// Volume, centroid and inertia: if no two spheres overlap the union is their disjoint sum and the
// result is exact (closed form, parallel-axis theorem). Otherwise the union is integrated along
// lines parallel to z: on each line the chords of the spheres it crosses are merged into disjoint
// intervals and the integrals of 1, z and z^2 over them are taken exactly; the lines sit at the
// centres of a square (x, y) grid (midpoint rule) with spacing
//   h = max(min(extent / 600, r_min / 60), extent / 1500),
// extent = the larger side of the (x, y) bounding box. Measured against the exact dimer values
// (docs/particles.md): within 2e-5 relative in volume and inertia.
// Surface area: each sphere's surface is sampled at a Fibonacci lattice of points (deterministic,
// near-uniform, turned by a fixed per-member rotation); the points not inside any other sphere
// give the exposed fraction (measured within 1e-4 of the exact dimer areas). Members inside
// another member (duplicates included) contribute no surface.
#pragma once

#include <span>

#include <Eigen/Dense>

#include "core/vec3.h"

namespace rheo {

struct SphereUnionProperties {
    double volume = 0.0;
    Vec3 centroid;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // per unit density, about the centroid
    bool exact = false;                                 // no overlaps: closed form
};

// centres and radii of the same length, radii > 0 (not checked here; make_template validates).
SphereUnionProperties sphere_union_properties(std::span<const Vec3> centres, std::span<const double> radii);

// Outer surface area of the union; points_per_sphere samples per member sphere.
double sphere_union_surface_area(std::span<const Vec3> centres, std::span<const double> radii,
                                 int points_per_sphere = 20000);

// Wadell sphericity pi^(1/3) (6 V)^(2/3) / A.
double sphericity(double volume, double area) noexcept;

}  // namespace rheo
