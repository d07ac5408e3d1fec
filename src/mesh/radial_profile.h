// radial_profile.h: a conservative cull of spheres against a rigid mesh rotating about an axis.
//
// Design note. Along the axis a (through the body origin) the mesh's extent is cut into slabs of
// equal height; each slab keeps the largest distance from the axis of any triangle that reaches
// into it (the distance from a line is convex, so a triangle's largest one is at a vertex).
// Rotation about a and translation along it leave both the axial coordinate h and the radial
// distance rho of a point unchanged, so the profile built once in the body frame holds at every
// pose: a sphere (centre at h, rho from the axis, radius r) can touch a triangle only if some slab
// overlapping [h - r, h + r] has a radius >= rho - r. No rotation and no grid query is needed for
// the spheres it rules out (most of a bed around a blade), and the test is exact-safe: it only
// skips spheres that no triangle is within r of.
#pragma once

#include <vector>

#include "core/vec3.h"
#include "mesh/triangle_mesh.h"

namespace rheo {

class RadialProfile {
public:
    RadialProfile() = default;
    // axis: unit axis through the body origin (body frame); slabs of at most `slab` metres.
    RadialProfile(const TriangleMesh& mesh, const Vec3& axis, double slab);

    // False if no triangle can be within r of a sphere centred at body-relative offset d
    // (d = centre - body origin, in the world or the body frame: the test is rotation-free).
    bool may_touch(const Vec3& d, double r) const noexcept;
    // True if may_touch(d, r) is false by the axial extent alone (the sphere is wholly above or
    // below every slab): its first test, for culling many spheres at once.
    bool axially_clear(const Vec3& d, double r) const noexcept;

private:
    Vec3 axis_{0, 0, 1};
    double h0_ = 0, dh_ = 1;        // [m] first slab start and slab height
    double h1_ = 0;                 // [m] last slab end (the mesh's largest axial coordinate)
    std::vector<double> rmax_;      // [m] per slab; -1 for an empty slab
};

}  // namespace rheo
