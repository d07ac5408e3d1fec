// blade.cpp: generation of the FT4 blade mesh (see blade.h for the conventions).
//
// Design note. A plate is a tube swept along x through a list of radial stations. At station r
// the section is a ring of K = 2 (chord_segments + 1) points: the lower face (t = -thickness/2)
// from s = -chord/2 to +chord/2, then the upper face back, where a section point is
//   (x, y, z) = (r, s cos th - t sin th, z_c + s sin th + t cos th),   th = th(r).
// (s, t) -> (y, z) is a rotation, so the ring circulates positively about +x. Consecutive rings
// are joined by quads split into two triangles (p_j, p_j+1, q_j+1), (p_j, q_j+1, q_j), which
// face outward for that circulation; the end caps are strips between the lower and upper points
// of each chord column (no collinear fans, so no zero-area triangles). The last ring is moved
// onto the tip cylinder, x = sqrt(R^2 - y^2). Stations are the twist-table radii plus a uniform
// subdivision between them, so the table's kinks are represented exactly.
#include "mesh/blade.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"

namespace rheo {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

[[noreturn]] void bad(const std::string& what) {
    throw InputError("blade parameters: " + what);
}

// Largest |y| of a section at inclination th: the chord corners.
double section_half_width_y(const BladeParams& p, double th) {
    return 0.5 * p.chord * std::abs(std::cos(th)) + 0.5 * p.thickness * std::abs(std::sin(th));
}

// x of the last plane station's reference: sections beyond it would cross the tip cylinder.
double plane_end_radius(const BladeParams& p) {
    const double tip = blade_tip_radius(p);
    const double ymax = section_half_width_y(p, blade_twist_deg(p, tip) * kDeg);
    return std::sqrt(tip * tip - ymax * ymax);
}

// Plane stations from root_radius to r_last = x_end - delta/2 (delta the target spacing), with
// every twist radius inside the range included exactly.
std::vector<double> plate_stations(const BladeParams& p) {
    const double x_end = plane_end_radius(p);
    const double delta = (x_end - p.root_radius) / p.radial_segments;
    const double r_last = x_end - 0.5 * delta;
    std::vector<double> breaks{p.root_radius};
    for (const auto& [r, deg] : p.twist) {
        (void)deg;
        if (r > p.root_radius + 0.25 * delta && r < r_last - 0.25 * delta) {
            breaks.push_back(r);
        }
    }
    breaks.push_back(r_last);
    std::vector<double> stations;
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
        const double len = breaks[b + 1] - breaks[b];
        const int m = std::max(1, static_cast<int>(std::ceil(len / delta - 1e-9)));
        for (int k = 0; k < m; ++k) {
            stations.push_back(breaks[b] + len * k / m);
        }
    }
    stations.push_back(r_last);
    return stations;
}

// Section points relative to the plate centre line (z_c = 0) at inclination th.
std::vector<Vec3> section_ring(const BladeParams& p, double x, double th) {
    const int cs = p.chord_segments;
    const double c = std::cos(th);
    const double s = std::sin(th);
    std::vector<Vec3> ring;
    ring.reserve(static_cast<std::size_t>(2 * (cs + 1)));
    for (int side = 0; side < 2; ++side) {
        const double t = side == 0 ? -0.5 * p.thickness : 0.5 * p.thickness;
        for (int jj = 0; jj <= cs; ++jj) {
            const int j = side == 0 ? jj : cs - jj;
            const double u = p.chord * (static_cast<double>(j) / cs - 0.5);
            ring.push_back({x, u * c - t * s, u * s + t * c});
        }
    }
    return ring;
}

// Rotation about z by 2 pi k / n, exact for quarter turns.
Vec3 rotate_arm(const Vec3& v, int k, int n) {
    double c = 0.0;
    double s = 0.0;
    if ((4 * k) % n == 0) {
        const int q = ((4 * k) / n) % 4;
        c = q == 0 ? 1.0 : (q == 2 ? -1.0 : 0.0);
        s = q == 1 ? 1.0 : (q == 3 ? -1.0 : 0.0);
    } else {
        const double a = 2.0 * std::numbers::pi * k / n;
        c = std::cos(a);
        s = std::sin(a);
    }
    return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}

