// liggghts_features.h: LIGGGHTS 3.8's sphere - triangle mesh contact rule, for the compatible
// mode `[contact] mesh_features = "liggghts"` (docs/validation-liggghts.md rule 1, docs/config.md).
//
// Design note. rheodem's own rule (sphere_mesh_contact.h) keeps the contacts a smooth surface
// would give: one per smooth patch, an edge or vertex only when the centre is in its Voronoi
// region, contacts within 20 degrees merged. LIGGGHTS instead treats every triangle on its own
// and decides once, from the topology, which edges and corners may carry a contact ("active"):
//   edges    an edge shared by two triangles that are not coplanar (|n1 . n2| < 1 - tolerance)
//            is active on the one with the higher id only; shared by two coplanar triangles it
//            is active on neither (unless they overlap, folded onto each other: then as if not
//            coplanar); an edge of one triangle only is active. Pairs are taken in ascending
//            order (a triangle against every lower one), so an edge of three or more triangles
//            ends as its last pair left it.
//   corners  a vertex is active on the incident triangle with the highest id, unless none of
//            the edges of the incident triangles at that vertex is active or two of those edges
//            with different far ends are colinear (|e1 . e2| > 1 - tolerance): then on none.
// (read in LIGGGHTS-PUBLIC surface_mesh_I.h, buildNeighbours / handleSharedEdge / handleCorner;
// no code of it is used.) Per triangle the closest feature to the centre is found
// (closest_point.h); if it is an inactive edge or corner the triangle gives no contact,
// otherwise it touches when the distance is below the radius, from either side of the plane
// (LIGGGHTS meshes are two-sided). Every touching triangle is a contact: neighbours are not
// consulted and nothing is merged. What LIGGGHTS then drops depends on the contacts of the
// previous step (a new face contact next to a coplanar one already handled in this step), so
// that part lives with the contact history in dynamics/mesh_batch.h.
//
// The tolerance is [contact] mesh_coplanar_tolerance; LIGGGHTS's default is 1e-5
// (`fix mesh/surface ... curvature`).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/vec3.h"
#include "mesh/mesh_topology.h"
#include "mesh/sphere_mesh_contact.h"
#include "mesh/triangle_mesh.h"

namespace rheo {

// Which edges and corners of each triangle may carry a contact, by LIGGGHTS's rules (above).
struct FeatureActivity {
    std::vector<std::array<bool, 3>> edge;    // edge k (vertex k -> k + 1) of triangle t
    std::vector<std::array<bool, 3>> corner;  // vertex k of triangle t
};

FeatureActivity build_feature_activity(const TriangleMesh& mesh, const MeshTopology& topology,
                                       double coplanar_tolerance);

// Every triangle of `candidate_triangles` (ascending, each once, every triangle within `radius`
// of the centre among them) whose closest feature is active and within reach, in candidate
// order; returns the number of contacts, or the number of slots needed when `out` is too small
// (then `out` holds the first out.size()). Never allocates.
int collide_sphere_mesh_per_triangle(const Vec3& centre, double radius, const TriangleMesh& mesh,
                                     const MeshTopology& topology, const FeatureActivity& activity,
                                     std::span<const int> candidate_triangles, std::span<MeshContact> out);

}  // namespace rheo
