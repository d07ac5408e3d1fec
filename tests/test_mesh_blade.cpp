// test_mesh_blade.cpp: the generated FT4 blade against the measured geometry.
//
// Design note. Everything is measured back from the generated triangles: tip radius, lowest
// point, axial extent at the tip, twist angle (area-weighted normals of the plate's large faces
// in a 0.5 mm radial band), closedness and orientation (per shell), volume, symmetry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "core/error.h"
#include "mesh/blade.h"
#include "mesh/mesh_topology.h"

namespace rheo {
namespace {

constexpr double kMm = 1.0e-3;
constexpr double kPi = 3.14159265358979323846;

double radius_xy(const Vec3& v) { return std::hypot(v.x, v.y); }

TEST(MeshBlade, TwistTableInterpolation) {
    const BladeParams p = ft4_blade_48mm();
    EXPECT_EQ(blade_twist_deg(p, 3.0 * kMm), 0.0);
    EXPECT_NEAR(blade_twist_deg(p, 10.0 * kMm), 14.0, 1e-9);
    EXPECT_NEAR(blade_twist_deg(p, 16.5 * kMm), 41.0, 1e-9);
    EXPECT_EQ(blade_twist_deg(p, 24.0 * kMm), 64.0);
    EXPECT_EQ(p.twist.size(), 19u);
}

TEST(MeshBlade, TipRadiusAndLowestPoint) {
    const BladeParams p = ft4_blade_48mm();
    const TriangleMesh m = generate_blade(p);
    EXPECT_DOUBLE_EQ(blade_tip_radius(p), 24.0 * kMm);
    double r_max = 0.0;
    double z_min = 1.0;
    double r_at_z_min = 0.0;
    for (const Vec3& v : m.vertices) {
        r_max = std::max(r_max, radius_xy(v));
        if (v.z < z_min) {
            z_min = v.z;
            r_at_z_min = radius_xy(v);
        }
    }
    EXPECT_NEAR(r_max, 24.0 * kMm, 1e-12);
    EXPECT_EQ(z_min, 0.0);
    EXPECT_GT(r_at_z_min, 23.5 * kMm);  // the lowest point is at the tip
}

TEST(MeshBlade, AxialExtentAtTip) {
    const TriangleMesh m = generate_blade(ft4_blade_48mm());
    double lo = 1.0;
    double hi = -1.0;
    for (const Vec3& v : m.vertices) {
        if (radius_xy(v) > 24.0 * kMm - 1e-9) {
            lo = std::min(lo, v.z);
            hi = std::max(hi, v.z);
        }
    }
    EXPECT_NEAR(hi - lo, 9.7 * kMm, 0.02 * 9.7 * kMm);
    EXPECT_NEAR(blade_plate_centre_height(ft4_blade_48mm()), 0.5 * (hi - lo), 1e-12);
}

// Inclination [deg] of the +x arm's upper and lower large faces in the band r +- 0.25 mm.
// `nominal_deg` only separates the large faces (normal near +-m) from the edge strips (normal
// near +-d); the measured angle comes from the triangles alone.
std::pair<double, double> measured_twist(const TriangleMesh& m, double r, double nominal_deg) {
    const double th = nominal_deg * kPi / 180.0;
    const Vec3 m_nominal{0.0, -std::sin(th), std::cos(th)};
    Vec3 top;
    Vec3 bottom;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const auto& tri = m.triangles[t];
        const Vec3 c = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
        if (std::abs(c.x - r) > 0.25 * kMm || std::abs(c.y) > 6.0 * kMm) continue;
        const Vec3 n = triangle_normal(m, static_cast<int>(t));
        if (std::abs(dot(n, m_nominal)) < 0.8) continue;
        const double area = triangle_area(m, static_cast<int>(t));
        (dot(n, m_nominal) > 0.0 ? top : bottom) += area * n;
    }
    return {std::atan2(-top.y, top.z) * 180.0 / kPi, std::atan2(bottom.y, -bottom.z) * 180.0 / kPi};
}

TEST(MeshBlade, TwistMeasuredFromTriangles) {
    const BladeParams p = ft4_blade_48mm();
    const TriangleMesh m = generate_blade(p);
    const std::map<double, double> table = {
        {10.5, 18.0}, {13.5, 30.0}, {16.5, 41.0}, {19.5, 52.0}, {22.5, 59.0}};
    for (const auto& [r_mm, deg] : table) {
        const auto [top, bottom] = measured_twist(m, r_mm * kMm, deg);
        EXPECT_NEAR(top, deg, 0.02 * deg) << "upper face at r = " << r_mm << " mm";
        EXPECT_NEAR(bottom, deg, 0.02 * deg) << "lower face at r = " << r_mm << " mm";
    }
    // Near the hub the plate is flat.
    const auto [top, bottom] = measured_twist(m, 6.0 * kMm, 0.0);
    EXPECT_NEAR(top, 0.0, 0.05);
    EXPECT_NEAR(bottom, 0.0, 0.05);
}

// Connected components by shared vertices.
std::vector<std::vector<int>> components(const TriangleMesh& m) {
    std::vector<int> parent(m.vertices.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&](int v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const auto& t : m.triangles) {
        parent[find(t[1])] = find(t[0]);
        parent[find(t[2])] = find(t[0]);
    }
    std::map<int, std::vector<int>> groups;
    for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
        groups[find(m.triangles[t][0])].push_back(t);
    }
    std::vector<std::vector<int>> out;
    for (auto& [root, tris] : groups) out.push_back(tris);
    return out;
}

