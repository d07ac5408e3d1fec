// test_mesh_closest_point.cpp: all seven regions, constexpr use, and a brute-force check.
//
// Design note. Region tests use a right triangle where every answer is exact; the random test
// compares the distance with a dense barycentric sampling (which can only be farther) and checks
// that the reported feature is consistent with the point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mesh/closest_point.h"

namespace rheo {
namespace {

constexpr Vec3 kA{0, 0, 0};
constexpr Vec3 kB{1, 0, 0};
constexpr Vec3 kC{0, 1, 0};

// Usable at compile time.
static_assert(closest_point_on_triangle({0.2, 0.2, 1.0}, kA, kB, kC).feature ==
              TriangleFeature::Face);
static_assert(closest_point_on_triangle({-1.0, -1.0, 0.0}, kA, kB, kC).feature ==
              TriangleFeature::Vertex0);
static_assert(edge_feature(2) == TriangleFeature::Edge2);
static_assert(vertex_index(TriangleFeature::Vertex1) == 1);

struct RegionCase {
    Vec3 p;
    TriangleFeature feature;
    Vec3 point;
};

TEST(MeshClosestPoint, AllSevenRegions) {
    const RegionCase cases[] = {
        {{0.2, 0.3, 0.5}, TriangleFeature::Face, {0.2, 0.3, 0}},
        {{0.2, 0.3, -0.5}, TriangleFeature::Face, {0.2, 0.3, 0}},
        {{0.5, -0.5, 0.3}, TriangleFeature::Edge0, {0.5, 0, 0}},
        {{1.0, 1.0, 0.2}, TriangleFeature::Edge1, {0.5, 0.5, 0}},
        {{-0.5, 0.25, 0.0}, TriangleFeature::Edge2, {0, 0.25, 0}},
        {{-1.0, -1.0, 0.5}, TriangleFeature::Vertex0, kA},
        {{2.0, -0.5, 0.0}, TriangleFeature::Vertex1, kB},
        {{-0.2, 2.0, 1.0}, TriangleFeature::Vertex2, kC},
        {{-0.5, -0.1, 0.0}, TriangleFeature::Vertex0, kA},  // edge 2 extension, past vertex 0
        {{3.0, 0.5, 0.0}, TriangleFeature::Vertex1, kB},
    };
    for (const auto& c : cases) {
        const TriangleClosest r = closest_point_on_triangle(c.p, kA, kB, kC);
        EXPECT_EQ(r.feature, c.feature) << c.p.x << " " << c.p.y << " " << c.p.z;
        EXPECT_LT(norm(r.point - c.point), 1e-15) << c.p.x << " " << c.p.y << " " << c.p.z;
    }
}

TEST(MeshClosestPoint, BoundaryOfFaceUsesTolerance) {
    // Exactly above edge 0 and exactly above vertex 1: face with any tolerance >= 0.
    EXPECT_EQ(closest_point_on_triangle({0.5, 0.0, 1.0}, kA, kB, kC, 0.0).feature,
              TriangleFeature::Face);
    EXPECT_EQ(closest_point_on_triangle({1.0, 0.0, 1.0}, kA, kB, kC, 0.0).feature,
              TriangleFeature::Face);
    // Slightly outside edge 0: edge without tolerance, face with a generous one.
    const Vec3 p{0.5, -1e-13, 1.0};
    EXPECT_EQ(closest_point_on_triangle(p, kA, kB, kC, 0.0).feature, TriangleFeature::Edge0);
    EXPECT_EQ(closest_point_on_triangle(p, kA, kB, kC, 1e-12).feature, TriangleFeature::Face);
    const TriangleClosest r = closest_point_on_triangle({0.25, 0.25, 2.0}, kA, kB, kC);
    EXPECT_NEAR(r.bary[0], 0.5, 1e-15);
    EXPECT_NEAR(r.bary[1], 0.25, 1e-15);
    EXPECT_NEAR(r.bary[2], 0.25, 1e-15);
}

TEST(MeshClosestPoint, ObtuseTriangleVertexRegions) {
    // Obtuse at vertex 2: the region beyond edge 1 near vertex 2 still belongs to the edge.
    const Vec3 a{0, 0, 0};
    const Vec3 b{4, 0, 0};
    const Vec3 c{2, 0.5, 0};
    EXPECT_EQ(closest_point_on_triangle({2, 3, 0}, a, b, c).feature, TriangleFeature::Vertex2);
    EXPECT_EQ(closest_point_on_triangle({3, 1, 0}, a, b, c).feature, TriangleFeature::Edge1);
    EXPECT_EQ(closest_point_on_triangle({1, 1, 0}, a, b, c).feature, TriangleFeature::Edge2);
}

TEST(MeshClosestPoint, SharedEdgeGivesIdenticalBitsBothWays) {
    // Triangles (a, b, c) and (b, a, d) traverse the edge a-b in opposite directions.
    const Vec3 a{0.1, 0.2, 0.3};
    const Vec3 b{1.7, -0.4, 0.9};
    const Vec3 c{0.5, 1.5, -0.2};
    const Vec3 d{0.9, -1.3, 0.1};
    const Vec3 p{0.77, -0.05, 1.9};
    const TriangleClosest r1 = closest_point_on_triangle(p, a, b, c);
    const TriangleClosest r2 = closest_point_on_triangle(p, b, a, d);
    ASSERT_EQ(r1.feature, TriangleFeature::Edge0);
    ASSERT_EQ(r2.feature, TriangleFeature::Edge0);
    EXPECT_EQ(r1.point, r2.point);
}

TEST(MeshClosestPoint, DegenerateTriangleHasNoFace) {
    const TriangleClosest r =
        closest_point_on_triangle({0.5, 1.0, 0.0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0});
    EXPECT_FALSE(is_face(r.feature));
    EXPECT_LT(norm(r.point - Vec3{0.5, 0, 0}), 1e-15);
}

TEST(MeshClosestPoint, RandomAgainstBruteForce) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int iter = 0; iter < 2000; ++iter) {
        const Vec3 v[3] = {{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)},
                           {u(rng), u(rng), u(rng)}};
        const Vec3 p{2 * u(rng), 2 * u(rng), 2 * u(rng)};
        const TriangleClosest r = closest_point_on_triangle(p, v[0], v[1], v[2]);
        const double d = norm(p - r.point);
        double best = 1e300;
        const int n = 60;
        for (int i = 0; i <= n; ++i) {
            for (int j = 0; i + j <= n; ++j) {
                const double s = static_cast<double>(i) / n;
                const double t = static_cast<double>(j) / n;
                const Vec3 q = v[0] + s * (v[1] - v[0]) + t * (v[2] - v[0]);
                best = std::min(best, norm(p - q));
            }
        }
        EXPECT_LE(d, best + 1e-12);
        // The feature must match the point.
        if (is_vertex(r.feature)) {
            EXPECT_EQ(r.point, v[vertex_index(r.feature)]);
        } else if (is_edge(r.feature)) {
            const int k = edge_index(r.feature);
            const Vec3 e0 = v[k];
            const Vec3 e1 = v[(k + 1) % 3];
            EXPECT_LT(norm(cross(r.point - e0, e1 - e0)), 1e-12);
            EXPECT_GT(norm(r.point - e0), 0.0);
            EXPECT_GT(norm(r.point - e1), 0.0);
        } else {
            EXPECT_GE(r.min_bary(), 0.0);
        }
    }
}

