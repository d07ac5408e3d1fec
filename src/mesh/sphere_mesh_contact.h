// sphere_mesh_contact.h: sphere - triangle mesh narrow phase with feature de-duplication.
//
// Design note. A sphere that rests on a triangulated plane touches several triangles: the one
// under its centre on its face, and neighbours on their edges and vertices. Summing all of them
// would make a triangulated floor push harder than an analytic plane, and the total would jump
// whenever the centre crosses an edge. The rules below keep the contacts a smooth surface
// would give. For each candidate triangle t the closest point to the centre c and its
// region are found (closest_point.h, face when all barycentric coordinates are >= -1e-12); t
// touches when the distance is < radius and, for one-sided meshes (default), c is not behind
// t's plane (n . (c - v0) >= 0). Then:
//   face    kept unless a coplanar triangle sharing a vertex or edge with t also has a face
//           contact and wins: larger minimum barycentric coordinate (more inside), tie -> lower
//           id. Coplanar triangles through a common point have the same plane, so the contact
//           is the same and exactly one survives (a centre over a shared edge or vertex).
//   edge    dropped if the edge is shared by coplanar triangles; dropped unless every other
//           triangle on the edge that touches the sphere reports this same edge as its closest
//           feature (so it is dropped when an adjacent triangle has a face contact, and also
//           when it has a nearer edge or vertex: then the edge is an interior fold line inside
//           the contact patch, not the closest feature); counted once, on the lowest id.
//   vertex  dropped if the vertex is flat; dropped unless every incident triangle that touches
//           the sphere reports this vertex (none has a face or edge contact); counted once, on
//           the lowest incident id.
//   A triangle culled by the one-sided test does not object: next to an edge or corner
//   sharper than 90 degrees the centre can lie in the feature's region behind one face.
//   For convex edges and corners "every touching neighbour reports it" is exactly the test
//   that the centre lies in the feature's Voronoi region. It is stricter than "no adjacent
//   face contact", which on a curved, faceted surface (the twisted blade) keeps one spurious
//   edge contact per fold line inside the contact patch, each with a tilted normal.
// Last, a smooth-surface merge: of contacts whose normals differ by less than 20 degrees
// (n1 . n2 >= smooth_cos) only the deepest is kept (tie -> lower triangle id). A sphere in a
// shallow concave fold of a faceted surface (blade plate, faceted vessel wall) is inside the
// face regions of both facets and would otherwise get two face contacts of nearly the same
// depth: twice the force. Genuinely distinct contacts of one sphere (a concave corner, the
// plate against the hub) differ by far more than 20 degrees. smooth_cos > 1 switches it off.
// The state of neighbours is recomputed on demand from the geometry, so the result does not
// depend on which neighbours are in the candidate list or in what order candidates come; the
// candidates only decide which triangles may emit. They must hold every triangle within
// `radius` of the centre (MeshGrid::query_sphere guarantees it) and no id twice.
//
// Contact geometry: face: point = c - d n, normal = n (or -n from behind when two-sided),
// overlap = radius - |d|, with d = n . (c - v0); edge/vertex: point = closest point,
// normal = (c - point) / |c - point|, overlap = radius - |c - point|. On a flat floor at z = 0
// this is bit-for-bit the analytic plane: n = (0,0,1), d = c.z.
#pragma once

#include <span>

#include "core/vec3.h"
#include "mesh/closest_point.h"
#include "mesh/mesh_topology.h"
#include "mesh/triangle_mesh.h"

namespace rheo {

// Barycentric slack for face classification (dimensionless, i.e. relative to the triangle).
inline constexpr double kFaceBarycentricTolerance = 1.0e-12;
// cos(20 deg): contacts with normals closer than this are one contact of a smooth surface.
inline constexpr double kSmoothSurfaceCos = 0.93969262078590838;

struct MeshContact {
    int triangle = -1;
    TriangleFeature feature = TriangleFeature::Face;
    Vec3 point;           // contact point on the mesh (mesh frame)
    Vec3 normal;          // unit, from the contact point towards the sphere centre
    double overlap = 0.0; // radius - distance, > 0
};

// Writes the de-duplicated contacts of the sphere (centre, radius) with the mesh into `out`,
// sorted by triangle id, and returns their number. Never allocates. If `out` is too small, the
// return value is the number of slots needed (> out.size(), counted before the smooth-surface
// merge) and `out` holds the first out.size() contacts found, unsorted and unmerged: enlarge
// and call again. two_sided = true lets triangles push from both sides (open sheets); the
// default one-sided mode ignores a triangle whose plane has the centre strictly behind it, which
// is what closed, outward-oriented meshes (thin blade plates!) need.
int collide_sphere_mesh(const Vec3& centre, double radius, const TriangleMesh& mesh,
                        const MeshTopology& topology, std::span<const int> candidate_triangles,
                        std::span<MeshContact> out, bool two_sided = false,
                        double smooth_cos = kSmoothSurfaceCos);

}  // namespace rheo
