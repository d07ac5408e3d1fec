// triangle_mesh.cpp: geometric helpers, welding and validation for TriangleMesh.
//
// Design note. Welding with a tolerance uses a sparse grid of cubes of side `tolerance` held in
// a std::map (ordered, so the result never depends on hashing). A vertex within tolerance of a
// kept vertex must lie in the same or one of the 26 neighbouring cubes, so only those are
// searched. Exact welding (tolerance 0) is a std::map keyed on the coordinates themselves.
#include "mesh/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace rheo {

void MeshAabb::expand(const Vec3& p) noexcept {
    lo.x = std::min(lo.x, p.x);
    lo.y = std::min(lo.y, p.y);
    lo.z = std::min(lo.z, p.z);
    hi.x = std::max(hi.x, p.x);
    hi.y = std::max(hi.y, p.y);
    hi.z = std::max(hi.z, p.z);
}

Vec3 triangle_area_vector(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
    return cross(b - a, c - a);
}

Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
    if (triangle_degenerate(a, b, c)) {
        return Vec3{};
    }
    return normalized(triangle_area_vector(a, b, c));
}

namespace {

// f(a, b, c) of the corners of one triangle of the mesh.
template <class F>
auto of_corners(const TriangleMesh& mesh, int triangle, F f) noexcept {
    const auto& t = mesh.triangles[static_cast<std::size_t>(triangle)];
    return f(mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
             mesh.vertices[static_cast<std::size_t>(t[2])]);
}

}  // namespace

Vec3 triangle_normal(const TriangleMesh& mesh, int triangle) noexcept {
    return of_corners(mesh, triangle, [](const Vec3& a, const Vec3& b, const Vec3& c) { return triangle_normal(a, b, c); });
}

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
    return 0.5 * norm(triangle_area_vector(a, b, c));
}

double triangle_area(const TriangleMesh& mesh, int triangle) noexcept {
    return of_corners(mesh, triangle, [](const Vec3& a, const Vec3& b, const Vec3& c) { return triangle_area(a, b, c); });
}

bool triangle_degenerate(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
    // |e1 x e2| = 2 A <= eps * l_max^2, compared squared to avoid two square roots.
    const double l2 = std::max({norm2(b - a), norm2(c - b), norm2(a - c)});
    const double twice_area2 = norm2(triangle_area_vector(a, b, c));
    const double limit = kDegenerateRelativeArea * l2;
    return !(twice_area2 > limit * limit) || l2 == 0.0;
}

MeshAabb bounding_box(const TriangleMesh& mesh) noexcept {
    MeshAabb box;
    for (const Vec3& v : mesh.vertices) {
        box.expand(v);
    }
    return box;
}

MeshAabb triangle_bounding_box(const TriangleMesh& mesh, int triangle) noexcept {
    MeshAabb box;
    for (int k = 0; k < 3; ++k) {
        const auto& tri = mesh.triangles[static_cast<std::size_t>(triangle)];
        box.expand(mesh.vertices[static_cast<std::size_t>(tri[static_cast<std::size_t>(k)])]);
    }
    return box;
}

double mesh_signed_volume(const TriangleMesh& mesh) noexcept {
    // Each triangle and the origin span a tetrahedron of signed volume v0 . (v1 x v2) / 6.
    double six_v = 0.0;
    for (const auto& t : mesh.triangles) {
        const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
        const Vec3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
        const Vec3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
        six_v += dot(a, cross(b, c));
    }
    return six_v / 6.0;
}

