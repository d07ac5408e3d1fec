// size_distribution.h: the particle size distribution of a fill, as a plain value.
//
// Four kinds, all by NUMBER (the probability that one drawn particle has diameter d), all in
// metres:
//   mono       every particle has `diameter`.
//   normal     N(mean, sigma^2) truncated to [lower, upper] (the paper's PSD: mean 2 mm,
//              sigma 0-0.6 mm, cut below 0.6 mm). `mean` and `sigma` are those of the normal
//              BEFORE truncation; expected_mean()/expected_sigma() give the moments after it.
//              sigma = 0 is the monosized limit.
//   lognormal  ln d ~ N(ln median, ln(geometric_sigma)^2), truncated to [lower, upper]:
//              parameterised by the MEDIAN of the untruncated distribution and the geometric
//              standard deviation (>= 1; 1 is monosized). Mean = median exp(ln(gs)^2 / 2).
//   table      diameters `sizes` with `fractions` by number or by mass; mass fractions are
//              converted to number fractions with weights f_i / d_i^3 (normalised).
// Cuts default to [0, +inf). Every draw uses exactly one Rng::uniform() (inverse CDF), so the
// sequence of diameters depends on the Rng state alone.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/rng.h"

namespace rheo {

struct SizeDistribution {
    enum class Kind { mono, normal, lognormal, table };
    enum class Basis { number, mass };

    Kind kind = Kind::mono;
    double diameter = 0.0;         // mono [m]
    double mean = 0.0;             // normal: mean before truncation [m]
    double sigma = 0.0;            // normal: standard deviation before truncation [m]
    double median = 0.0;           // lognormal: median before truncation [m]
    double geometric_sigma = 1.0;  // lognormal: exp(standard deviation of ln d), >= 1
    double lower = 0.0;            // normal, lognormal: lower cut [m]
    double upper = std::numeric_limits<double>::infinity();  // upper cut [m]
    std::vector<double> sizes;     // table: diameters [m]
    std::vector<double> fractions; // table: fractions, summing to 1 within 1e-6
    Basis basis = Basis::number;   // table: what `fractions` are

    static SizeDistribution monosized(double d);
    static SizeDistribution normal_distribution(double mean, double sigma, double lower = 0.0,
                                                double upper = std::numeric_limits<double>::infinity());
    static SizeDistribution lognormal_distribution(double median, double geometric_sigma,
                                                   double lower = 0.0,
                                                   double upper = std::numeric_limits<double>::infinity());
    static SizeDistribution table_distribution(std::vector<double> sizes, std::vector<double> fractions,
                                               Basis basis);

    // Throws InputError naming `key` + ".field" (e.g. "particles.fill.size.sigma"), the value and
    // what is allowed. Call once before sample().
    void validate(const std::string& key) const;

    // One diameter [m], from one uniform draw. Requires a validated distribution.
    double sample(Rng& rng) const;

    // Table: the number fractions (mass fractions converted); other kinds: empty.
    std::vector<double> number_fractions() const;

    // E[d^k] by number of the distribution as sampled (after truncation), k = 1, 2, 3.
    double expected_moment(int k) const;
    double expected_mean() const { return expected_moment(1); }
    double expected_sigma() const;
};

}  // namespace rheo
