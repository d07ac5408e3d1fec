// test_mesh_contact.cpp: sphere - mesh narrow phase and its de-duplication rules.
//
// Design note. (a) A triangulated flat floor (regular grid plus an 8-triangle fan) must act
// exactly like the analytic plane at every position, including right above shared edges and
// vertices and for spheres larger than the triangles. (b) Convex edges and corners of a box
// give one contact. (c) A concave corner gives two face contacts. (d) Output overflow reports
// the needed size. Plus one-sided/two-sided behaviour, order independence and the blade.
#include <gtest/gtest.h>

#include "support/fold_mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "mesh/blade.h"
#include "mesh/mesh_grid.h"
#include "mesh/sphere_mesh_contact.h"

namespace rheo {
namespace {

// Square [-n h, n h]^2 at height z0 made of (2n)^2 cells; the four cells around the origin are
// one fan of 8 triangles about the origin, every other cell is split along its rising diagonal.
TriangleMesh flat_floor(int n, double h, double z0) {
    TriangleMesh m;
    const int side = 2 * n + 1;
    for (int j = -n; j <= n; ++j) {
        for (int i = -n; i <= n; ++i) {
            m.vertices.push_back({i * h, j * h, z0});
        }
    }
    const auto id = [&](int i, int j) { return (j + n) * side + (i + n); };
    for (int j = -n; j < n; ++j) {
        for (int i = -n; i < n; ++i) {
            if (i >= -1 && i <= 0 && j >= -1 && j <= 0) {
                continue;  // fan block
            }
            m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    }
    const int ring[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}};
    for (int k = 0; k < 8; ++k) {
        const auto* a = ring[k];
        const auto* b = ring[(k + 1) % 8];
        m.triangles.push_back({id(0, 0), id(a[0], a[1]), id(b[0], b[1])});
    }
    return m;
}

// The two triangles of each cell of an (m + 1) x (m + 1) grid of vertices from `base` on, in
// row order (vertex (i, j) is base + j (m + 1) + i).
void add_grid_triangles(TriangleMesh& mesh, int base, int m) {
    const auto id = [&](int i, int j) { return base + j * (m + 1) + i; };
    for (int j = 0; j < m; ++j) {
        for (int i = 0; i < m; ++i) {
            mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    }
}

// Unit cube [0,1]^3, every face cut into m x m squares of two triangles, outward, welded.
TriangleMesh cube(int m) {
    TriangleMesh mesh;
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = 0; side < 2; ++side) {
            // (p, q) with e_p x e_q = +e_axis; swapped on the low side to face outward.
            int p = (axis + 1) % 3;
            int q = (axis + 2) % 3;
            if (side == 0) std::swap(p, q);
            const int base = static_cast<int>(mesh.vertices.size());
            for (int j = 0; j <= m; ++j) {
                for (int i = 0; i <= m; ++i) {
                    double c[3];
                    c[axis] = side;
                    c[p] = static_cast<double>(i) / m;
                    c[q] = static_cast<double>(j) / m;
                    mesh.vertices.push_back({c[0], c[1], c[2]});
                }
            }
            add_grid_triangles(mesh, base, m);
        }
    }
    weld_vertices(mesh, 0.0);
    return mesh;
}

// Floor z = 0 (x, y in [0, 1]) and wall x = 0 (y, z in [0, 1]) sharing the crease x = z = 0.
TriangleMesh concave_corner(int m) {
    TriangleMesh mesh;
    for (int part = 0; part < 2; ++part) {
        const int base = static_cast<int>(mesh.vertices.size());
        for (int j = 0; j <= m; ++j) {
            for (int i = 0; i <= m; ++i) {
                const double a = static_cast<double>(i) / m;
                const double b = static_cast<double>(j) / m;
                // floor: (x, y) = (a, b), normal +z; wall: (y, z) = (a, b), normal +x.
                mesh.vertices.push_back(part == 0 ? Vec3{a, b, 0.0} : Vec3{0.0, a, b});
            }
        }
        add_grid_triangles(mesh, base, m);
    }
    weld_vertices(mesh, 0.0);
    return mesh;
}

std::vector<int> all_triangles(const TriangleMesh& m) {
    std::vector<int> ids(m.triangles.size());
    std::iota(ids.begin(), ids.end(), 0);
    return ids;
}

std::vector<MeshContact> collide_all(const Vec3& c, double r, const TriangleMesh& m,
                                     const MeshTopology& t, bool two_sided = false) {
    std::vector<MeshContact> out(64);
    const std::vector<int> ids = all_triangles(m);
    const int n = collide_sphere_mesh(c, r, m, t, ids, out, two_sided);
    EXPECT_LE(n, 64);
    out.resize(static_cast<std::size_t>(std::max(0, n)));
    return out;
}

TEST(MeshContactFloor, TriangulatedFloorActsLikeAnalyticPlane) {
    const int n = 4;
    const double h = 1.0e-3;
    for (const double z0 : {0.0, 0.37e-3}) {
        const TriangleMesh m = flat_floor(n, h, z0);
        ASSERT_NO_THROW(validate_mesh(m, "floor"));
        const MeshTopology topo = build_mesh_topology(m);
        ASSERT_EQ(topo.triangles_of_vertex((n) * (2 * n + 1) + n).size(), 8u);  // the fan
        // Positions: every vertex, every edge midpoint and 0.3 point, cell centres, random.
        std::vector<std::pair<double, double>> xy;
        for (int j = -n; j <= n; ++j) {
            for (int i = -n; i <= n; ++i) {
                for (const double f : {0.0, 0.3, 0.5}) {
                    if (i < n) xy.emplace_back((i + f) * h, j * h);              // horizontal
                    if (j < n) xy.emplace_back(i * h, (j + f) * h);              // vertical
                    if (i < n && j < n) xy.emplace_back((i + f) * h, (j + f) * h);  // diagonal
                }
                if (i < n && j < n) xy.emplace_back((i + 0.7) * h, (j + 0.2) * h);
            }
        }
        xy.emplace_back(0.5 * h, 0.0);        // fan spokes
        xy.emplace_back(-0.25 * h, 0.25 * h);
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(-n * h, n * h);
        for (int k = 0; k < 200; ++k) xy.emplace_back(u(rng), u(rng));

        int checked = 0;
        for (const double radius : {0.7 * h, 2.5 * h}) {
            for (const double frac : {0.05, 0.5, 0.999}) {
                for (const auto& [x, y] : xy) {
                    const Vec3 c{x, y, z0 + frac * radius};
                    const auto contacts = collide_all(c, radius, m, topo);
                    ASSERT_EQ(contacts.size(), 1u) << x << " " << y << " r=" << radius;
                    const MeshContact& k = contacts[0];
                    EXPECT_EQ(k.feature, TriangleFeature::Face);
                    EXPECT_EQ(k.normal, (Vec3{0, 0, 1}));
                    const double expected = radius - (c.z - z0);
                    EXPECT_NEAR(k.overlap, expected, 1e-12 * expected);
                    EXPECT_NEAR(k.point.x, x, 1e-18);
                    EXPECT_NEAR(k.point.y, y, 1e-18);
                    EXPECT_NEAR(k.point.z, z0, 1e-18);
                    ++checked;
                }
            }
        }
        EXPECT_GT(checked, 2000);
        // Out of reach: nothing.
        EXPECT_TRUE(collide_all({0.1 * h, 0.2 * h, z0 + 1.01 * h}, h, m, topo).empty());
    }
}

TEST(MeshContactFloor, OneSidedAndTwoSided) {
    const TriangleMesh m = flat_floor(2, 1.0, 0.0);
    const MeshTopology topo = build_mesh_topology(m);
    const Vec3 below{0.3, 0.2, -0.1};
    EXPECT_TRUE(collide_all(below, 0.5, m, topo).empty());
    const auto two = collide_all(below, 0.5, m, topo, true);
    ASSERT_EQ(two.size(), 1u);
    EXPECT_EQ(two[0].normal, (Vec3{0, 0, -1}));
    EXPECT_NEAR(two[0].overlap, 0.4, 1e-15);
}

TEST(MeshContactBox, ConvexEdgeGivesOneEdgeContact) {
    const TriangleMesh m = cube(4);
    ASSERT_NO_THROW(validate_mesh(m, "cube"));
    const MeshTopology topo = build_mesh_topology(m);
    const double s = 0.1 / std::sqrt(2.0);
    const Vec3 n_edge{1.0 / std::sqrt(2.0), 0.0, 1.0 / std::sqrt(2.0)};
    for (const double y : {0.1, 0.3, 0.37, 0.6, 0.9}) {
        const auto c = collide_all({1.0 + s, y, 1.0 + s}, 0.2, m, topo);
        ASSERT_EQ(c.size(), 1u) << y;
        EXPECT_TRUE(is_edge(c[0].feature)) << y;
        EXPECT_NEAR(c[0].overlap, 0.1, 1e-12);
        EXPECT_LT(norm(c[0].normal - n_edge), 1e-12);
        EXPECT_LT(norm(c[0].point - Vec3{1.0, y, 1.0}), 1e-12);
    }
    // Over a mesh vertex on the edge the feature is that vertex, with the same force.
    for (const double y : {0.25, 0.5, 0.75}) {
        const auto c = collide_all({1.0 + s, y, 1.0 + s}, 0.2, m, topo);
        ASSERT_EQ(c.size(), 1u) << y;
        EXPECT_TRUE(is_vertex(c[0].feature)) << y;
        EXPECT_NEAR(c[0].overlap, 0.1, 1e-12);
        EXPECT_LT(norm(c[0].normal - n_edge), 1e-12);
    }
}

TEST(MeshContactBox, RollingOverTheEdgeIsContinuous) {
    const TriangleMesh m = cube(4);
    const MeshTopology topo = build_mesh_topology(m);
    // Across the top face to the edge, around it, and down the side: always one contact with
    // overlap 0.1 and a normal that turns smoothly from +z to +x.
    Vec3 previous{0, 0, 1};
    for (int k = 0; k <= 200; ++k) {
        Vec3 c;
        if (k <= 50) {
            c = {0.8 + 0.2 * k / 50.0, 0.43, 1.1};
        } else if (k <= 150) {
            const double phi = 0.5 * std::acos(-1.0) * (k - 50) / 100.0;
            c = {1.0 + 0.1 * std::sin(phi), 0.43, 1.0 + 0.1 * std::cos(phi)};
        } else {
            c = {1.1, 0.43, 1.0 - 0.2 * (k - 150) / 50.0};
        }
        const auto contacts = collide_all(c, 0.2, m, topo);
        ASSERT_EQ(contacts.size(), 1u) << k;
        EXPECT_NEAR(contacts[0].overlap, 0.1, 1e-12) << k;
        EXPECT_LT(norm(contacts[0].normal - previous), 0.02) << k;
        previous = contacts[0].normal;
    }
    EXPECT_LT(norm(previous - Vec3{1, 0, 0}), 1e-12);
}

TEST(MeshContactBox, ConvexCornerGivesOneVertexContact) {
    const TriangleMesh m = cube(3);
    const MeshTopology topo = build_mesh_topology(m);
    const Vec3 d = normalized(Vec3{1, 1, 1});
    const auto c = collide_all(Vec3{1, 1, 1} + 0.1 * d, 0.2, m, topo);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_TRUE(is_vertex(c[0].feature));
    EXPECT_NEAR(c[0].overlap, 0.1, 1e-12);
    EXPECT_LT(norm(c[0].normal - d), 1e-12);
    EXPECT_EQ(c[0].point, (Vec3{1, 1, 1}));
    // The lowest incident triangle id carries it.
    const int v = [&] {
        for (int i = 0; i < static_cast<int>(m.vertices.size()); ++i) {
            if (m.vertices[static_cast<std::size_t>(i)] == Vec3{1, 1, 1}) return i;
        }
        return -1;
    }();
    EXPECT_EQ(c[0].triangle, topo.triangles_of_vertex(v)[0]);
}

TEST(MeshContactCorner, ConcaveCornerGivesTwoFaceContacts) {
    const TriangleMesh m = concave_corner(4);
    const MeshTopology topo = build_mesh_topology(m);
    for (const double y : {0.1, 0.25, 0.37, 0.5, 0.8}) {
        const auto c = collide_all({0.1, y, 0.1}, 0.2, m, topo);
        ASSERT_EQ(c.size(), 2u) << y;
        EXPECT_LT(c[0].triangle, c[1].triangle);
        int floor = 0;
        int wall = 0;
        for (const auto& k : c) {
            EXPECT_EQ(k.feature, TriangleFeature::Face);
            EXPECT_NEAR(k.overlap, 0.1, 1e-12);
            floor += k.normal == Vec3{0, 0, 1};
            wall += k.normal == Vec3{1, 0, 0};
        }
        EXPECT_EQ(floor, 1);
        EXPECT_EQ(wall, 1);
    }
}

TEST(MeshContactOutput, OverflowReportsNeededCount) {
    const TriangleMesh m = concave_corner(2);
    const MeshTopology topo = build_mesh_topology(m);
    const std::vector<int> ids = all_triangles(m);
    const Vec3 c{0.1, 0.3, 0.1};
    std::vector<MeshContact> none;
    EXPECT_EQ(collide_sphere_mesh(c, 0.2, m, topo, ids, none), 2);
    std::vector<MeshContact> one(1);
    EXPECT_EQ(collide_sphere_mesh(c, 0.2, m, topo, ids, one), 2);
    EXPECT_GE(one[0].triangle, 0);
    std::vector<MeshContact> two(2);
    EXPECT_EQ(collide_sphere_mesh(c, 0.2, m, topo, ids, two), 2);
    EXPECT_LT(two[0].triangle, two[1].triangle);
    std::vector<MeshContact> many(8);
    EXPECT_EQ(collide_sphere_mesh(c, 0.2, m, topo, ids, many), 2);
    EXPECT_EQ(many[0].triangle, two[0].triangle);
    EXPECT_EQ(many[1].triangle, two[1].triangle);
}

TEST(MeshContactOutput, IndependentOfCandidateOrder) {
    const TriangleMesh m = cube(4);
    const MeshTopology topo = build_mesh_topology(m);
    std::vector<int> ids = all_triangles(m);
    std::vector<int> reversed(ids.rbegin(), ids.rend());
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.2, 1.2);
    std::vector<MeshContact> a(32);
    std::vector<MeshContact> b(32);
    for (int k = 0; k < 500; ++k) {
        const Vec3 c{u(rng), u(rng), u(rng)};
        const int na = collide_sphere_mesh(c, 0.15, m, topo, ids, a);
        const int nb = collide_sphere_mesh(c, 0.15, m, topo, reversed, b);
        ASSERT_EQ(na, nb);
        for (int i = 0; i < na; ++i) {
            EXPECT_EQ(a[i].triangle, b[i].triangle);
            EXPECT_EQ(a[i].point, b[i].point);
            EXPECT_EQ(a[i].overlap, b[i].overlap);
        }
    }
}

