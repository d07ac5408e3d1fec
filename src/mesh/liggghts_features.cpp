// liggghts_features.cpp: see liggghts_features.h.
#include "mesh/liggghts_features.h"

#include <cmath>

#include "mesh/closest_point.h"

namespace rheo {

namespace {

const Vec3& vertex_of(const TriangleMesh& mesh, int t, int k) {
    return mesh.vertices[static_cast<std::size_t>(mesh.triangles[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)])];
}

int local_vertex(const TriangleMesh& mesh, int t, int v) {
    const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k)
        if (tri[static_cast<std::size_t>(k)] == v) return k;
    return -1;
}

// Local index of the edge of t between vertices a and b (either order), or -1.
int local_edge(const TriangleMesh& mesh, int t, int a, int b) {
    const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) {
        const int u = tri[static_cast<std::size_t>(k)], w = tri[static_cast<std::size_t>((k + 1) % 3)];
        if ((u == a && w == b) || (u == b && w == a)) return k;
    }
    return -1;
}

// Two coplanar triangles sharing edge (ti, ki) / (tj, kj) "overlap" when their third vertices lie
// on the same side of the edge within the plane (folded onto each other).
bool coplanar_overlap(const TriangleMesh& mesh, const MeshTopology& topo, int ti, int ki, int tj, int kj) {
    const Vec3& p0 = vertex_of(mesh, ti, ki);
    const Vec3 e = vertex_of(mesh, ti, (ki + 1) % 3) - p0;
    const Vec3 in_plane = cross(e, topo.normals[static_cast<std::size_t>(ti)]);
    const double di = dot(vertex_of(mesh, ti, (ki + 2) % 3) - p0, in_plane);
    const double dj = dot(vertex_of(mesh, tj, (kj + 2) % 3) - p0, in_plane);
    return di * dj > 0.0;
}

}  // namespace

FeatureActivity build_feature_activity(const TriangleMesh& mesh, const MeshTopology& topology,
                                       double coplanar_tolerance) {
    const std::size_t nt = mesh.triangles.size();
    const double curvature = 1.0 - coplanar_tolerance;
    FeatureActivity act;
    act.edge.assign(nt, {true, true, true});
    act.corner.assign(nt, {true, true, true});

    // Shared edges: each pair (higher, lower) once, in ascending order of the higher id.
    for (int e = 0; e < topology.edge_count(); ++e) {
        const auto tris = topology.triangles_of_edge(e);
        if (tris.size() < 2) continue;
        const int a = topology.edge_vertices[static_cast<std::size_t>(e)][0];
        const int b = topology.edge_vertices[static_cast<std::size_t>(e)][1];
        for (std::size_t i = 1; i < tris.size(); ++i) {
            for (std::size_t j = 0; j < i; ++j) {
                const int ti = tris[i], tj = tris[j];  // tj < ti
                if (ti == tj) continue;
                const int ki = local_edge(mesh, ti, a, b), kj = local_edge(mesh, tj, a, b);
                const bool coplanar = std::fabs(dot(topology.normals[static_cast<std::size_t>(ti)],
                                                    topology.normals[static_cast<std::size_t>(tj)])) >= curvature;
                const auto si = static_cast<std::size_t>(ti), sj = static_cast<std::size_t>(tj);
                if (!coplanar || coplanar_overlap(mesh, topology, ti, ki, tj, kj)) {
                    act.edge[si][static_cast<std::size_t>(ki)] = true;  // the higher id owns it
                    act.edge[sj][static_cast<std::size_t>(kj)] = false;
                } else {
                    act.edge[si][static_cast<std::size_t>(ki)] = false;
                    act.edge[sj][static_cast<std::size_t>(kj)] = false;
                }
            }
        }
    }

    // Corners: over the triangles incident to the vertex, their two edges at it.
    for (int v = 0; v < static_cast<int>(mesh.vertices.size()); ++v) {
        const auto tris = topology.triangles_of_vertex(v);
        if (tris.empty()) continue;
        bool any_active = false, colinear = false;
        int max_id = -1;
        for (const int t : tris) {
            const int k = local_vertex(mesh, t, v);
            if (k < 0) continue;
            max_id = std::max(max_id, t);
            const auto st = static_cast<std::size_t>(t);
            any_active = any_active || act.edge[st][static_cast<std::size_t>(k)] ||
                         act.edge[st][static_cast<std::size_t>((k + 2) % 3)];
        }
        // Edge directions at v (unit) with their far ends; colinear pairs with different ends.
        for (std::size_t i = 0; i < tris.size() && !colinear; ++i) {
            const int ti = tris[i], ki = local_vertex(mesh, ti, v);
            for (int si = 0; si < 2 && !colinear; ++si) {
                const int fi = mesh.triangles[static_cast<std::size_t>(ti)][static_cast<std::size_t>(si == 0 ? (ki + 1) % 3 : (ki + 2) % 3)];
                const Vec3 ui = normalized(mesh.vertices[static_cast<std::size_t>(fi)] - mesh.vertices[static_cast<std::size_t>(v)]);
                for (std::size_t j = i; j < tris.size() && !colinear; ++j) {
                    const int tj = tris[j], kj = local_vertex(mesh, tj, v);
                    for (int sj = (j == i ? si + 1 : 0); sj < 2 && !colinear; ++sj) {
                        const int fj = mesh.triangles[static_cast<std::size_t>(tj)][static_cast<std::size_t>(sj == 0 ? (kj + 1) % 3 : (kj + 2) % 3)];
                        if (fj == fi) continue;
                        const Vec3 uj = normalized(mesh.vertices[static_cast<std::size_t>(fj)] - mesh.vertices[static_cast<std::size_t>(v)]);
                        colinear = std::fabs(dot(ui, uj)) > curvature;
                    }
                }
            }
        }
        for (const int t : tris) {
            const int k = local_vertex(mesh, t, v);
            if (k < 0) continue;
            act.corner[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] = !colinear && any_active && t == max_id;
        }
    }
    return act;
}

