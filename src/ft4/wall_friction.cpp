// wall_friction.cpp: see wall_friction.h.
#include "ft4/wall_friction.h"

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

nlohmann::ordered_json num(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

WallFrictionResult wall_friction(const std::vector<ShearPoint>& steps) {
    WallFrictionResult r;
    std::vector<double> sx, tx;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const ShearPoint& p = steps[i];
        if (!std::isfinite(p.normal_stress) || !std::isfinite(p.shear_stress))
            throw std::invalid_argument(fmt::format("wall_friction: step {} is ({}, {}) Pa: stresses must be finite",
                                                    i + 1, p.normal_stress, p.shear_stress));
        double angle = kNaN;
        if (p.normal_stress > 0) {
            angle = std::atan(p.shear_stress / p.normal_stress) * kDeg;
        } else {
            r.notes.push_back(fmt::format("step {}: normal stress {:.6g} kPa <= 0, no wall friction angle", i + 1,
                                          p.normal_stress * 1e-3));
        }
        r.points.push_back({p.normal_stress, p.shear_stress, angle});
        sx.push_back(p.normal_stress);
        tx.push_back(p.shear_stress);
    }
    const LineFit fit = fit_line(sx, tx);
    r.locus_slope = fit.slope;
    r.adhesion = fit.intercept;
    r.r_squared = fit.r_squared;
    r.locus_angle_deg = fit.ok ? std::atan(fit.slope) * kDeg : kNaN;
    if (!fit.ok)
        r.notes.push_back(steps.size() < 2
                              ? fmt::format("{} step(s): a wall yield locus needs at least 2; no locus", steps.size())
                              : fmt::format("all {} steps are at one normal stress: no wall yield locus", steps.size()));
    return r;
}

void to_json(nlohmann::ordered_json& j, const WallFrictionResult& r) {
    j = nlohmann::ordered_json::object();
    auto pts = nlohmann::ordered_json::array();
    for (const auto& p : r.points)
        pts.push_back({{"normal_stress_kPa", num(p.normal_stress * 1e-3)},
                       {"shear_stress_kPa", num(p.shear_stress * 1e-3)},
                       {"wall_friction_angle_deg", num(p.angle_deg)}});
    j["points"] = pts;
    j["locus_angle_deg"] = num(r.locus_angle_deg);
    j["locus_slope"] = num(r.locus_slope);
    j["adhesion_kPa"] = num(r.adhesion * 1e-3);
    j["r_squared"] = num(r.r_squared);
    j["notes"] = r.notes;
}

}  // namespace rheo