// Open faceted cylinder of radius R about z, z in [0, H], n facets, each facet one quad of two
// triangles; facing outward (a hub) or inward (a vessel wall).
TriangleMesh faceted_cylinder(double radius, double height, int n, bool inward) {
    TriangleMesh m;
    for (int level = 0; level < 2; ++level) {
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * std::acos(-1.0) * i / n;
            m.vertices.push_back({radius * std::cos(a), radius * std::sin(a), level * height});
        }
    }
    for (int i = 0; i < n; ++i) {
        const int b0 = i;
        const int b1 = (i + 1) % n;
        const int t0 = b0 + n;
        const int t1 = b1 + n;
        if (inward) {
            m.triangles.push_back({b0, t1, b1});
            m.triangles.push_back({b0, t0, t1});
        } else {
            m.triangles.push_back({b0, b1, t1});
            m.triangles.push_back({b0, t1, t0});
        }
    }
    return m;
}

TEST(MeshContactCurved, ConvexFacetsGiveOneContactWithoutTheMerge) {
    // Facets 0.33 mm wide under a 1 mm sphere with 0.1 mm overlap: the contact patch spans
    // three facets; fold lines inside it must not become edge contacts.
    const double radius = 5.0e-3;
    const TriangleMesh m = faceted_cylinder(radius, 10.0e-3, 96, false);
    const MeshTopology topo = build_mesh_topology(m);
    const double r = 1.0e-3;
    for (int k = 0; k < 500; ++k) {
        const double a = 2.0 * std::acos(-1.0) * k / 500.0 + 0.01;
        const double d = radius + r - 0.1e-3;
        const Vec3 c{d * std::cos(a), d * std::sin(a), 5.0e-3};
        std::vector<MeshContact> out(16);
        const std::vector<int> ids = all_triangles(m);
        ASSERT_EQ(collide_sphere_mesh(c, r, m, topo, ids, out, false, 2.0), 1) << k;
        EXPECT_GT(out[0].overlap, 0.09e-3);
        EXPECT_LT(out[0].overlap, 0.1e-3 + 1e-12);
    }
}