void append_plate(const BladeParams& p, TriangleMesh& mesh) {
    const std::vector<double> stations = plate_stations(p);
    const double tip = blade_tip_radius(p);
    const int base = static_cast<int>(mesh.vertices.size());
    const int k_ring = 2 * (p.chord_segments + 1);
    for (const double r : stations) {
        const auto ring = section_ring(p, r, blade_twist_deg(p, r) * kDeg);
        mesh.vertices.insert(mesh.vertices.end(), ring.begin(), ring.end());
    }
    auto tip_ring = section_ring(p, tip, blade_twist_deg(p, tip) * kDeg);
    for (Vec3& v : tip_ring) {
        v.x = std::sqrt(tip * tip - v.y * v.y);
    }
    mesh.vertices.insert(mesh.vertices.end(), tip_ring.begin(), tip_ring.end());
    const int n_sections = static_cast<int>(stations.size()) + 1;
    const auto at = [&](int i, int j) { return base + i * k_ring + j; };
    for (int i = 0; i + 1 < n_sections; ++i) {
        for (int j = 0; j < k_ring; ++j) {
            const int jn = (j + 1) % k_ring;
            mesh.triangles.push_back({at(i, j), at(i, jn), at(i + 1, jn)});
            mesh.triangles.push_back({at(i, j), at(i + 1, jn), at(i + 1, j)});
        }
    }
    // Caps: column j joins lower point j, j+1 with upper points K-1-j, K-2-j.
    for (int j = 0; j < p.chord_segments; ++j) {
        const int b0 = j;
        const int b1 = j + 1;
        const int t0 = k_ring - 1 - j;
        const int t1 = k_ring - 2 - j;
        const int last = n_sections - 1;
        mesh.triangles.push_back({at(last, b0), at(last, b1), at(last, t1)});  // faces +x
        mesh.triangles.push_back({at(last, b0), at(last, t1), at(last, t0)});
        mesh.triangles.push_back({at(0, b0), at(0, t1), at(0, b1)});           // faces -x
        mesh.triangles.push_back({at(0, b0), at(0, t0), at(0, t1)});
    }
}

// Closed cylinder about z of radius r from z0 to z1, outward.
void append_cylinder(TriangleMesh& mesh, double r, double z0, double z1, int n) {
    const int base = static_cast<int>(mesh.vertices.size());
    for (int level = 0; level < 2; ++level) {
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * std::numbers::pi * i / n;
            mesh.vertices.push_back({r * std::cos(a), r * std::sin(a), level == 0 ? z0 : z1});
        }
    }
    const int c0 = base + 2 * n;
    const int c1 = c0 + 1;
    mesh.vertices.push_back({0.0, 0.0, z0});
    mesh.vertices.push_back({0.0, 0.0, z1});
    for (int i = 0; i < n; ++i) {
        const int b0 = base + i;
        const int b1 = base + (i + 1) % n;
        const int t0 = b0 + n;
        const int t1 = b1 + n;
        mesh.triangles.push_back({b0, b1, t1});
        mesh.triangles.push_back({b0, t1, t0});
        mesh.triangles.push_back({c1, t0, t1});
        mesh.triangles.push_back({c0, b1, b0});
    }
}

}  // namespace

std::vector<std::pair<double, double>> ft4_twist_table_48mm() {
    // Radius in mm, inclination in degrees, from the public STL of the 48 mm blade.
    static constexpr std::pair<double, double> kTable[] = {
        {5.0, 0.0},   {6.5, 0.0},   {7.5, 5.0},   {8.5, 7.0},   {9.5, 10.0},  {10.5, 18.0},
        {11.5, 23.0}, {12.5, 25.5}, {13.5, 30.0}, {14.5, 33.0}, {15.5, 37.0}, {16.5, 41.0},
        {17.5, 45.0}, {18.5, 48.0}, {19.5, 52.0}, {20.5, 54.0}, {21.5, 56.0}, {22.5, 59.0},
        {23.5, 64.0}};
    std::vector<std::pair<double, double>> out;
    for (const auto& [r_mm, deg] : kTable) {
        out.emplace_back(r_mm * 1.0e-3, deg);
    }
    return out;
}

BladeParams ft4_blade_48mm() { return BladeParams{}; }

BladeParams ft4_blade_23_5mm() { return scale_blade(ft4_blade_48mm(), 23.5 / 48.0); }

BladeParams scale_blade(const BladeParams& params, double factor) {
    BladeParams p = params;
    p.diameter *= factor;
    p.thickness *= factor;
    p.chord *= factor;
    for (auto& entry : p.twist) {
        entry.first *= factor;
    }
    p.hub_radius *= factor;
    p.hub_height *= factor;
    p.shaft_radius *= factor;
    p.shaft_height *= factor;
    p.root_radius *= factor;
    p.hub_offset *= factor;
    return p;
}

double blade_tip_radius(const BladeParams& params) { return 0.5 * params.diameter; }

double blade_twist_deg(const BladeParams& params, double r) {
    const auto& t = params.twist;
    if (t.empty()) return 0.0;
    if (r <= t.front().first) return t.front().second;
    if (r >= t.back().first) return t.back().second;
    // First entry with radius > r; linear interpolation on [r_i, r_i+1].
    const auto it = std::upper_bound(t.begin(), t.end(), r,
                                     [](double x, const auto& e) { return x < e.first; });
    const auto& hi = *it;
    const auto& lo = *(it - 1);
    const double f = (r - lo.first) / (hi.first - lo.first);
    return lo.second + f * (hi.second - lo.second);
}

