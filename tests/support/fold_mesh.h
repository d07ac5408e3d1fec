// fold_mesh.h: the two-strip fold of the mesh contact tests (test_mesh_contact.cpp,
// test_mesh_semantics.cpp).
#pragma once

#include <cmath>

#include "mesh/triangle_mesh.h"

namespace rheo::test {

// Two flat strips meeting at x = 0 along y, the fold angle between their normals `fold_deg`
// (normals up): a ridge z = -|x| tan(fold/2) (convex seen from +z) or a valley z = +|x| tan.
// Triangles 0, 1 on x < 0 (face A), 2, 3 on x > 0 (face B); the fold edge (vertices 1, 4) is
// shared by 0 and 3.
inline TriangleMesh fold(double fold_deg, bool ridge, double L = 2e-3) {
    const double s = (ridge ? -1.0 : 1.0) * std::tan(0.5 * fold_deg * M_PI / 180.0);
    TriangleMesh m;
    m.vertices = {{-L, -L, s * L}, {0, -L, 0}, {L, -L, s * L}, {-L, L, s * L}, {0, L, 0}, {L, L, s * L}};
    m.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
    return m;
}

}  // namespace rheo::test
