// psd_stats.h: statistics of a sampled particle size distribution (for summary.json).
//
// From a list of diameters [m]:
//   count, mean and sigma by number (sigma = population standard deviation, divided by n),
//   min, max, and d10/d50/d90 by number and by mass (weight d^3, i.e. volume at one density).
// Percentile definition (interpolated, "midpoint" / Hazen rule generalised to weights): sort the
// diameters d_1 <= ... <= d_n with weights w_k (1 by number, d_k^3 by mass), give each the
// cumulative position P_k = (w_1 + ... + w_k - w_k / 2) / sum(w), and interpolate d linearly in
// P between neighbouring points; p below P_1 gives d_1, above P_n gives d_n. By number this is
// the percentile at P_k = (k - 1/2) / n; for a single diameter every percentile is that diameter.
// An empty list gives count 0 and NaN everywhere (written as null in JSON).
#pragma once

#include <cstddef>
#include <span>

#include <nlohmann/json_fwd.hpp>

namespace rheo {

struct PsdPercentiles {
    double d10 = 0.0, d50 = 0.0, d90 = 0.0;
};

struct PsdStats {
    std::size_t count = 0;
    double mean = 0.0;   // [m], by number
    double sigma = 0.0;  // [m], by number, population standard deviation
    double min = 0.0, max = 0.0;
    PsdPercentiles by_number;
    PsdPercentiles by_mass;
};

PsdStats psd_stats(std::span<const double> diameters);

// Weighted percentile (p in [0, 1]) by the definition above; `sorted` ascending, weights >= 0
// with a positive sum, same length.
double weighted_percentile(std::span<const double> sorted, std::span<const double> weights, double p);

// {"count", "mean_m", "sigma_m", "min_m", "max_m", "d10_number_m", "d50_number_m", "d90_number_m",
// "d10_mass_m", "d50_mass_m", "d90_mass_m"} (metres; null for an empty set).
nlohmann::json to_json(const PsdStats& s);

}  // namespace rheo