int collide_sphere_mesh_per_triangle(const Vec3& centre, double radius, const TriangleMesh& mesh,
                                     const MeshTopology& topology, const FeatureActivity& activity,
                                     std::span<const int> candidate_triangles, std::span<MeshContact> out) {
    if (!(radius > 0.0) || !is_finite(centre)) return 0;
    int count = 0;
    for (const int t : candidate_triangles) {
        const auto st = static_cast<std::size_t>(t);
        const Vec3& a = vertex_of(mesh, t, 0);
        const Vec3& n = topology.normals[st];
        const double d = dot(centre - a, n);
        if (!(std::fabs(d) < radius)) continue;
        if (ball_clear_of_sphere(centre, radius, d, topology.centroids[st], topology.bound_radii[st])) continue;
        const TriangleClosest cp = closest_point_on_triangle(centre, a, vertex_of(mesh, t, 1), vertex_of(mesh, t, 2),
                                                             kFaceBarycentricTolerance);
        MeshContact c{t, cp.feature, {}, {}, 0.0};
        double dist = 0.0;
        if (is_face(cp.feature)) {
            c.point = centre - d * n;
            c.normal = d < 0.0 ? -n : n;
            dist = std::fabs(d);
        } else {
            if (is_edge(cp.feature) && !activity.edge[st][static_cast<std::size_t>(edge_index(cp.feature))]) continue;
            if (is_vertex(cp.feature) && !activity.corner[st][static_cast<std::size_t>(vertex_index(cp.feature))])
                continue;
            const Vec3 gap = centre - cp.point;
            const double d2 = norm2(gap);
            if (!(d2 < radius * radius)) continue;
            dist = std::sqrt(d2);
            c.point = cp.point;
            c.normal = dist > 0.0 ? gap / dist : (d < 0.0 ? -n : n);
        }
        c.overlap = radius - dist;
        if (static_cast<std::size_t>(count) < out.size()) out[static_cast<std::size_t>(count)] = c;
        ++count;
    }
    return count;
}

}  // namespace rheo
