// vessel.cpp: see vessel.h.
#include "mesh/vessel.h"

#include <cmath>

namespace rheo {

TriangleMesh generate_vessel_mesh(double diameter, double height, double floor_z, int segments) {
    TriangleMesh m;
    const double rv = 0.5 * diameter / std::cos(M_PI / segments);
    // Floor: a fan around the centre, normal +z (counter-clockwise seen from above).
    m.vertices.push_back({0, 0, floor_z});
    for (int k = 0; k < segments; ++k) {
        const double a = 2 * M_PI * k / segments;
        m.vertices.push_back({rv * std::cos(a), rv * std::sin(a), floor_z});
    }
    for (int k = 0; k < segments; ++k) m.triangles.push_back({0, 1 + k, 1 + (k + 1) % segments});
    // Wall: one row of quads from the floor ring to a top ring, normals towards the axis.
    const int top = static_cast<int>(m.vertices.size());
    for (int k = 0; k < segments; ++k) {
        const double a = 2 * M_PI * k / segments;
        m.vertices.push_back({rv * std::cos(a), rv * std::sin(a), floor_z + height});
    }
    for (int k = 0; k < segments; ++k) {
        const int b0 = 1 + k, b1 = 1 + (k + 1) % segments, t0 = top + k, t1 = top + (k + 1) % segments;
        m.triangles.push_back({b0, t0, b1});
        m.triangles.push_back({b1, t0, t1});
    }
    return m;
}

}  // namespace rheo
