// sphere_union.cpp: mass properties of a union of spheres by exact line integrals on a grid.
#include "particles/sphere_union.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace rheo {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool any_overlap(std::span<const Vec3> c, std::span<const double> r) {
    for (std::size_t i = 0; i < c.size(); ++i)
        for (std::size_t j = i + 1; j < c.size(); ++j)
            if (norm2(c[i] - c[j]) < (r[i] + r[j]) * (r[i] + r[j])) return true;
    return false;
}

// Inertia per unit density about the centroid from the volume V, the first moments m (about the
// reference point) and the second moments S_ij = integral x_i x_j dV about the same point.
Eigen::Matrix3d inertia_about_centroid(double V, const Eigen::Vector3d& m, const Eigen::Matrix3d& S) {
    const Eigen::Vector3d c = m / V;
    const Eigen::Matrix3d Sc = S - V * c * c.transpose();
    return Sc.trace() * Eigen::Matrix3d::Identity() - Sc;
}

SphereUnionProperties disjoint_sum(std::span<const Vec3> c, std::span<const double> r) {
    double V = 0.0;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < c.size(); ++i) {
        const double v = 4.0 / 3.0 * kPi * r[i] * r[i] * r[i];
        const Eigen::Vector3d p(c[i].x, c[i].y, c[i].z);
        V += v;
        m += v * p;
        // A ball of radius r about its centre: integral x_i x_j dV = V r^2 / 5 delta_ij.
        S += v * p * p.transpose() + (v * r[i] * r[i] / 5.0) * Eigen::Matrix3d::Identity();
    }
    SphereUnionProperties out;
    out.volume = V;
    out.centroid = {m.x() / V, m.y() / V, m.z() / V};
    out.inertia = inertia_about_centroid(V, m, S);
    out.exact = true;
    return out;
}

double frac(double x) { return x - std::floor(x); }

// Sphere i lies inside another member j (then none of its surface is outer surface). Of two
// identical members the first one counts.
bool buried(std::span<const Vec3> c, std::span<const double> r, std::size_t i) {
    const auto inside = [&](std::size_t a, std::size_t b) {  // a within b, to round-off
        return norm(c[a] - c[b]) + r[a] <= r[b] * (1.0 + 1e-12);
    };
    for (std::size_t j = 0; j < c.size(); ++j)
        if (j != i && inside(i, j) && (j < i || !inside(j, i))) return true;
    return false;
}

}  // namespace

SphereUnionProperties sphere_union_properties(std::span<const Vec3> centres, std::span<const double> radii) {
    if (centres.empty()) return {};
    if (!any_overlap(centres, radii)) return disjoint_sum(centres, radii);

    // Bounding box; integrate relative to its centre o (keeps the moments well conditioned).
    Vec3 lo = centres[0], hi = centres[0];
    double r_min = radii[0];
    for (std::size_t i = 0; i < centres.size(); ++i) {
        const Vec3 rv{radii[i], radii[i], radii[i]};
        const Vec3 a = centres[i] - rv, b = centres[i] + rv;
        lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
        hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
        r_min = std::min(r_min, radii[i]);
    }
    const Vec3 o = 0.5 * (lo + hi);
    const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
    const double h = std::max(std::min(extent / 600.0, r_min / 60.0), extent / 1500.0);
    const int nx = static_cast<int>(std::ceil((hi.x - lo.x) / h));
    const int ny = static_cast<int>(std::ceil((hi.y - lo.y) / h));
    // Grid centred on the box (symmetric shapes keep their symmetry).
    const double x0 = o.x - 0.5 * nx * h, y0 = o.y - 0.5 * ny * h;

    std::vector<std::size_t> row;                     // spheres crossing the current grid row
    std::vector<std::pair<double, double>> chords;    // [z1, z2] on the current line, relative to o
    double V = 0, Mx = 0, My = 0, Mz = 0, Sxx = 0, Syy = 0, Szz = 0, Sxy = 0, Sxz = 0, Syz = 0;
    for (int j = 0; j < ny; ++j) {
        const double y = y0 + (j + 0.5) * h;
        row.clear();
        for (std::size_t i = 0; i < centres.size(); ++i)
            if (std::abs(y - centres[i].y) < radii[i]) row.push_back(i);
        if (row.empty()) continue;
        for (int k = 0; k < nx; ++k) {
            const double x = x0 + (k + 0.5) * h;
            chords.clear();
            for (std::size_t i : row) {
                const double dx = x - centres[i].x, dy = y - centres[i].y;
                const double q = radii[i] * radii[i] - dx * dx - dy * dy;
                if (q <= 0.0) continue;
                const double half = std::sqrt(q), zc = centres[i].z - o.z;
                chords.emplace_back(zc - half, zc + half);
            }
            if (chords.empty()) continue;
            std::sort(chords.begin(), chords.end());
            double L = 0, Z1 = 0, Z2 = 0;
            double a = chords[0].first, b = chords[0].second;
            auto close = [&] {
                L += b - a;
                Z1 += 0.5 * (b * b - a * a);
                Z2 += (b * b * b - a * a * a) / 3.0;
            };
            for (std::size_t c = 1; c < chords.size(); ++c) {
                if (chords[c].first > b) {
                    close();
                    a = chords[c].first;
                    b = chords[c].second;
                } else {
                    b = std::max(b, chords[c].second);
                }
            }
            close();
            const double px = x - o.x, py = y - o.y;
            V += L;
            Mx += px * L;
            My += py * L;
            Mz += Z1;
            Sxx += px * px * L;
            Syy += py * py * L;
            Szz += Z2;
            Sxy += px * py * L;
            Sxz += px * Z1;
            Syz += py * Z1;
        }
    }
    const double dA = h * h;
    V *= dA;
    const Eigen::Vector3d m = dA * Eigen::Vector3d(Mx, My, Mz);
    Eigen::Matrix3d S;
    S << Sxx, Sxy, Sxz, Sxy, Syy, Syz, Sxz, Syz, Szz;
    S *= dA;
    SphereUnionProperties out;
    out.volume = V;
    out.centroid = V > 0 ? o + Vec3{m.x() / V, m.y() / V, m.z() / V} : o;
    out.inertia = V > 0 ? inertia_about_centroid(V, m, S) : Eigen::Matrix3d::Zero();
    return out;
}