TEST(MeshContactCurved, ConcaveFoldsAreMergedIntoOneContact) {
    // Inside a faceted vessel wall (64 facets, folds of 5.6 degrees): a sphere over a fold is in
    // both face regions; the smooth-surface merge keeps the deeper one.
    const double radius = 25.0e-3;
    const int n = 64;
    const TriangleMesh m = faceted_cylinder(radius, 10.0e-3, n, true);
    const MeshTopology topo = build_mesh_topology(m);
    const std::vector<int> ids = all_triangles(m);
    const double r = 1.0e-3;
    int doubled_without_merge = 0;
    for (int k = 0; k < 640; ++k) {
        const double a = 2.0 * std::acos(-1.0) * k / 640.0;
        const double d = radius * std::cos(std::acos(-1.0) / n) - r + 0.05e-3;
        const Vec3 c{d * std::cos(a), d * std::sin(a), 5.0e-3};
        std::vector<MeshContact> out(16);
        ASSERT_EQ(collide_sphere_mesh(c, r, m, topo, ids, out), 1) << k;
        // Facet plane distance is apothem - d cos(a - facet angle): overlap between
        // 0.05 mm - d (1 - cos(pi / n)) and 0.05 mm.
        EXPECT_GE(out[0].overlap, 0.05e-3 - d * (1.0 - std::cos(std::acos(-1.0) / n)) - 1e-12);
        EXPECT_LE(out[0].overlap, 0.05e-3 + 1e-12);
        doubled_without_merge += collide_sphere_mesh(c, r, m, topo, ids, out, false, 2.0) == 2;
    }
    EXPECT_GT(doubled_without_merge, 0);
}

