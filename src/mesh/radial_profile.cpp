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

bool RadialProfile::may_touch(const Vec3& d, double r) const noexcept {
    if (rmax_.empty()) return false;
    const double h = dot(d, axis_);
    const double reach = r + kSlack;
    const double flo = std::floor((h - reach - h0_) / dh_), fhi = std::floor((h + reach - h0_) / dh_);
    const double last = static_cast<double>(rmax_.size() - 1);
    if (std::isnan(flo) || std::isnan(fhi)) return true;  // let the caller's own checks decide
    if (fhi < 0.0 || flo > last) return false;
    const int a = static_cast<int>(std::max(flo, 0.0)), b = static_cast<int>(std::min(fhi, last));
    double rm = -1.0;
    for (int s = a; s <= b; ++s) rm = std::max(rm, rmax_[static_cast<std::size_t>(s)]);
    if (rm < 0.0) return false;
    const double lim = rm + reach;
    return norm2(d - h * axis_) <= lim * lim;
}

}  // namespace rheo
