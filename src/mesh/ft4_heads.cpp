// ft4_heads.cpp: see ft4_heads.h.
#include "mesh/ft4_heads.h"

#include <cmath>

#include <sstream>
#include <string>

#include "core/error.h"

namespace rheo {

namespace {

// A number as a message shows it (6 significant digits).
std::string num(double v) {
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
}

int vertex(TriangleMesh& m, const Vec3& p) {
    m.vertices.push_back(p);
    return static_cast<int>(m.vertices.size()) - 1;
}

// Triangle a, b, c oriented so that its normal points along `outward`.
void triangle(TriangleMesh& m, int a, int b, int c, const Vec3& outward) {
    const Vec3 n = triangle_area_vector(m.vertices[a], m.vertices[b], m.vertices[c]);
    if (dot(n, outward) >= 0) m.triangles.push_back({a, b, c});
    else m.triangles.push_back({a, c, b});
}

// Quad a, b, c, d (in order around it) as two triangles facing `outward`.
void quad(TriangleMesh& m, int a, int b, int c, int d, const Vec3& outward) {
    triangle(m, a, b, c, outward);
    triangle(m, a, c, d, outward);
}

// A closed polygonal cylinder about z from z0 to z1, vertices at radius r.
void add_disc(TriangleMesh& m, double r, double z0, double z1, int segments) {
    const int c0 = vertex(m, {0, 0, z0}), c1 = vertex(m, {0, 0, z1});
    const int ring = static_cast<int>(m.vertices.size());
    for (int k = 0; k < segments; ++k) {
        const double a = 2 * M_PI * k / segments;
        vertex(m, {r * std::cos(a), r * std::sin(a), z0});
        vertex(m, {r * std::cos(a), r * std::sin(a), z1});
    }
    for (int k = 0; k < segments; ++k) {
        const int b0 = ring + 2 * k, t0 = b0 + 1;
        const int b1 = ring + 2 * ((k + 1) % segments), t1 = b1 + 1;
        const double a = 2 * M_PI * (k + 0.5) / segments;
        triangle(m, c0, b0, b1, {0, 0, -1});
        triangle(m, c1, t0, t1, {0, 0, 1});
        quad(m, b0, b1, t1, t0, {std::cos(a), std::sin(a), 0});
    }
}

// A closed box: radial from r0 to r1 along u = (cos phi, sin phi, 0), half-width w across it,
// from z0 to z1.
void add_vane(TriangleMesh& m, double phi, double r0, double r1, double w, double z0, double z1) {
    const Vec3 u{std::cos(phi), std::sin(phi), 0}, v{-std::sin(phi), std::cos(phi), 0}, z{0, 0, 1};
    int id[2][2][2];
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k)
                id[i][j][k] = vertex(m, (i ? r1 : r0) * u + (j ? w : -w) * v + (k ? z1 : z0) * z);
    quad(m, id[0][0][0], id[1][0][0], id[1][1][0], id[0][1][0], -1.0 * z);
    quad(m, id[0][0][1], id[1][0][1], id[1][1][1], id[0][1][1], z);
    quad(m, id[0][0][0], id[1][0][0], id[1][0][1], id[0][0][1], -1.0 * v);
    quad(m, id[0][1][0], id[1][1][0], id[1][1][1], id[0][1][1], v);
    quad(m, id[0][0][0], id[0][1][0], id[0][1][1], id[0][0][1], -1.0 * u);
    quad(m, id[1][0][0], id[1][1][0], id[1][1][1], id[1][0][1], u);
}

}  // namespace

TriangleMesh generate_disc_head(double diameter, double thickness, int segments) {
    if (!(diameter > 0) || !(thickness > 0) || segments < 8)
        throw InputError("disc head: diameter " + num(diameter) + " m and thickness " + num(thickness) +
                         " m must be > 0, segments " + std::to_string(segments) + " >= 8");
    TriangleMesh m;
    add_disc(m, 0.5 * diameter, 0.0, thickness, segments);
    validate_mesh(m, "generated disc head");
    return m;
}

void validate_shear_head(const ShearHeadParams& p) {
    const double r = 0.5 * p.diameter;
    auto fail = [](const std::string& what) { throw InputError("shear head: " + what); };
    if (!(p.diameter > 0)) fail("diameter " + num(p.diameter) + " m must be > 0");
    if (!(p.disc_thickness > 0)) fail("disc thickness " + num(p.disc_thickness) + " m must be > 0");
    if (p.vanes < 1 || p.vanes > 360) fail(std::to_string(p.vanes) + " vanes: 1 to 360 are allowed");
    if (!(p.vane_height > 0)) fail("vane height " + num(p.vane_height) + " m must be > 0");
    if (!(p.vane_thickness > 0) || !(p.vane_thickness < 0.5 * r))
        fail("vane thickness " + num(p.vane_thickness) + " m must be > 0 and below a quarter of the diameter");
    if (!(p.vane_inner_radius > 0) || !(p.vane_inner_radius < 0.9 * r))
        fail("vane inner radius " + num(p.vane_inner_radius) + " m must be in (0, 0.9 R) (R = " + num(r) + " m)");
    // Neighbouring vanes must not overlap at their inner ends.
    const double pitch = 2 * M_PI * p.vane_inner_radius / p.vanes;
    if (p.vanes > 1 && !(p.vane_thickness < pitch))
        fail(std::to_string(p.vanes) + " vanes of " + num(p.vane_thickness) +
             " m do not fit side by side at the inner radius (pitch " + num(pitch) + " m)");
    if (p.segments < 8) fail("segments " + std::to_string(p.segments) + " must be >= 8");
}

TriangleMesh generate_shear_head(const ShearHeadParams& p) {
    validate_shear_head(p);
    const double r = 0.5 * p.diameter, w = 0.5 * p.vane_thickness;
    TriangleMesh m;
    add_disc(m, r, p.vane_height, p.vane_height + p.disc_thickness, p.segments);
    // The outer end of each vane within the disc's radius, into the disc by half its thickness.
    const double r1 = std::sqrt(r * r - w * w);
    const double r0 = p.vane_inner_radius;
    for (int k = 0; k < p.vanes; ++k)
        add_vane(m, 2 * M_PI * k / p.vanes, r0, r1, w, 0.0, p.vane_height + 0.5 * p.disc_thickness);
    validate_mesh(m, "generated shear head");
    return m;
}

}  // namespace rheo
