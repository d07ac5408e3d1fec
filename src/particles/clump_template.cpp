// clump_template.cpp: union mass properties, principal frame, validation and scaling.
#include "particles/clump_template.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "particles/sphere_union.h"

namespace rheo {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Products of inertia below this fraction of the trace count as zero: the input axes are
// already principal and are kept (only reordered), instead of the eigen-solver's arbitrary
// choice among (nearly) equal moments.
constexpr double kDiagonalTolerance = 1e-9;

void validate_members(const std::string& name, const std::vector<Vec3>& offsets,
                      const std::vector<double>& radii) {
    if (offsets.empty() && radii.empty())
        throw InputError(fmt::format("clump template '{}' has no member spheres: give at least one "
                                     "offset and radius", name));
    if (offsets.size() != radii.size())
        throw InputError(fmt::format("clump template '{}': {} offsets but {} radii: give one radius "
                                     "per offset", name, offsets.size(), radii.size()));
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        if (!is_finite(offsets[i]))
            throw InputError(fmt::format("clump template '{}': member {} offset [{}, {}, {}] m: must "
                                         "be finite", name, i, offsets[i].x, offsets[i].y, offsets[i].z));
        if (!(radii[i] > 0.0) || std::isinf(radii[i]))
            throw InputError(fmt::format("clump template '{}': member {} radius = {} m: must be a "
                                         "finite radius > 0", name, i, radii[i]));
    }
}

// Principal axes (columns) with ascending moments and det = +1.
Eigen::Matrix3d principal_axes(const Eigen::Matrix3d& I, Eigen::Vector3d& moments) {
    const double off = std::max({std::abs(I(0, 1)), std::abs(I(0, 2)), std::abs(I(1, 2))});
    Eigen::Matrix3d R;
    if (off <= kDiagonalTolerance * I.trace()) {
        std::array<int, 3> order{0, 1, 2};
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return I(a, a) < I(b, b); });
        R.setZero();
        for (int k = 0; k < 3; ++k) {
            R(order[k], k) = 1.0;
            moments(k) = I(order[k], order[k]);
        }
    } else {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
        moments = es.eigenvalues();
        R = es.eigenvectors();
    }
    if (R.determinant() < 0.0) R.col(2) = -R.col(2);
    return R;
}

}  // namespace

ClumpTemplate make_template(const std::string& name, const std::vector<Vec3>& offsets,
                            const std::vector<double>& radii, double sphericity_ideal) {
    validate_members(name, offsets, radii);
    const SphereUnionProperties u = sphere_union_properties(offsets, radii);
    if (!(u.volume > 0.0) || !std::isfinite(u.volume))
        throw InputError(fmt::format("clump template '{}': the union of its spheres has volume {} "
                                     "m^3: must be finite and > 0", name, u.volume));
    ClumpTemplate t;
    t.name = name;
    t.volume = u.volume;
    t.d_equivalent = std::cbrt(6.0 * u.volume / kPi);
    t.com_input = u.centroid;
    t.mass_properties_exact = u.exact;
    Eigen::Vector3d moments;
    t.rotation = principal_axes(u.inertia, moments);
    t.principal_moments = {moments(0), moments(1), moments(2)};
    t.radii = radii;
    t.offsets.reserve(offsets.size());
    for (const Vec3& p : offsets) {
        const Vec3 d = p - u.centroid;
        const Eigen::Vector3d q = t.rotation.transpose() * Eigen::Vector3d(d.x, d.y, d.z);
        t.offsets.push_back({q.x(), q.y(), q.z()});
    }
    t.surface_area_union = sphere_union_surface_area(offsets, radii);
    t.sphericity_union = sphericity(t.volume, t.surface_area_union);
    t.sphericity_ideal = sphericity_ideal;
    return t;
}

ClumpTemplate scale_to_equivalent_diameter(const ClumpTemplate& tpl, double d_v) {
    if (!(d_v > 0.0) || std::isinf(d_v))
        throw InputError(fmt::format("clump template '{}': volume-equivalent diameter {} m: must be "
                                     "finite and > 0", tpl.name, d_v));
    const double s = d_v / tpl.d_equivalent;
    ClumpTemplate t = tpl;
    for (Vec3& p : t.offsets) p *= s;
    for (double& r : t.radii) r *= s;
    t.com_input *= s;
    t.volume *= s * s * s;
    t.d_equivalent = d_v;
    const double s5 = s * s * s * s * s;
    for (double& I : t.principal_moments) I *= s5;
    t.surface_area_union *= s * s;
    return t;
}

}  // namespace rheo
