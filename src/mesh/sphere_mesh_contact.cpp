// sphere_mesh_contact.cpp: the de-duplication rules of sphere_mesh_contact.h.
//
// Design note. The rules need to know what neighbouring triangles see. Instead of a scratch
// table over the candidates (which would allocate or need a size bound), the state of any
// triangle is recomputed on demand by probe(): the closest point costs a few dozen flops and a
// triangle has only a handful of neighbours, so the extra work is small and the function stays
// allocation-free, re-entrant and independent of candidate order.
#include "mesh/sphere_mesh_contact.h"

#include <algorithm>
#include <cmath>

namespace rheo {

namespace {

struct Probe {
    bool touching = false;
    TriangleFeature feature = TriangleFeature::Face;
    Vec3 point;
    Vec3 normal;
    double distance = 0.0;
    double min_bary = 0.0;
};

class SphereMeshCollider {
public:
    SphereMeshCollider(const Vec3& centre, double radius, const TriangleMesh& mesh,
                       const MeshTopology& topology, bool two_sided)
        : c_(centre), r_(radius), mesh_(mesh), topo_(topology), two_sided_(two_sided) {}

    // Closest feature of triangle t and whether it touches the sphere.
    Probe probe(int t) const {
        Probe p;
        const auto& tri = mesh_.triangles[static_cast<std::size_t>(t)];
        const Vec3& a = vertex(tri[0]);
        const Vec3& n = topo_.normals[static_cast<std::size_t>(t)];
        const double d = dot(c_ - a, n);  // signed distance of the centre from the plane
        if ((!two_sided_ && d < 0.0) || !(std::abs(d) < r_)) {
            return p;  // behind a one-sided triangle, or the whole plane is out of reach
        }
        // Near a faceted surface most candidates are coplanar neighbours of the touched facet:
        // their plane is in reach, their area is not (closest_point.h, ball_clear_of_sphere).
        if (ball_clear_of_sphere(c_, r_, d, topo_.centroids[static_cast<std::size_t>(t)],
                                 topo_.bound_radii[static_cast<std::size_t>(t)])) {
            return p;
        }
        const TriangleClosest cp = closest_point_on_triangle(c_, a, vertex(tri[1]), vertex(tri[2]),
                                                             kFaceBarycentricTolerance);
        p.feature = cp.feature;
        p.min_bary = cp.min_bary();
        if (is_face(cp.feature)) {
            // Project with the unit normal so that point, normal and overlap agree exactly.
            p.point = c_ - d * n;
            p.normal = d < 0.0 ? -n : n;
            p.distance = std::abs(d);
            p.touching = true;
            return p;
        }
        const Vec3 gap = c_ - cp.point;
        const double d2 = norm2(gap);
        if (!(d2 < r_ * r_)) {
            return p;
        }
        p.point = cp.point;
        p.distance = std::sqrt(d2);
        // Centre exactly on the feature: no direction from the gap, fall back to the face normal.
        p.normal = p.distance > 0.0 ? gap / p.distance : (d < 0.0 ? -n : n);
        p.touching = true;
        return p;
    }

    // Face rule: t (with face probe p) loses to a coplanar vertex- or edge-neighbour that also
    // has a face contact and is more inside (larger minimum barycentric), tie -> lower id.
    bool face_kept(int t, const Probe& p) const {
        const auto& tri = mesh_.triangles[static_cast<std::size_t>(t)];
        const Vec3& n = topo_.normals[static_cast<std::size_t>(t)];
        for (const int v : tri) {
            for (const int t2 : topo_.triangles_of_vertex(v)) {
                if (t2 == t || !topo_.coplanar_normals(n, topo_.normals[static_cast<std::size_t>(t2)])) {
                    continue;
                }
                const Probe p2 = probe(t2);
                if (p2.touching && is_face(p2.feature) &&
                    (p2.min_bary > p.min_bary || (p2.min_bary == p.min_bary && t2 < t))) {
                    return false;
                }
            }
        }
        return true;
    }