TEST(MeshContactBlade, SlidingAlongThePlatesGivesOneContact) {
    const BladeParams p = ft4_blade_48mm();
    const TriangleMesh blade = generate_blade(p);
    const MeshTopology topo = build_mesh_topology(blade);
    const MeshGrid grid(blade);
    const double zc = blade_plate_centre_height(p);
    const double r = 0.3e-3;
    std::vector<int> candidates;
    std::vector<MeshContact> out(32);
    for (int k = 0; k <= 1000; ++k) {
        const double x = 7.0e-3 + 15.0e-3 * k / 1000.0;
        const double th = blade_twist_deg(p, x) * std::acos(-1.0) / 180.0;
        const Vec3 d{0.0, std::cos(th), std::sin(th)};
        const Vec3 n{0.0, -std::sin(th), std::cos(th)};
        for (const double s : {-4.1e-3, -1.3e-3, 0.37e-3, 2.9e-3}) {
            for (const double side : {1.0, -1.0}) {
                // Upper (side +1) or lower face, about 0.03 mm overlap.
                const double lift = 0.5 * p.thickness + r - 0.03e-3;
                const Vec3 c = Vec3{x, 0.0, zc} + s * d + side * lift * n;
                grid.query_sphere(c, r, candidates);
                ASSERT_EQ(collide_sphere_mesh(c, r, blade, topo, candidates, out), 1)
                    << "x = " << x << " s = " << s << " side " << side;
                // The true surface also slopes along x by s dth/dr (up to ~30 degrees near the
                // leading edge where the twist is steep), so only a loose check on direction.
                EXPECT_GT(side * dot(out[0].normal, n), 0.8);
            }
        }
    }
}

