// test_mesh_radial_profile.cpp: the rotation-free cull of mesh_forces (mesh/radial_profile.h)
// never rules out a sphere that a triangle is within reach of (brute force over every triangle of
// the 23.5 mm blade), does rule out spheres clear of the blade, and holds at any blade angle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/blade.h"
#include "mesh/closest_point.h"
#include "mesh/radial_profile.h"
#include "model/motion.h"

using namespace rheo;

namespace {

double distance_to_mesh(const TriangleMesh& mesh, const Vec3& c) {
    double best = INFINITY;
    for (const auto& t : mesh.triangles) {
        const TriangleClosest cp = closest_point_on_triangle(c, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                             mesh.vertices[t[2]]);
        best = std::min(best, norm(c - cp.point));
    }
    return best;
}

}  // namespace

// 4000 random spheres (r = 1 mm) in a cylinder around the blade: every sphere within r of a
// triangle passes (the cull is conservative, exactly), and most spheres clear of it are culled.
TEST(RadialProfile, ConservativeAgainstBruteForceOnTheBlade) {
    const TriangleMesh mesh = generate_blade(ft4_blade_23_5mm());
    const RadialProfile prof(mesh, {0, 0, 1}, 2.5e-4);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double r = 1e-3;
    int near = 0, far = 0, far_culled = 0;
    for (int k = 0; k < 4000; ++k) {
        const double rho = 14e-3 * std::sqrt(u(rng)), phi = 2 * M_PI * u(rng), z = -4e-3 + 34e-3 * u(rng);
        const Vec3 c{rho * std::cos(phi), rho * std::sin(phi), z};
        const double d = distance_to_mesh(mesh, c);
        const bool may = prof.may_touch(c, r);
        if (d < r) {
            ++near;
            EXPECT_TRUE(may) << "sphere at (" << c.x << ", " << c.y << ", " << c.z << ") is " << d
                             << " m from the blade but was culled";
        } else {
            ++far;
            far_culled += may ? 0 : 1;
        }
    }
    EXPECT_GT(near, 100);
    // Above the plates only the shaft (radius 1.7 mm) remains: most far spheres are culled.
    EXPECT_GT(far_culled, far / 2) << far_culled << " of " << far;
}

// The test is about the axis only: the same answer for a sphere turned about the axis with the
// blade (the body frame) as for the sphere in the world, at clear cases away from slab edges.
TEST(RadialProfile, RotationFreeAndOutsideTheExtent) {
    const TriangleMesh mesh = generate_blade(ft4_blade_23_5mm());
    const RadialProfile prof(mesh, {0, 0, 1}, 2.5e-4);
    const double r = 1e-3;
    EXPECT_FALSE(prof.may_touch({0, 0, -1.5e-3}, r));        // below the lowest point by 1.5 mm
    EXPECT_TRUE(prof.may_touch({0, 0, -0.5e-3}, r));         // below it by 0.5 mm: in reach
    EXPECT_FALSE(prof.may_touch({13.0e-3, 0, 2e-3}, r));     // outside the tip radius + r
    EXPECT_FALSE(prof.may_touch({8e-3, 0, 20e-3}, r));       // beside the shaft, far from it
    for (double th : {0.3, 1.7, 4.0}) {
        const Vec3 c = rotate_about({0, 0, 1}, th, Vec3{9e-3, 1e-3, 2e-3});
        EXPECT_TRUE(prof.may_touch(c, r)) << th;
    }
    EXPECT_FALSE(RadialProfile().may_touch({0, 0, 0}, r));   // empty mesh
}
