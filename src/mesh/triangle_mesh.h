// triangle_mesh.h: the indexed triangle mesh used for walls, vessels and the blade.
//
// Design note. A TriangleMesh is a plain pair of arrays: vertex positions in metres and
// triangles as three vertex indices. The vertex order of a triangle defines its front side by
// the right-hand rule, n = (v1 - v0) x (v2 - v0) / |...|; contact (sphere_mesh_contact.h) is
// one-sided by default, so a mesh must face the particles. Meshes are static in their own body
// frame; the owner of a moving body transforms particle positions into that frame instead of
// moving vertices. Everything here is deterministic: welding processes vertices in index order
// and uses ordered containers only.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace rheo {

struct TriangleMesh {
    std::vector<Vec3> vertices;                  // positions [m]
    std::vector<std::array<int, 3>> triangles;   // indices into vertices, front side by RH rule
};

// Axis-aligned box [lo, hi]. An empty box has lo > hi in every component.
struct MeshAabb {
    Vec3 lo{1.0e300, 1.0e300, 1.0e300};
    Vec3 hi{-1.0e300, -1.0e300, -1.0e300};

    void expand(const Vec3& p) noexcept;
    bool empty() const noexcept { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
};

// A triangle counts as degenerate when twice its area is at most this fraction of the square of
// its longest edge (|e1 x e2| <= 1e-12 * l_max^2): below that the normal is not reliable.
inline constexpr double kDegenerateRelativeArea = 1.0e-12;

// Area vector (v1 - v0) x (v2 - v0): its length is twice the area, its direction the normal.
Vec3 triangle_area_vector(const Vec3& a, const Vec3& b, const Vec3& c) noexcept;
// Unit normal by the right-hand rule of the vertex order; the zero vector if degenerate.
Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c) noexcept;
Vec3 triangle_normal(const TriangleMesh& mesh, int triangle) noexcept;
double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) noexcept;
double triangle_area(const TriangleMesh& mesh, int triangle) noexcept;
// True when the triangle has zero area in the sense of kDegenerateRelativeArea.
bool triangle_degenerate(const Vec3& a, const Vec3& b, const Vec3& c) noexcept;

// Box of all vertices (also unreferenced ones); empty box for an empty mesh.
MeshAabb bounding_box(const TriangleMesh& mesh) noexcept;
MeshAabb triangle_bounding_box(const TriangleMesh& mesh, int triangle) noexcept;

// Enclosed volume by the divergence theorem, V = sum (v0 . (v1 x v2)) / 6. Positive for a closed
// mesh whose triangles face outward; meaningless for an open mesh.
double mesh_signed_volume(const TriangleMesh& mesh) noexcept;

// Merge vertices that lie within `tolerance` (Euclidean distance, metres) of an earlier kept
// vertex. Vertices are visited in index order; each one is mapped to the lowest-index kept vertex
// within tolerance, or kept itself. tolerance == 0 merges bit-equal coordinates (+0 == -0).
// Non-finite vertices are never merged. Triangle indices are remapped, the kept vertices keep
// their relative order. Returns the number of vertices removed. Throws std::invalid_argument for
// a negative or non-finite tolerance.
int weld_vertices(TriangleMesh& mesh, double tolerance);

// Throws InputError naming `source_name` when the mesh cannot be used: no triangles, a vertex
// index out of range, a non-finite vertex, or a degenerate (zero-area) triangle (the message
// names the triangle index).
void validate_mesh(const TriangleMesh& mesh, const std::string& source_name);

}  // namespace rheo