namespace {

using Key = std::array<double, 3>;

// Index map old -> new from a representative map old -> kept old index (rep[i] <= i).
int apply_weld(TriangleMesh& mesh, const std::vector<int>& rep) {
    const std::size_t n = mesh.vertices.size();
    std::vector<int> new_index(n, -1);
    std::vector<Vec3> kept;
    kept.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (rep[i] == static_cast<int>(i)) {
            new_index[i] = static_cast<int>(kept.size());
            kept.push_back(mesh.vertices[i]);
        }
    }
    for (auto& t : mesh.triangles) {
        for (int& v : t) {
            if (v >= 0 && static_cast<std::size_t>(v) < n) {
                v = new_index[static_cast<std::size_t>(rep[static_cast<std::size_t>(v)])];
            }
        }
    }
    const int removed = static_cast<int>(n - kept.size());
    mesh.vertices = std::move(kept);
    return removed;
}

}  // namespace

int weld_vertices(TriangleMesh& mesh, double tolerance) {
    if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
        throw std::invalid_argument("weld_vertices: tolerance must be finite and >= 0");
    }
    const std::size_t n = mesh.vertices.size();
    std::vector<int> rep(n);
    if (tolerance == 0.0) {
        std::map<Key, int> seen;
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3& p = mesh.vertices[i];
            rep[i] = static_cast<int>(i);
            if (!is_finite(p)) {
                continue;
            }
            const auto [it, inserted] = seen.emplace(Key{p.x, p.y, p.z}, static_cast<int>(i));
            if (!inserted) {
                rep[i] = it->second;
            }
        }
        return apply_weld(mesh, rep);
    }
    // Cube keys are floor(p / tol) held as doubles: exact integers up to 2^53, and no overflow
    // beyond (neighbouring cubes then coincide, which only costs extra distance tests).
    std::map<Key, std::vector<int>> cells;
    const double tol2 = tolerance * tolerance;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p = mesh.vertices[i];
        rep[i] = static_cast<int>(i);
        if (!is_finite(p)) {
            continue;
        }
        const Key key{std::floor(p.x / tolerance), std::floor(p.y / tolerance),
                      std::floor(p.z / tolerance)};
        int best = -1;
        for (int dx = -1; dx <= 1; ++dx) {
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dz = -1; dz <= 1; ++dz) {
                    const auto it = cells.find(Key{key[0] + dx, key[1] + dy, key[2] + dz});
                    if (it == cells.end()) {
                        continue;
                    }
                    for (const int j : it->second) {
                        if (norm2(mesh.vertices[static_cast<std::size_t>(j)] - p) <= tol2 &&
                            (best < 0 || j < best)) {
                            best = j;
                        }
                    }
                }
            }
        }
        if (best >= 0) {
            rep[i] = best;
        } else {
            cells[key].push_back(static_cast<int>(i));
        }
    }
    return apply_weld(mesh, rep);
}

void validate_mesh(const TriangleMesh& mesh, const std::string& source_name) {
    const auto fail = [&](const std::string& what) {
        throw InputError(source_name + ": " + what);
    };
    if (mesh.triangles.empty()) {
        fail("mesh has no triangles (a wall or body mesh needs at least one triangle)");
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        if (!is_finite(mesh.vertices[i])) {
            std::ostringstream os;
            os << "vertex " << i << " has a non-finite coordinate (NaN or Inf); "
               << "all coordinates must be finite numbers";
            fail(os.str());
        }
    }
    const auto nv = static_cast<long long>(mesh.vertices.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        for (const int v : tri) {
            if (v < 0 || v >= nv) {
                std::ostringstream os;
                os << "triangle " << t << " refers to vertex " << v << ", but vertex indices "
                   << "must lie in [0, " << nv << ")";
                fail(os.str());
            }
        }
        const Vec3& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
        const Vec3& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
        const Vec3& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] ||
            triangle_degenerate(a, b, c)) {
            std::ostringstream os;
            os.precision(17);
            os << "triangle " << t << " is degenerate (zero area), vertices (" << a.x << ", "
               << a.y << ", " << a.z << "), (" << b.x << ", " << b.y << ", " << b.z << "), ("
               << c.x << ", " << c.y << ", " << c.z << "); every triangle must have non-zero "
               << "area (twice the area above 1e-12 times the longest edge squared)";
            fail(os.str());
        }
    }
}

}  // namespace rheo