    // Edge rule. Edge k of t is the closest feature only if every other triangle on the edge
    // that sees the sphere (touching, not culled) reports this same edge; a triangle that
    // reports a face (the spec's "adjacent face contact") or any other feature means the edge
    // point is not locally closest (an interior fold line of a curved surface), so it is
    // dropped. A culled triangle does not object: at an edge sharper than 90 degrees the centre
    // can be in the edge's region and behind one face. The lowest reporting id emits.
    bool edge_kept(int t, int k) const {
        if (topo_.coplanar[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)]) {
            return false;
        }
        const int e = edge_id(t, k);
        return others_agree(t, topo_.triangles_of_edge(e), [&](int t2, const Probe& p2) {
            return is_edge(p2.feature) && edge_id(t2, edge_index(p2.feature)) == e;
        });
    }

    // Vertex rule, the same way: not flat, and every incident triangle that sees the sphere
    // reports this vertex (so none has a face or edge contact); the lowest id emits.
    bool vertex_kept(int t, int k) const {
        const int v = mesh_.triangles[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
        if (topo_.is_flat(v)) {
            return false;
        }
        return others_agree(t, topo_.triangles_of_vertex(v), [&](int t2, const Probe& p2) {
            return is_vertex(p2.feature) && mesh_.triangles[static_cast<std::size_t>(t2)]
                                                           [static_cast<std::size_t>(vertex_index(p2.feature))] == v;
        });
    }

    double radius() const noexcept { return r_; }

private:
    // The edge and vertex rules' test: every triangle of `around` but t that sees the sphere
    // reports the same feature (`same`) and has a higher id than t.
    template <class Triangles, class Same>
    bool others_agree(int t, const Triangles& around, Same same) const {
        for (const int t2 : around) {
            if (t2 == t) {
                continue;
            }
            const Probe p2 = probe(t2);
            if (p2.touching && (!same(t2, p2) || t2 < t)) {
                return false;
            }
        }
        return true;
    }

    const Vec3& vertex(int i) const { return mesh_.vertices[static_cast<std::size_t>(i)]; }
    int edge_id(int t, int k) const {
        return topo_.edge_ids[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
    }

    const Vec3 c_;
    const double r_;
    const TriangleMesh& mesh_;
    const MeshTopology& topo_;
    const bool two_sided_;
};

}  // namespace

int collide_sphere_mesh(const Vec3& centre, double radius, const TriangleMesh& mesh,
                        const MeshTopology& topology, std::span<const int> candidate_triangles,
                        std::span<MeshContact> out, bool two_sided, double smooth_cos) {
    if (!(radius > 0.0) || !is_finite(centre)) {
        return 0;
    }
    const SphereMeshCollider col(centre, radius, mesh, topology, two_sided);
    int count = 0;
    for (const int t : candidate_triangles) {
        const Probe p = col.probe(t);
        if (!p.touching) {
            continue;
        }
        bool keep = false;
        if (is_face(p.feature)) {
            keep = col.face_kept(t, p);
        } else if (is_edge(p.feature)) {
            keep = col.edge_kept(t, edge_index(p.feature));
        } else {
            keep = col.vertex_kept(t, vertex_index(p.feature));
        }
        if (!keep) {
            continue;
        }
        if (static_cast<std::size_t>(count) < out.size()) {
            out[static_cast<std::size_t>(count)] =
                MeshContact{t, p.feature, p.point, p.normal, radius - p.distance};
        }
        ++count;
    }
    if (static_cast<std::size_t>(count) > out.size()) {
        return count;
    }
    // Smooth-surface merge: deepest first, drop any contact whose normal is within the angle of
    // an already kept one.
    const auto first = out.begin();
    std::sort(first, first + count, [](const MeshContact& a, const MeshContact& b) {
        return a.overlap > b.overlap || (a.overlap == b.overlap && a.triangle < b.triangle);
    });
    int kept = 0;
    for (int i = 0; i < count; ++i) {
        const MeshContact& c = out[static_cast<std::size_t>(i)];
        bool same_surface = false;
        for (int j = 0; j < kept && !same_surface; ++j) {
            same_surface = dot(c.normal, out[static_cast<std::size_t>(j)].normal) >= smooth_cos;
        }
        if (!same_surface) {
            out[static_cast<std::size_t>(kept++)] = c;
        }
    }
    std::sort(first, first + kept,
              [](const MeshContact& a, const MeshContact& b) { return a.triangle < b.triangle; });
    count = kept;
    return count;
}

}  // namespace rheo
