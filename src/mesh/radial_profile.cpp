// radial_profile.cpp: see radial_profile.h.
#include "mesh/radial_profile.h"

#include <algorithm>
#include <cmath>

namespace rheo {

namespace {
// Slack for rounding in h and rho [m] (well below any contact scale).
constexpr double kSlack = 1e-9;
}  // namespace

RadialProfile::RadialProfile(const TriangleMesh& mesh, const Vec3& axis, double slab) : axis_(axis) {
    if (mesh.triangles.empty()) return;
    double lo = INFINITY, hi = -INFINITY;
    for (const Vec3& v : mesh.vertices) {
        lo = std::min(lo, dot(v, axis_));
        hi = std::max(hi, dot(v, axis_));
    }
    const int n = std::clamp(static_cast<int>(std::ceil((hi - lo) / slab)), 1, 4096);
    h0_ = lo;
    dh_ = std::max((hi - lo) / n, 1e-12);
    h1_ = hi;
    rmax_.assign(static_cast<std::size_t>(n), -1.0);
    for (const auto& tri : mesh.triangles) {
        double tlo = INFINITY, thi = -INFINITY, tr = 0;
        for (int k : tri) {
            const Vec3& v = mesh.vertices[static_cast<std::size_t>(k)];
            const double h = dot(v, axis_);
            tlo = std::min(tlo, h);
            thi = std::max(thi, h);
            tr = std::max(tr, norm(v - h * axis_));
        }
        const int a = std::clamp(static_cast<int>(std::floor((tlo - h0_) / dh_)), 0, n - 1);
        const int b = std::clamp(static_cast<int>(std::floor((thi - h0_) / dh_)), 0, n - 1);
        for (int s = a; s <= b; ++s) rmax_[static_cast<std::size_t>(s)] = std::max(rmax_[static_cast<std::size_t>(s)], tr);
    }
}

bool RadialProfile::axially_clear(const Vec3& d, double r) const noexcept {
    if (rmax_.empty()) return true;
    const double h = dot(d, axis_);
    const double reach = r + kSlack;
    return h + reach < h0_ || h - reach > h1_;
}

bool RadialProfile::may_touch(const Vec3& d, double r) const noexcept {
    if (rmax_.empty()) return false;
    const double h = dot(d, axis_);
    const double reach = r + kSlack;
    // Most spheres of a bed are above or below the blade: rule them out before the divisions.
    if (h + reach < h0_ || h - reach > h1_) return false;
    const double xlo = (h - reach - h0_) / dh_, xhi = (h + reach - h0_) / dh_;
    if (std::isnan(xlo) || std::isnan(xhi)) return true;  // let the caller's own checks decide
    // xhi >= 0 and xlo <= about the slab count here, so truncation is the floor where it matters
    // (a negative xlo clamps to slab 0 either way).
    const int last = static_cast<int>(rmax_.size()) - 1;
    const int a = std::min(static_cast<int>(std::max(xlo, 0.0)), last);
    const int b = std::min(static_cast<int>(std::min(xhi, static_cast<double>(last))), last);
    double rm = -1.0;
    for (int s = a; s <= b; ++s) rm = std::max(rm, rmax_[static_cast<std::size_t>(s)]);
    if (rm < 0.0) return false;
    const double lim = rm + reach;
    return norm2(d - h * axis_) <= lim * lim;
}

}  // namespace rheo
