// yield_locus.cpp: see yield_locus.h.
#include "ft4/yield_locus.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "ft4/line_fit.h"

namespace rheo {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180.0 / std::numbers::pi;

void require_finite(const char* what, std::size_t i, const ShearPoint& p) {
    if (!std::isfinite(p.normal_stress) || !std::isfinite(p.shear_stress))
        throw std::invalid_argument(fmt::format("yield_locus: {}{} is ({}, {}) Pa: stresses must be finite", what,
                                                i ? fmt::format(" {}", i) : "", p.normal_stress, p.shear_stress));
}

// A value in kPa, or null where it is NaN or infinite.
nlohmann::ordered_json kpa(double pa) {
    return std::isfinite(pa) ? nlohmann::ordered_json(pa * 1e-3) : nlohmann::ordered_json(nullptr);
}
nlohmann::ordered_json num(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

double shear_stress_of_torque(double torque, double radius) {
    if (!(std::isfinite(radius) && radius > 0))
        throw std::invalid_argument(
            fmt::format("shear_stress_of_torque: radius is {} m: it must be finite and > 0", radius));
    return 3.0 * torque / (2.0 * std::numbers::pi * radius * radius * radius);
}

YieldLocus yield_locus(ShearPoint pre_shear, const std::vector<ShearPoint>& failure) {
    require_finite("the pre-shear point", 0, pre_shear);
    for (std::size_t i = 0; i < failure.size(); ++i) require_finite("failure point", i + 1, failure[i]);
    YieldLocus y;
    y.pre_shear = pre_shear;
    y.points = failure;
    y.slope = y.cohesion = y.angle_internal_friction_deg = kNaN;
    y.unconfined_yield_strength = y.major_principal_stress = y.ffc = y.effective_angle_deg = kNaN;
    y.r_squared = y.mps_circle_centre = y.mps_circle_radius = kNaN;

    std::vector<double> sx, tx;
    for (const auto& p : failure) {
        sx.push_back(p.normal_stress);
        tx.push_back(p.shear_stress);
    }
    const LineFit fit = fit_line(sx, tx);
    if (!fit.ok) {
        y.notes.push_back(failure.size() < 2
                              ? fmt::format("{} failure point(s): a yield locus needs at least 2; no locus, no "
                                            "Mohr circles", failure.size())
                              : fmt::format("all {} failure points are at one normal stress ({} kPa): no locus, "
                                            "no Mohr circles", failure.size(), failure.front().normal_stress * 1e-3));
        return y;
    }
    const double m = fit.slope;
    // An intercept within rounding of zero (1e-12 of the largest failure shear stress) is 0: a
    // locus through the origin must give sigma_c = 0 and ffc = inf, not a sign of rounding noise.
    double tau_max = 0;
    for (const auto& p : failure) tau_max = std::max(tau_max, std::abs(p.shear_stress));
    const double c = std::abs(fit.intercept) <= 1e-12 * tau_max ? 0.0 : fit.intercept;
    y.slope = m;
    y.cohesion = c;
    y.r_squared = fit.r_squared;
    y.angle_internal_friction_deg = std::atan(m) * kDeg;
    if (c < 0) {
        y.negative_cohesion = true;
        y.notes.push_back(m > 0 ? fmt::format("the fitted cohesion is negative ({:.6g} kPa), kept as fitted: the "
                                              "locus meets tau = 0 at sigma = {:.6g} kPa > 0", c * 1e-3, -c / m * 1e-3)
                                : fmt::format("the fitted cohesion is negative ({:.6g} kPa), kept as fitted", c * 1e-3));
    }
    if (!(m > 0)) {
        y.notes.push_back(fmt::format("the locus slope is {:.6g} (angle of internal friction <= 0): no Mohr circle "
                                      "construction; unconfined yield strength, major principal stress, ffc and "
                                      "effective angle are null", m));
        return y;
    }
    const double phi = std::atan(m), s = std::sin(phi), k = std::cos(phi);

    // Unconfined yield strength: the circle through the origin tangent to the locus.
    if (c > 0) {
        y.unconfined_yield_strength = 2.0 * c * (1.0 + s) / k;
    } else {
        y.unconfined_yield_strength = 0;
        y.notes.push_back(c == 0 ? std::string("cohesion is 0: the unconfined yield strength is 0")
                                 : std::string("no circle through the origin is tangent to a locus with negative "
                                               "cohesion: the unconfined yield strength is 0"));
    }

    // Major principal stress: the circle through the pre-shear point tangent to the locus.
    // Centre sigma_m, radius r = sigma_m s + c k; (sigma_pre - sigma_m)^2 + tau_pre^2 = r^2 is
    // k^2 sigma_m^2 - 2 (sigma_pre + s c k) sigma_m + (sigma_pre^2 + tau_pre^2 - c^2 k^2) = 0.
    // Of its two roots the smaller is taken: that circle touches the locus at
    // sigma_t = sigma_m - r s <= sigma_pre, on the measured locus, which ends at the pre-shear
    // point (Jenike, Schulze); the larger circle touches the extrapolated locus beyond it.
    const double sp = pre_shear.normal_stress, tp = pre_shear.shear_stress;
    const double locus_at_pre = c + m * sp;
    if (std::abs(tp) > locus_at_pre) {
        y.notes.push_back(fmt::format(
            "the pre-shear point ({:.6g} kPa, {:.6g} kPa) lies above the yield locus (tau = {:.6g} kPa there): the "
            "locus is steeper than the pre-shear point allows and no circle through it is tangent to the locus; "
            "major principal stress, ffc and effective angle are null",
            sp * 1e-3, tp * 1e-3, locus_at_pre * 1e-3));
        return y;
    }
    const double b = sp + s * c * k;
    double disc = b * b - k * k * (sp * sp + tp * tp - c * c * k * k);
    if (disc < 0 && disc > -1e-12 * b * b) disc = 0;  // a point on the locus: a double root, rounded
    const double sm = disc >= 0 ? (b - std::sqrt(disc)) / (k * k) : kNaN;
    const double r = sm * s + c * k;
    if (!(disc >= 0) || !(sm > 0) || !(r > 0)) {
        y.notes.push_back(fmt::format(
            "no circle through the pre-shear point ({:.6g} kPa, {:.6g} kPa) is tangent to the locus with a positive "
            "centre and radius: major principal stress, ffc and effective angle are null", sp * 1e-3, tp * 1e-3));
        return y;
    }
    y.mps_circle_centre = sm;
    y.mps_circle_radius = r;
    y.major_principal_stress = sm + r;
    if (r <= sm) {
        y.effective_angle_deg = std::asin(r / sm) * kDeg;
    } else {
        y.notes.push_back(fmt::format("the major principal stress circle (centre {:.6g} kPa, radius {:.6g} kPa) "
                                      "reaches below sigma = 0: no effective angle of internal friction",
                                      sm * 1e-3, r * 1e-3));
    }
    if (y.unconfined_yield_strength > 0) {
        y.ffc = y.major_principal_stress / y.unconfined_yield_strength;
    } else {
        y.ffc = std::numeric_limits<double>::infinity();
        y.notes.push_back("the unconfined yield strength is 0: ffc is infinite (null in summary.json, "
                          "\"ffc_infinite\": true)");
    }
    return y;
}

void to_json(nlohmann::ordered_json& j, const YieldLocus& y) {
    j = nlohmann::ordered_json::object();
    j["pre_shear_normal_stress_kPa"] = kpa(y.pre_shear.normal_stress);
    j["pre_shear_shear_stress_kPa"] = kpa(y.pre_shear.shear_stress);
    auto pts = nlohmann::ordered_json::array();
    for (const auto& p : y.points)
        pts.push_back({{"normal_stress_kPa", kpa(p.normal_stress)}, {"shear_stress_kPa", kpa(p.shear_stress)}});
    j["points"] = pts;
    j["slope"] = num(y.slope);
    j["cohesion_kPa"] = kpa(y.cohesion);
    j["unconfined_yield_strength_kPa"] = kpa(y.unconfined_yield_strength);
    j["major_principal_stress_kPa"] = kpa(y.major_principal_stress);
    j["ffc"] = num(y.ffc);
    if (std::isinf(y.ffc) && y.ffc > 0) j["ffc_infinite"] = true;
    j["angle_internal_friction_deg"] = num(y.angle_internal_friction_deg);
    j["effective_angle_deg"] = num(y.effective_angle_deg);
    j["r_squared"] = num(y.r_squared);
    j["mps_circle_centre_kPa"] = kpa(y.mps_circle_centre);
    j["mps_circle_radius_kPa"] = kpa(y.mps_circle_radius);
    j["negative_cohesion"] = y.negative_cohesion;
    j["notes"] = y.notes;
}

}  // namespace rheo
