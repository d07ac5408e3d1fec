// compressibility.cpp: see compressibility.h.
#include "ft4/compressibility.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace rheo {

namespace {

void require_positive(const char* what, double v) {
    if (!(std::isfinite(v) && v > 0))
        throw std::invalid_argument(fmt::format("compressibility: {} is {}: it must be finite and > 0", what, v));
}

}  // namespace

CompressibilityResult compressibility(double initial_height, double mass, double vessel_area,
                                      const std::vector<CompressionStep>& steps) {
    require_positive("the initial (split) height [m]", initial_height);
    require_positive("the split mass [kg]", mass);
    require_positive("the vessel area [m^2]", vessel_area);
    CompressibilityResult r;
    r.initial_height = initial_height;
    const double v0 = vessel_area * initial_height;
    r.initial_bulk_density = mass / v0;
    r.points.reserve(steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const CompressionStep& s = steps[i];
        if (!std::isfinite(s.normal_stress))
            throw std::invalid_argument(fmt::format("compressibility: step {} normal stress is {}: it must be finite",
                                                    i + 1, s.normal_stress));
        if (!(std::isfinite(s.height) && s.height > 0))
            throw std::invalid_argument(fmt::format(
                "compressibility: step {} bed height [m] is {}: it must be finite and > 0", i + 1, s.height));
        const double v = vessel_area * s.height;
        r.points.push_back({s.normal_stress, s.height, 100.0 * (v0 - v) / v0, mass / v});
    }
    return r;
}

void to_json(nlohmann::ordered_json& j, const CompressibilityResult& r) {
    j = nlohmann::ordered_json::object();
    j["initial_height_mm"] = r.initial_height * 1e3;
    j["initial_bulk_density_kg_per_m3"] = r.initial_bulk_density;
    auto steps = nlohmann::ordered_json::array();
    for (const auto& p : r.points)
        steps.push_back({{"normal_stress_kPa", p.normal_stress * 1e-3},
                         {"height_mm", p.height * 1e3},
                         {"compressibility_pct", p.compressibility_pct},
                         {"bulk_density_kg_per_m3", p.bulk_density}});
    j["steps"] = steps;
}

}  // namespace rheo