TEST(MeshContactBlade, GridCandidatesGiveTheSameContactsAsAllTriangles) {
    const TriangleMesh blade = generate_blade(ft4_blade_48mm());
    const MeshTopology topo = build_mesh_topology(blade);
    const MeshGrid grid(blade, 1.0e-3);
    const std::vector<int> ids = all_triangles(blade);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> ux(-0.026, 0.026);
    std::uniform_real_distribution<double> uz(-0.002, 0.015);
    std::vector<int> candidates;
    candidates.reserve(blade.triangles.size());
    std::vector<MeshContact> a(64);
    std::vector<MeshContact> b(64);
    int touching = 0;
    for (int k = 0; k < 3000; ++k) {
        const Vec3 c{ux(rng), ux(rng), uz(rng)};
        const double r = 0.5e-3;
        grid.query_sphere(c, r, candidates);
        const int na = collide_sphere_mesh(c, r, blade, topo, candidates, a);
        const int nb = collide_sphere_mesh(c, r, blade, topo, ids, b);
        ASSERT_EQ(na, nb);
        for (int i = 0; i < na; ++i) {
            EXPECT_EQ(a[i].triangle, b[i].triangle);
            EXPECT_GT(a[i].overlap, 0.0);
            EXPECT_NEAR(norm(a[i].normal), 1.0, 1e-12);
        }
        touching += na > 0;
    }
    EXPECT_GT(touching, 50);
}


