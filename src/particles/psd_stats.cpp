// psd_stats.cpp: moments and interpolated percentiles of a list of diameters.
#include "particles/psd_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

namespace rheo {
namespace {

PsdPercentiles percentiles(std::span<const double> sorted, std::span<const double> w) {
    return {weighted_percentile(sorted, w, 0.1), weighted_percentile(sorted, w, 0.5),
            weighted_percentile(sorted, w, 0.9)};
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

double weighted_percentile(std::span<const double> sorted, std::span<const double> weights, double p) {
    double total = 0.0;
    for (double w : weights) total += w;
    double cum = 0.0, prev_pos = 0.0, prev_d = 0.0;
    bool have_prev = false;
    for (std::size_t k = 0; k < sorted.size(); ++k) {
        if (weights[k] <= 0.0) continue;
        const double pos = (cum + 0.5 * weights[k]) / total;
        cum += weights[k];
        if (p <= pos) {
            if (!have_prev) return sorted[k];
            return prev_d + (sorted[k] - prev_d) * (p - prev_pos) / (pos - prev_pos);
        }
        prev_pos = pos;
        prev_d = sorted[k];
        have_prev = true;
    }
    return prev_d;
}

PsdStats psd_stats(std::span<const double> diameters) {
    PsdStats s;
    s.count = diameters.size();
    if (diameters.empty()) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        s.mean = s.sigma = s.min = s.max = nan;
        s.by_number = s.by_mass = {nan, nan, nan};
        return s;
    }
    std::vector<double> d(diameters.begin(), diameters.end());
    std::sort(d.begin(), d.end());
    double sum = 0.0;
    for (double x : d) sum += x;
    s.mean = sum / static_cast<double>(d.size());
    double ss = 0.0;
    for (double x : d) ss += (x - s.mean) * (x - s.mean);
    s.sigma = std::sqrt(ss / static_cast<double>(d.size()));
    s.min = d.front();
    s.max = d.back();
    std::vector<double> w(d.size(), 1.0);
    s.by_number = percentiles(d, w);
    for (std::size_t k = 0; k < d.size(); ++k) w[k] = d[k] * d[k] * d[k];
    s.by_mass = percentiles(d, w);
    return s;
}

nlohmann::json to_json(const PsdStats& s) {
    // Flat, with the unit in every name (docs/outputs.md): d10_number_m is the number-weighted d10.
    return {{"count", s.count},
            {"mean_m", number_or_null(s.mean)},
            {"sigma_m", number_or_null(s.sigma)},
            {"min_m", number_or_null(s.min)},
            {"max_m", number_or_null(s.max)},
            {"d10_number_m", number_or_null(s.by_number.d10)},
            {"d50_number_m", number_or_null(s.by_number.d50)},
            {"d90_number_m", number_or_null(s.by_number.d90)},
            {"d10_mass_m", number_or_null(s.by_mass.d10)},
            {"d50_mass_m", number_or_null(s.by_mass.d50)},
            {"d90_mass_m", number_or_null(s.by_mass.d90)}};
}

}  // namespace rheo