// The bounding-ball cull never rules out a triangle that is within r of the point (random
// triangles of size ~0.2 mm around spheres of 1 mm, as on the blade; the distance from the closest
// point, exact), and it does rule out most triangles whose plane is in reach but whose area is
// not (what it is for). Also at the edge of the contact disc: a triangle 1e-7 r inside the
// disc's rim is kept, one 1e-3 r outside its bounding ball's reach is dropped.
TEST(MeshClosestPoint, BallCullIsConservative) {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 1e-3;
    int plane_in_reach = 0, culled = 0;
    for (int iter = 0; iter < 200000; ++iter) {
        const Vec3 g0{1.2e-3 * u(rng), 1.2e-3 * u(rng), 1.2e-3 * u(rng)};
        const Vec3 v[3] = {g0 + 2e-4 * Vec3{u(rng), u(rng), u(rng)},
                           g0 + 2e-4 * Vec3{u(rng), u(rng), u(rng)},
                           g0 + 2e-4 * Vec3{u(rng), u(rng), u(rng)}};
        const Vec3 p{0, 0, 0};
        const Vec3 nn = cross(v[1] - v[0], v[2] - v[0]);
        if (!(norm(nn) > 0.0)) continue;
        const Vec3 n = nn / norm(nn);
        const double d = dot(p - v[0], n);
        if (!(std::fabs(d) < r)) continue;
        ++plane_in_reach;
        const Vec3 g = (v[0] + v[1] + v[2]) / 3.0;
        const double rho = std::sqrt(std::max({norm2(v[0] - g), norm2(v[1] - g), norm2(v[2] - g)}));
        const double dist = norm(p - closest_point_on_triangle(p, v[0], v[1], v[2]).point);
        if (ball_clear_of_sphere(p, r, d, g, rho)) {
            ++culled;
            ASSERT_GE(dist, r) << "iteration " << iter;
        }
    }
    EXPECT_GT(culled, plane_in_reach / 4) << culled << " of " << plane_in_reach;

    // In the plane z = 0, the point at height d: the disc radius a = sqrt(r^2 - d^2).
    const double d = 0.6e-3, a = std::sqrt(r * r - d * d), rho = 1e-4;
    const Vec3 above{0, 0, d};
    const auto at = [&](double l) { return Vec3{l, 0, 0}; };  // a ball centre at distance l
    EXPECT_FALSE(ball_clear_of_sphere(above, r, d, at(a + rho - 1e-7 * r), rho));
    EXPECT_TRUE(ball_clear_of_sphere(above, r, d, at(a + rho + 1e-3 * r), rho));
    EXPECT_FALSE(ball_clear_of_sphere(above, r, r, at(rho), rho));   // touching at one point
    EXPECT_FALSE(ball_clear_of_sphere(Vec3{0, 0, 0}, r, 0.0, at(r + rho - 1e-7 * r), rho));
    EXPECT_TRUE(ball_clear_of_sphere(Vec3{0, 0, 0}, r, 0.0, at(r + rho + 1e-3 * r), rho));
}

}  // namespace
}  // namespace rheo