double blade_plate_centre_height(const BladeParams& params) {
    // The lowest section point is z_c - (chord/2 |sin th| + thickness/2 cos th).
    double h = 0.0;
    const auto extent = [&](double r) {
        const double th = blade_twist_deg(params, r) * kDeg;
        return 0.5 * params.chord * std::abs(std::sin(th)) + 0.5 * params.thickness * std::cos(th);
    };
    for (const double r : plate_stations(params)) {
        h = std::max(h, extent(r));
    }
    return std::max(h, extent(blade_tip_radius(params)));
}

void validate_blade(const BladeParams& p) {
    const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
    std::ostringstream os;
    if (!positive(p.diameter)) bad("diameter must be a finite number > 0");
    if (p.blades < 1 || p.blades > 64) bad("blades must be between 1 and 64");
    if (!positive(p.thickness)) bad("thickness must be a finite number > 0");
    if (!positive(p.chord)) bad("chord must be a finite number > 0");
    if (!positive(p.hub_radius) || !positive(p.hub_height)) {
        bad("hub_radius and hub_height must be finite numbers > 0");
    }
    if (!positive(p.shaft_radius) || !(p.shaft_radius < p.hub_radius)) {
        bad("shaft_radius must be > 0 and smaller than hub_radius");
    }
    if (!std::isfinite(p.shaft_height) || p.shaft_height < 0.0) {
        bad("shaft_height must be a finite number >= 0");
    }
    if (!std::isfinite(p.root_radius) || p.root_radius < 0.0 || !(p.root_radius < p.hub_radius)) {
        bad("root_radius must be >= 0 and smaller than hub_radius (plates start inside the hub)");
    }
    if (!std::isfinite(p.hub_offset)) bad("hub_offset must be finite");
    if (!(blade_tip_radius(p) > p.hub_radius)) bad("the tip radius must exceed hub_radius");
    if (p.radial_segments < 1 || p.chord_segments < 1 || p.circumferential_segments < 3) {
        bad("radial_segments and chord_segments must be >= 1, circumferential_segments >= 3");
    }
    if (p.twist.empty()) bad("twist table is empty; give (radius [m], angle [deg]) pairs");
    for (std::size_t i = 0; i < p.twist.size(); ++i) {
        const auto& [r, deg] = p.twist[i];
        if (!std::isfinite(r) || !std::isfinite(deg) || !(std::abs(deg) < 90.0)) {
            os << "twist entry " << i << " (" << r << " m, " << deg << " deg) must be finite "
               << "with an angle strictly between -90 and 90 degrees";
            bad(os.str());
        }
        if (i > 0 && !(r > p.twist[i - 1].first)) {
            os << "twist radii must increase strictly; entry " << i << " (" << r
               << " m) does not";
            bad(os.str());
        }
    }
    const double tip = blade_tip_radius(p);
    const double ymax = section_half_width_y(p, blade_twist_deg(p, tip) * kDeg);
    if (!(ymax < 0.5 * tip) || !(plane_end_radius(p) > p.root_radius + 1.0e-6 * tip)) {
        bad("the plate section at the tip is too wide for the tip radius (reduce chord)");
    }
    const double zc = blade_plate_centre_height(p);
    if (zc + p.hub_offset - 0.5 * p.hub_height < 0.0) {
        os << "the hub would reach below the lowest point of the blade tips (hub bottom at "
           << zc + p.hub_offset - 0.5 * p.hub_height << " m); reduce hub_height or raise "
           << "hub_offset";
        bad(os.str());
    }
}

TriangleMesh generate_blade(const BladeParams& params) {
    validate_blade(params);
    TriangleMesh arm;
    append_plate(params, arm);
    // Shift so that the lowest plate point is exactly z = 0 (z - z_min is exact at the minimum).
    double z_min = arm.vertices.front().z;
    for (const Vec3& v : arm.vertices) z_min = std::min(z_min, v.z);
    for (Vec3& v : arm.vertices) v.z -= z_min;
    const double zc = -z_min;

    TriangleMesh mesh;
    for (int k = 0; k < params.blades; ++k) {
        const int base = static_cast<int>(mesh.vertices.size());
        for (const Vec3& v : arm.vertices) {
            mesh.vertices.push_back(rotate_arm(v, k, params.blades));
        }
        for (const auto& t : arm.triangles) {
            mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
        }
    }
    const double hub_mid = zc + params.hub_offset;
    const double hub_top = hub_mid + 0.5 * params.hub_height;
    append_cylinder(mesh, params.hub_radius, hub_mid - 0.5 * params.hub_height, hub_top,
                    params.circumferential_segments);
    if (params.shaft_height > 0.0) {
        append_cylinder(mesh, params.shaft_radius, hub_mid, hub_top + params.shaft_height,
                        params.circumferential_segments);
    }
    validate_mesh(mesh, "generated blade");
    return mesh;
}

}  // namespace rheo