double sphere_union_surface_area(std::span<const Vec3> centres, std::span<const double> radii,
                                 int points_per_sphere) {
    // Golden-angle turns: phi_k = 2 pi frac(k g), g = (3 - sqrt 5) / 2 (reduced before the
    // trigonometry, which is slow for large arguments).
    const double g = 0.5 * (3.0 - std::sqrt(5.0));
    const int M = std::max(points_per_sphere, 1);
    // The unit Fibonacci lattice, shared by all members.
    std::vector<Vec3> unit(static_cast<std::size_t>(M));
    for (int k = 0; k < M; ++k) {
        const double z = 1.0 - (2.0 * k + 1.0) / M;
        const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        unit[k] = {rho * std::cos(2.0 * kPi * frac(g * k)), rho * std::sin(2.0 * kPi * frac(g * k)), z};
    }
    std::vector<char> hidden(centres.size());
    for (std::size_t i = 0; i < centres.size(); ++i) hidden[i] = buried(centres, radii, i);
    double area = 0.0;
    std::vector<std::size_t> near;
    for (std::size_t i = 0; i < centres.size(); ++i) {
        if (hidden[i]) continue;
        near.clear();
        for (std::size_t j = 0; j < centres.size(); ++j)
            if (j != i && !hidden[j] && norm2(centres[i] - centres[j]) < (radii[i] + radii[j]) * (radii[i] + radii[j]))
                near.push_back(j);
        // Each member's lattice is turned by its own fixed rotation (Euler angles from a
        // Weyl sequence), so the lattice errors of congruent members do not add up coherently.
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(2.0 * kPi * frac(0.7548776662 * i), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(std::acos(1.0 - 2.0 * frac(0.5698402910 * i + 0.5)), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(2.0 * kPi * frac(0.6180339887 * i), Eigen::Vector3d::UnitZ()))
                                      .toRotationMatrix();
        long exposed = 0;
        for (const Vec3& u : unit) {
            const Vec3 n{R(0, 0) * u.x + R(0, 1) * u.y + R(0, 2) * u.z, R(1, 0) * u.x + R(1, 1) * u.y + R(1, 2) * u.z,
                         R(2, 0) * u.x + R(2, 1) * u.y + R(2, 2) * u.z};
            const Vec3 p = centres[i] + radii[i] * n;
            bool inside = false;
            for (std::size_t j : near)
                if (norm2(p - centres[j]) < radii[j] * radii[j]) { inside = true; break; }
            if (!inside) ++exposed;
        }
        area += 4.0 * kPi * radii[i] * radii[i] * static_cast<double>(exposed) / M;
    }
    return area;
}

double sphericity(double volume, double area) noexcept {
    return std::cbrt(kPi) * std::pow(6.0 * volume, 2.0 / 3.0) / area;
}

}  // namespace rheo