TEST(MeshBlade, ClosedOrientedShellsWithExpectedVolume) {
    const BladeParams p = ft4_blade_48mm();
    const TriangleMesh m = generate_blade(p);
    EXPECT_NO_THROW(validate_mesh(m, "blade"));
    EXPECT_TRUE(is_closed_oriented(m));
    const auto shells = components(m);
    EXPECT_EQ(shells.size(), 4u);  // two plates, hub, shaft
    for (const auto& shell : shells) {
        TriangleMesh s;
        s.vertices = m.vertices;
        for (const int t : shell) s.triangles.push_back(m.triangles[t]);
        EXPECT_TRUE(is_closed_oriented(s));
        EXPECT_GT(mesh_signed_volume(s), 0.0);
    }
    // Sum of shell volumes: plates c h (R - root), polygonal cylinders (n/2) r^2 sin(2 pi/n) H.
    const int n = p.circumferential_segments;
    const double polygon = 0.5 * n * std::sin(2.0 * kPi / n);
    const double expected =
        2.0 * p.chord * p.thickness * (blade_tip_radius(p) - p.root_radius) +
        polygon * p.hub_radius * p.hub_radius * p.hub_height +
        polygon * p.shaft_radius * p.shaft_radius * (0.5 * p.hub_height + p.shaft_height);
    EXPECT_NEAR(mesh_signed_volume(m), expected, 0.01 * expected);
}

TEST(MeshBlade, ArmsAreHalfTurnCopies) {
    const TriangleMesh m = generate_blade(ft4_blade_48mm());
    std::set<std::tuple<double, double, double>> plate;
    for (const Vec3& v : m.vertices) {
        if (radius_xy(v) > 5.5 * kMm) plate.insert({v.x, v.y, v.z});
    }
    ASSERT_GT(plate.size(), 100u);
    for (const auto& [x, y, z] : plate) {
        EXPECT_TRUE(plate.count({-x, -y, z})) << x << " " << y << " " << z;
    }
    // Chord rises towards +y on the +x arm.
    double z_at_plus_y = 0.0;
    double z_at_minus_y = 0.0;
    for (const auto& [x, y, z] : plate) {
        if (x > 20.0 * kMm && y > 1.5 * kMm) z_at_plus_y = std::max(z_at_plus_y, z);
        if (x > 20.0 * kMm && y < -1.5 * kMm) z_at_minus_y = std::max(z_at_minus_y, z);
    }
    EXPECT_GT(z_at_plus_y, z_at_minus_y + 3.0 * kMm);
}

TEST(MeshBlade, HubAndShaftPlacement) {
    const BladeParams p = ft4_blade_48mm();
    const TriangleMesh m = generate_blade(p);
    const double zc = blade_plate_centre_height(p);
    double hub_lo = 1.0;
    double top = -1.0;
    for (const Vec3& v : m.vertices) {
        if (std::abs(radius_xy(v) - p.hub_radius) < 1e-12) hub_lo = std::min(hub_lo, v.z);
        top = std::max(top, v.z);
    }
    EXPECT_NEAR(hub_lo, zc - 0.5 * p.hub_height, 1e-12);
    EXPECT_NEAR(top, zc + 0.5 * p.hub_height + p.shaft_height, 1e-12);
    EXPECT_GT(hub_lo, 0.0);
}

TEST(MeshBlade, Small23_5mmBlade) {
    const BladeParams p = ft4_blade_23_5mm();
    EXPECT_NEAR(blade_tip_radius(p), 11.75 * kMm, 1e-15);
    EXPECT_NEAR(p.twist.back().first, 23.5 * 23.5 / 48.0 * kMm, 1e-15);
    EXPECT_NEAR(p.shaft_radius, 3.5 * 23.5 / 48.0 * kMm, 1e-15);
    const TriangleMesh m = generate_blade(p);
    EXPECT_TRUE(is_closed_oriented(m));
    double r_max = 0.0;
    for (const Vec3& v : m.vertices) r_max = std::max(r_max, radius_xy(v));
    EXPECT_NEAR(r_max, 11.75 * kMm, 1e-12);
    const auto [top, bottom] = measured_twist(m, 16.5 * 23.5 / 48.0 * kMm, 41.0);
    EXPECT_NEAR(top, 41.0, 0.02 * 41.0);
    EXPECT_NEAR(bottom, 41.0, 0.02 * 41.0);
}

TEST(MeshBlade, RejectsBadParameters) {
    const auto expect_bad = [](BladeParams p, const char* needle) {
        try {
            (void)generate_blade(p);
            FAIL() << "expected InputError for " << needle;
        } catch (const InputError& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find("blade parameters"), std::string::npos) << msg;
            EXPECT_NE(msg.find(needle), std::string::npos) << msg;
        }
    };
    BladeParams p = ft4_blade_48mm();
    p.diameter = -1.0;
    expect_bad(p, "diameter");
    p = ft4_blade_48mm();
    p.shaft_radius = 6.0e-3;
    expect_bad(p, "shaft_radius");
    p = ft4_blade_48mm();
    p.twist = {{0.01, 10.0}, {0.009, 20.0}};
    expect_bad(p, "increase");
    p = ft4_blade_48mm();
    p.twist.clear();
    expect_bad(p, "empty");
    p = ft4_blade_48mm();
    p.hub_height = 20.0e-3;
    expect_bad(p, "below");
    p = ft4_blade_48mm();
    p.chord = 60.0e-3;
    expect_bad(p, "too wide");
}

}  // namespace
}  // namespace rheo
