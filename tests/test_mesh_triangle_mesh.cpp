// test_mesh_triangle_mesh.cpp: normals, areas, boxes, volume, welding and validation.
//
// Design note. Small hand-made meshes whose answers are known exactly; validation errors must
// name the source and the offending triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "mesh/triangle_mesh.h"

namespace rheo {
namespace {

TriangleMesh unit_tetrahedron() {
    // Outward-oriented tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1); volume 1/6.
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return m;
}

TEST(MeshTriangle, NormalFollowsRightHandRule) {
    const Vec3 n = triangle_normal({0, 0, 0}, {2, 0, 0}, {0, 3, 0});
    EXPECT_EQ(n, (Vec3{0, 0, 1}));
    const Vec3 m = triangle_normal({0, 0, 0}, {0, 3, 0}, {2, 0, 0});
    EXPECT_EQ(m, (Vec3{0, 0, -1}));
    EXPECT_DOUBLE_EQ(triangle_area({0, 0, 0}, {2, 0, 0}, {0, 3, 0}), 3.0);
}

TEST(MeshTriangle, DegenerateHasZeroNormal) {
    EXPECT_TRUE(triangle_degenerate({0, 0, 0}, {1, 1, 1}, {2, 2, 2}));
    EXPECT_TRUE(triangle_degenerate({1, 1, 1}, {1, 1, 1}, {1, 1, 1}));
    EXPECT_EQ(triangle_normal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), Vec3{});
    EXPECT_FALSE(triangle_degenerate({0, 0, 0}, {1, 0, 0}, {0, 1e-9, 0}));
}

TEST(MeshTriangle, BoundingBoxAndVolume) {
    const TriangleMesh m = unit_tetrahedron();
    const MeshAabb b = bounding_box(m);
    EXPECT_EQ(b.lo, (Vec3{0, 0, 0}));
    EXPECT_EQ(b.hi, (Vec3{1, 1, 1}));
    const MeshAabb t = triangle_bounding_box(m, 3);
    EXPECT_EQ(t.lo, (Vec3{0, 0, 0}));
    EXPECT_EQ(t.hi, (Vec3{1, 1, 1}));
    EXPECT_NEAR(mesh_signed_volume(m), 1.0 / 6.0, 1e-15);
    EXPECT_TRUE(bounding_box(TriangleMesh{}).empty());
}

TEST(MeshWeld, ExactMergesEqualCoordinatesOnly) {
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {-0.0, 1, 0},
                  {1, 1e-300, 0}};
    m.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 4, 2}};
    EXPECT_EQ(weld_vertices(m, 0.0), 2);
    ASSERT_EQ(m.vertices.size(), 5u);
    EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
    EXPECT_EQ(m.triangles[1], (std::array<int, 3>{1, 3, 2}));  // -0 == +0
    EXPECT_EQ(m.triangles[2], (std::array<int, 3>{4, 3, 2}));  // 1e-300 is not 0
}

TEST(MeshWeld, ToleranceMergesToLowestKeptVertex) {
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-7, 0, 0}, {1, 5e-7, 0}, {0, 1, 2e-6}};
    m.triangles = {{0, 1, 2}, {3, 4, 5}};
    EXPECT_EQ(weld_vertices(m, 1e-6), 2);
    ASSERT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 1, 3}));
    EXPECT_THROW(weld_vertices(m, -1.0), std::invalid_argument);
}

TEST(MeshWeld, DeterministicAcrossRuns) {
    TriangleMesh a;
    for (int i = 0; i < 200; ++i) {
        const double x = std::fmod(i * 0.1234567, 1.0);
        const double y = std::fmod(i * 0.7654321, 1.0);
        a.vertices.push_back({x, y, 0.0});
        a.vertices.push_back({x + 1e-9, y, 0.0});
    }
    for (int i = 0; i + 2 < static_cast<int>(a.vertices.size()); i += 3) {
        a.triangles.push_back({i, i + 1, i + 2});
    }
    TriangleMesh b = a;
    weld_vertices(a, 1e-8);
    weld_vertices(b, 1e-8);
    EXPECT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(a.triangles, b.triangles);
    EXPECT_EQ(a.vertices.size(), 200u);
}

TEST(MeshValidate, AcceptsGoodMesh) {
    EXPECT_NO_THROW(validate_mesh(unit_tetrahedron(), "tet.stl"));
}

void expect_input_error(const TriangleMesh& m, const std::string& needle) {
    try {
        validate_mesh(m, "walls/floor.stl");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("walls/floor.stl"), std::string::npos) << msg;
        EXPECT_NE(msg.find(needle), std::string::npos) << msg;
    }
}

TEST(MeshValidate, RejectsBadMeshes) {
    expect_input_error(TriangleMesh{}, "no triangles");
    TriangleMesh nan_mesh = unit_tetrahedron();
    nan_mesh.vertices[2].y = std::numeric_limits<double>::quiet_NaN();
    expect_input_error(nan_mesh, "vertex 2");
    TriangleMesh inf_mesh = unit_tetrahedron();
    inf_mesh.vertices[1].x = std::numeric_limits<double>::infinity();
    expect_input_error(inf_mesh, "non-finite");
    TriangleMesh degenerate = unit_tetrahedron();
    degenerate.vertices.push_back({2, 2, 2});
    degenerate.vertices.push_back({4, 4, 4});
    degenerate.triangles.push_back({0, 4, 5});
    expect_input_error(degenerate, "triangle 4 is degenerate");
    TriangleMesh repeated = unit_tetrahedron();
    repeated.triangles[1] = {1, 1, 3};
    expect_input_error(repeated, "triangle 1 is degenerate");
    TriangleMesh range = unit_tetrahedron();
    range.triangles[2] = {0, 7, 2};
    expect_input_error(range, "triangle 2 refers to vertex 7");
}

}  // namespace
}  // namespace rheo
