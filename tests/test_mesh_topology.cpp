// test_mesh_topology.cpp: neighbours, coplanar flags, vertex CSR, flat vertices, closedness.
//
// Design note. A flat square of two triangles, a folded pair, an octahedron (closed) and a
// non-manifold fin cover the cases the contact code depends on.
#include <gtest/gtest.h>

#include "mesh/mesh_topology.h"

namespace rheo {
namespace {

TriangleMesh square() {
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

TriangleMesh octahedron() {
    TriangleMesh m;
    m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                   {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    return m;
}

TEST(MeshTopology, FlatSquare) {
    const MeshTopology t = build_mesh_topology(square());
    EXPECT_EQ(t.neighbours[0], (std::array<int, 3>{-1, -1, 1}));  // edge 2 of t0 is 2-0
    EXPECT_EQ(t.neighbours[1], (std::array<int, 3>{0, -1, -1}));   // edge 0 of t1 is 0-2
    EXPECT_TRUE(t.coplanar[0][2]);
    EXPECT_TRUE(t.coplanar[1][0]);
    EXPECT_FALSE(t.coplanar[0][0]);
    EXPECT_EQ(t.edge_count(), 5);
    EXPECT_EQ(t.normals[0], (Vec3{0, 0, 1}));
    const auto v0 = t.triangles_of_vertex(0);
    ASSERT_EQ(v0.size(), 2u);
    EXPECT_EQ(v0[0], 0);
    EXPECT_EQ(v0[1], 1);
    EXPECT_EQ(t.triangles_of_vertex(1).size(), 1u);
    for (int v = 0; v < 4; ++v) {
        EXPECT_TRUE(t.is_flat(v)) << v;  // boundary vertices of a flat mesh count as flat
    }
    EXPECT_FALSE(is_closed_oriented(square()));
}

TEST(MeshTopology, FoldedPairIsNotCoplanar) {
    TriangleMesh m = square();
    m.vertices[3].z = 0.5;
    const MeshTopology t = build_mesh_topology(m);
    EXPECT_EQ(t.neighbours[0][2], 1);
    EXPECT_FALSE(t.coplanar[0][2]);
    EXPECT_FALSE(t.is_flat(0));
    EXPECT_TRUE(t.is_flat(1));  // only one triangle
}

TEST(MeshTopology, InconsistentOrientationIsNotCoplanar) {
    TriangleMesh m = square();
    m.triangles[1] = {0, 3, 2};
    const MeshTopology t = build_mesh_topology(m);
    EXPECT_EQ(t.neighbours[0][2], 1);
    EXPECT_FALSE(t.coplanar[0][2]);
}

TEST(MeshTopology, ClosedOctahedron) {
    const TriangleMesh m = octahedron();
    EXPECT_TRUE(is_closed_oriented(m));
    const MeshTopology t = build_mesh_topology(m);
    EXPECT_EQ(t.edge_count(), 12);
    for (std::size_t tri = 0; tri < m.triangles.size(); ++tri) {
        for (int k = 0; k < 3; ++k) {
            const int n = t.neighbours[tri][k];
            ASSERT_GE(n, 0);
            EXPECT_FALSE(t.coplanar[tri][k]);
            // Symmetric: n lists tri across the same edge id.
            const int e = t.edge_ids[tri][k];
            bool found = false;
            for (int k2 = 0; k2 < 3; ++k2) {
                found = found || (t.neighbours[n][k2] == static_cast<int>(tri) &&
                                  t.edge_ids[n][k2] == e);
            }
            EXPECT_TRUE(found);
        }
    }
    for (int v = 0; v < 6; ++v) {
        EXPECT_EQ(t.triangles_of_vertex(v).size(), 4u);
        EXPECT_FALSE(t.is_flat(v));
    }
    TriangleMesh flipped = m;
    std::swap(flipped.triangles[3][0], flipped.triangles[3][1]);
    EXPECT_FALSE(is_closed_oriented(flipped));
}

TEST(MeshTopology, NonManifoldEdgeHasNoNeighbour) {
    TriangleMesh m = square();
    m.vertices.push_back({0.5, 0.5, 1.0});
    m.triangles.push_back({0, 2, 4});  // third triangle on edge 0-2
    const MeshTopology t = build_mesh_topology(m);
    EXPECT_EQ(t.neighbours[0][2], -1);
    EXPECT_FALSE(t.coplanar[0][2]);
    const auto tris = t.triangles_of_edge(t.edge_ids[0][2]);
    ASSERT_EQ(tris.size(), 3u);
    EXPECT_EQ(tris[0], 0);
    EXPECT_EQ(tris[1], 1);
    EXPECT_EQ(tris[2], 2);
}

}  // namespace
}  // namespace rheo