using rheo::test::fold;

// [contact] mesh_coplanar_tolerance (docs/validation-liggghts.md rule 2): above a convex fold
// the sphere centre can be in neither face's region, and the closest feature is the fold edge.
// With the default (1e-9) a 0.2 deg fold is a fold: one edge contact of overlap delta. With
// LIGGGHTS's 1e-5 (folds below 0.256 deg) the two triangles are coplanar, the edge is no
// contact feature, and the sphere has no contact at all; a 0.3 deg fold is a fold for both.
TEST(MeshContactFold, CoplanarToleranceDecidesTheContactAboveAConvexFold) {
    const double r = 1e-3, delta = 5e-6;
    const Vec3 c{0.0, 0.0, r - delta};  // above the fold edge, on the bisector
    for (const double deg : {0.2, 0.3}) {
        const TriangleMesh m = fold(deg, true);
        const MeshTopology def = build_mesh_topology(m);
        const MeshTopology lig = build_mesh_topology(m, 1e-5);
        const auto a = collide_all(c, r, m, def);
        ASSERT_EQ(a.size(), 1u) << deg;
        EXPECT_TRUE(is_edge(a[0].feature)) << deg;
        EXPECT_NEAR(a[0].overlap, delta, 1e-12 * r);
        EXPECT_LT(norm(a[0].normal - Vec3{0, 0, 1}), 1e-12);
        const auto b = collide_all(c, r, m, lig);
        if (deg < 0.256) {
            EXPECT_TRUE(b.empty()) << deg;
        } else {
            ASSERT_EQ(b.size(), 1u) << deg;
            EXPECT_EQ(b[0].overlap, a[0].overlap);
        }
        // Over a face, away from the wedge, both give the one face contact.
        const Vec3 f{-0.5e-3, 0.1e-3, -0.5e-3 * std::tan(0.5 * deg * M_PI / 180.0) + r - delta};
        for (const MeshTopology* t : {&def, &lig}) {
            const auto k = collide_all(f, r, m, *t);
            ASSERT_EQ(k.size(), 1u);
            EXPECT_EQ(k[0].feature, TriangleFeature::Face);
        }
    }
    // The width of the wedge without contact at LIGGGHTS's tolerance: (r - delta) * fold angle.
    const TriangleMesh m = fold(0.2, true);
    const MeshTopology lig = build_mesh_topology(m, 1e-5);
    const double half = (r - delta) * std::tan(0.5 * 0.2 * M_PI / 180.0);
    EXPECT_TRUE(collide_all({0.98 * half, 0.0, r - delta}, r, m, lig).empty());
    EXPECT_EQ(collide_all({1.02 * half, 0.0, r - delta}, r, m, lig).size(), 1u);
}

}  // namespace
}  // namespace rheo
