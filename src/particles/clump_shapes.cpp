// clump_shapes.cpp: inscribed sphere lattices for the ideal sphere, cylinder, cube and tetrahedron,
// and the tetrahedral pyramid (member centres spanning the ideal tetrahedron).
#include "particles/clump_shapes.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "particles/sphere_union.h"

namespace rheo {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Member diameter / ideal size for the cube and the tetrahedron, from Table 2 (no filling rule
// reproduces these from the ideal shape alone; docs/particles.md).
constexpr double kCubeMemberRatio = 0.644 / 2.418;
constexpr double kTetrahedronMemberRatio = 0.940 / 4.932;

double ideal_volume(double d_v) { return kPi * d_v * d_v * d_v / 6.0; }

void check_diameter(double d_v, const char* shape) {
    if (!(d_v > 0.0) || std::isinf(d_v))
        throw InputError(fmt::format("{} template: volume-equivalent diameter {} m: must be finite "
                                     "and > 0", shape, d_v));
}

}  // namespace

double ideal_shape_size(const std::string& name, double d_v) {
    const double V = ideal_volume(d_v);
    if (name == "sphere") return d_v;
    if (name == "cylinder") return std::cbrt(4.0 * V / kPi);             // pi/4 H^3 = V
    if (name == "cube") return std::cbrt(V);                             // a^3 = V
    if (name == "tetrahedron" || name == "tetrahedron-pyramid")
        return std::cbrt(6.0 * std::sqrt(2.0) * V);  // c^3 / (6 sqrt 2) = V
    throw InputError(fmt::format("ideal shape '{}': allowed are sphere, cylinder, cube, tetrahedron, "
                                 "tetrahedron-pyramid", name));
}

ClumpTemplate sphere_template(double d_v) {
    check_diameter(d_v, "sphere");
    return make_template("sphere", {Vec3{}}, {0.5 * d_v}, 1.0);
}

ClumpTemplate cylinder_template(double d_v) {
    check_diameter(d_v, "cylinder");
    const double H = ideal_shape_size("cylinder", d_v);
    const double d0 = H / 3.0;
    std::vector<Vec3> p;
    for (int layer = -1; layer <= 1; ++layer) {
        const double z = layer * d0;
        p.push_back({0.0, 0.0, z});
        for (int k = 0; k < 8; ++k) {
            const double phi = k * kPi / 4.0;
            p.push_back({d0 * std::cos(phi), d0 * std::sin(phi), z});
        }
    }
    // Ideal cylinder, diameter = height = H: V = pi H^3 / 4, A = 2 pi H^2 / 4 + pi H^2.
    const double psi = sphericity(kPi * H * H * H / 4.0, 1.5 * kPi * H * H);
    return make_template("cylinder", p, std::vector<double>(p.size(), 0.5 * d0), psi);
}

ClumpTemplate cube_template(double d_v) {
    check_diameter(d_v, "cube");
    const double a = ideal_shape_size("cube", d_v);
    const double d0 = kCubeMemberRatio * a;
    const double s = (a - d0) / 3.0;
    std::vector<Vec3> p;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) p.push_back({(i - 1.5) * s, (j - 1.5) * s, (k - 1.5) * s});
    const double psi = sphericity(a * a * a, 6.0 * a * a);
    return make_template("cube", p, std::vector<double>(p.size(), 0.5 * d0), psi);
}

namespace {

// The six-layer tetrahedral lattice (1+3+6+10+15+21 = 56 members of diameter d0 = 0.940/4.932 c)
// with its corner centres on a regular tetrahedron of edge `edge`.
ClumpTemplate tetrahedral_lattice(const char* name, double c, double edge) {
    const double d0 = kTetrahedronMemberRatio * c;
    const double q = edge / (2.0 * std::sqrt(2.0));  // vertex (+-q, +-q, +-q), even parity
    const Vec3 v[4] = {{q, q, q}, {q, -q, -q}, {-q, q, -q}, {-q, -q, q}};
    constexpr int n = 5;  // 6 spheres along an edge
    std::vector<Vec3> p;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j)
            for (int k = 0; i + j + k <= n; ++k) {
                const double l = n - i - j - k;
                p.push_back((l * v[0] + i * v[1] + j * v[2] + k * v[3]) / n);
            }
    // Regular tetrahedron of edge c: V = c^3 / (6 sqrt 2), A = sqrt(3) c^2.
    const double psi = sphericity(c * c * c / (6.0 * std::sqrt(2.0)), std::sqrt(3.0) * c * c);
    return make_template(name, p, std::vector<double>(p.size(), 0.5 * d0), psi);
}

}  // namespace

ClumpTemplate tetrahedron_template(double d_v) {
    check_diameter(d_v, "tetrahedron");
    const double c = ideal_shape_size("tetrahedron", d_v);
    // Centres on a tetrahedron whose inradius is smaller by d0 / 2 (inradius = edge / (2 sqrt 6)).
    const double d0 = kTetrahedronMemberRatio * c;
    return tetrahedral_lattice("tetrahedron", c, c - std::sqrt(6.0) * d0);
}

ClumpTemplate tetrahedron_pyramid_template(double d_v) {
    check_diameter(d_v, "tetrahedron-pyramid");
    const double c = ideal_shape_size("tetrahedron-pyramid", d_v);
    return tetrahedral_lattice("tetrahedron-pyramid", c, c);  // corner centres at the vertices
}

ClumpTemplate template_by_name(const std::string& name, double d_v, const std::string& key) {
    if (name == "sphere") return sphere_template(d_v);
    if (name == "cylinder") return cylinder_template(d_v);
    if (name == "cube") return cube_template(d_v);
    if (name == "tetrahedron") return tetrahedron_template(d_v);
    if (name == "tetrahedron-pyramid") return tetrahedron_pyramid_template(d_v);
    throw InputError(fmt::format("{} = \"{}\": allowed are \"sphere\", \"cylinder\", \"cube\", "
                                 "\"tetrahedron\", \"tetrahedron-pyramid\"", key, name));
}

}  // namespace rheo
