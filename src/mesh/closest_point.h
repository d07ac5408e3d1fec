// closest_point.h: closest point on a triangle to a point, with the feature it lies on.
//
// Design note. The seven Voronoi regions of a triangle (face, three edges, three vertices) are
// found in two steps that stay robust for every input:
//   1. Project p onto the plane, q = p - ((p - a).n / n.n) n with n = (b - a) x (c - a), and
//      take the barycentric coordinates of q as signed area ratios,
//        u0 = n.((b - q) x (c - q)) / n.n,  u1 = n.((c - q) x (a - q)) / n.n,
//        u2 = n.((a - q) x (b - q)) / n.n   (u0 + u1 + u2 = 1).
//      If every u_k >= -face_tolerance the closest point is q and the region is the face.
//   2. Otherwise q lies outside the triangle and the closest point is on its boundary: the
//      nearest of the three clamped segment projections. A segment projection is
//      s(t) = e0 + t (e1 - e0), t = (p - e0).(e1 - e0) / |e1 - e0|^2 clamped to [0, 1]; t at
//      (or beyond) an end gives that vertex exactly, otherwise the edge interior.
// Each segment is evaluated with its end points in lexicographic order, so two triangles that
// share an edge get bit-identical results for it whichever way they traverse it; contact
// de-duplication relies on that. Edge k runs from vertex k to vertex (k + 1) mod 3, so edge k is
// opposite vertex k + 2 and is the edge beyond which u_{k+2} < 0. No square roots are needed, so
// everything is constexpr. A degenerate triangle (n = 0) has no face region.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/vec3.h"

namespace rheo {

enum class TriangleFeature : std::uint8_t {
    Face = 0,
    Edge0 = 1,    // vertex 0 -> vertex 1
    Edge1 = 2,    // vertex 1 -> vertex 2
    Edge2 = 3,    // vertex 2 -> vertex 0
    Vertex0 = 4,
    Vertex1 = 5,
    Vertex2 = 6,
};

constexpr bool is_face(TriangleFeature f) noexcept { return f == TriangleFeature::Face; }
constexpr bool is_edge(TriangleFeature f) noexcept {
    return f >= TriangleFeature::Edge0 && f <= TriangleFeature::Edge2;
}
constexpr bool is_vertex(TriangleFeature f) noexcept { return f >= TriangleFeature::Vertex0; }
// Local edge index 0..2 of an edge feature, local vertex index 0..2 of a vertex feature.
constexpr int edge_index(TriangleFeature f) noexcept { return static_cast<int>(f) - 1; }
constexpr int vertex_index(TriangleFeature f) noexcept { return static_cast<int>(f) - 4; }
constexpr TriangleFeature edge_feature(int k) noexcept {
    return static_cast<TriangleFeature>(1 + k);
}
constexpr TriangleFeature vertex_feature(int k) noexcept {
    return static_cast<TriangleFeature>(4 + k);
}

struct TriangleClosest {
    Vec3 point;                      // closest point on the triangle
    TriangleFeature feature = TriangleFeature::Face;
    std::array<double, 3> bary{};    // barycentric coordinates of the projection q (0 if n = 0)

    constexpr double min_bary() const noexcept { return std::min({bary[0], bary[1], bary[2]}); }
};

namespace detail {

constexpr bool lex_less(const Vec3& a, const Vec3& b) noexcept {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

// Closest point on segment [e0, e1]; where = 0 at e0, 1 interior, 2 at e1.
struct SegmentClosest {
    Vec3 point;
    int where = 0;
};

constexpr SegmentClosest closest_on_segment(const Vec3& p, const Vec3& e0,
                                            const Vec3& e1) noexcept {
    const bool swap = lex_less(e1, e0);
    const Vec3& s0 = swap ? e1 : e0;
    const Vec3& s1 = swap ? e0 : e1;
    const Vec3 d = s1 - s0;
    const double len2 = dot(d, d);
    const double num = dot(p - s0, d);
    if (len2 <= 0.0 || num <= 0.0) {
        return {s0, swap ? 2 : 0};
    }
    if (num >= len2) {
        return {s1, swap ? 0 : 2};
    }
    return {s0 + (num / len2) * d, 1};
}

}  // namespace detail

// Closest point on triangle (a, b, c) to p. A projection whose barycentric coordinates are all
// >= -face_tolerance counts as a face point (so a point exactly above a shared edge is a face
// point of both triangles); pass 0 for the exact Voronoi regions.
constexpr TriangleClosest closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                                    const Vec3& c,
                                                    double face_tolerance = 0.0) noexcept {
    TriangleClosest out;
    const Vec3 n = cross(b - a, c - a);
    const double n2 = dot(n, n);
    if (n2 > 0.0) {
        const Vec3 q = p - (dot(p - a, n) / n2) * n;
        out.bary = {dot(n, cross(b - q, c - q)) / n2, dot(n, cross(c - q, a - q)) / n2,
                    dot(n, cross(a - q, b - q)) / n2};
        if (out.min_bary() >= -face_tolerance) {
            out.point = q;
            out.feature = TriangleFeature::Face;
            return out;
        }
    }
    const std::array<const Vec3*, 3> v{&a, &b, &c};
    double best_d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        const detail::SegmentClosest s = detail::closest_on_segment(p, *v[k], *v[(k + 1) % 3]);
        const Vec3 r = p - s.point;
        const double d2 = dot(r, r);
        if (k == 0 || d2 < best_d2) {
            best_d2 = d2;
            out.point = s.point;
            out.feature = s.where == 1   ? edge_feature(k)
                          : s.where == 0 ? vertex_feature(k)
                                         : vertex_feature((k + 1) % 3);
        }
    }
    return out;
}

// True if no point of a triangle lying in a plane at signed distance d from p, inside the ball of
// centre g (in that plane) and radius rho, is within r of p: the sphere meets the plane in a disc
// of radius a = sqrt(r^2 - d^2) around p's projection q, which lies L = sqrt(|p - g|^2 - d^2)
// from g, so the triangle cannot reach the disc when L > rho + a. A cheap cull before the
// closest point (sphere_mesh_contact.cpp). The slack 1e-9 r, far above the rounding of g, d and
// the plane (~1e-16 relative), only ever keeps a triangle: false means "maybe within r".
inline bool ball_clear_of_sphere(const Vec3& p, double r, double d, const Vec3& g,
                                 double rho) noexcept {
    const double l2 = norm2(p - g) - d * d;
    const double lim = rho + std::sqrt(std::max(r * r - d * d, 0.0)) + 1e-9 * r;
    return l2 > lim * lim;
}

}  // namespace rheo
