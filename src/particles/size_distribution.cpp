// size_distribution.cpp: validation, sampling and analytic moments of SizeDistribution.
#include "particles/size_distribution.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "particles/truncated_normal.h"

namespace rheo {
namespace {

// Smallest probability a truncation window may keep.
constexpr double kMinWindowMass = 1e-6;
constexpr double kFractionTolerance = 1e-6;

[[noreturn]] void bad(const std::string& key, const char* field, double value, const char* allowed) {
    throw InputError(fmt::format("{}.{} = {}: {}", key, field, value, allowed));
}

// The number weight of table row i (unnormalised).
double number_weight(const SizeDistribution& s, std::size_t i) {
    const double d = s.sizes[i];
    return s.basis == SizeDistribution::Basis::mass ? s.fractions[i] / (d * d * d) : s.fractions[i];
}

// Parameters of the normal in the sampled variable: d (normal) or ln d (lognormal).
struct Gauss {
    double mu, sigma, a, b;
};
Gauss gauss_of(const SizeDistribution& s) {
    if (s.kind == SizeDistribution::Kind::normal) return {s.mean, s.sigma, s.lower, s.upper};
    const double ninf = -std::numeric_limits<double>::infinity();
    return {std::log(s.median), std::log(s.geometric_sigma), s.lower > 0 ? std::log(s.lower) : ninf,
            std::log(s.upper)};
}

void validate_cuts(const SizeDistribution& s, const std::string& key) {
    if (!(s.lower >= 0.0) || std::isinf(s.lower))
        bad(key, "lower", s.lower, "must be a finite diameter >= 0 m");
    if (!(s.upper > s.lower))
        throw InputError(fmt::format("{}.upper = {} m: must be greater than {}.lower = {} m", key,
                                     s.upper, key, s.lower));
    const Gauss g = gauss_of(s);
    const double z = truncated_normal_mass(g.mu, g.sigma, g.a, g.b);
    if (!(z >= kMinWindowMass))
        throw InputError(fmt::format(
            "{}: the cuts lower = {} m, upper = {} m keep a fraction {:.3g} of the distribution: "
            "must keep at least {:g}; move the cuts towards the {}",
            key, s.lower, s.upper, z, kMinWindowMass,
            s.kind == SizeDistribution::Kind::normal ? "mean" : "median"));
}

// A distribution of `kind` truncated to [lower, upper] (its own parameters still to be set).
SizeDistribution truncated(SizeDistribution::Kind kind, double lower, double upper) {
    SizeDistribution s;
    s.kind = kind;
    s.lower = lower;
    s.upper = upper;
    return s;
}

}  // namespace

SizeDistribution SizeDistribution::monosized(double d) {
    SizeDistribution s;
    s.kind = Kind::mono;
    s.diameter = d;
    return s;
}

SizeDistribution SizeDistribution::normal_distribution(double mean, double sigma, double lower,
                                                       double upper) {
    SizeDistribution s = truncated(Kind::normal, lower, upper);
    s.mean = mean;
    s.sigma = sigma;
    return s;
}

SizeDistribution SizeDistribution::lognormal_distribution(double median, double geometric_sigma,
                                                          double lower, double upper) {
    SizeDistribution s = truncated(Kind::lognormal, lower, upper);
    s.median = median;
    s.geometric_sigma = geometric_sigma;
    return s;
}

SizeDistribution SizeDistribution::table_distribution(std::vector<double> sizes,
                                                      std::vector<double> fractions, Basis basis) {
    SizeDistribution s;
    s.kind = Kind::table;
    s.sizes = std::move(sizes);
    s.fractions = std::move(fractions);
    s.basis = basis;
    return s;
}

void SizeDistribution::validate(const std::string& key) const {
    switch (kind) {
    case Kind::mono:
        if (!(diameter > 0.0) || std::isinf(diameter))
            bad(key, "diameter", diameter, "must be a finite diameter > 0 m");
        return;
    case Kind::normal:
        if (!(mean > 0.0) || std::isinf(mean)) bad(key, "mean", mean, "must be a finite diameter > 0 m");
        if (!(sigma >= 0.0) || std::isinf(sigma))
            bad(key, "sigma", sigma, "must be a finite standard deviation >= 0 m (0 = monosized)");
        validate_cuts(*this, key);
        return;
    case Kind::lognormal:
        if (!(median > 0.0) || std::isinf(median))
            bad(key, "median", median, "must be a finite diameter > 0 m");
        if (!(geometric_sigma >= 1.0) || std::isinf(geometric_sigma))
            bad(key, "geometric_sigma", geometric_sigma,
                "must be a finite geometric standard deviation >= 1 (1 = monosized)");
        validate_cuts(*this, key);
        return;
    case Kind::table: {
        if (sizes.empty()) throw InputError(fmt::format("{}.sizes is empty: give at least one diameter", key));
        if (sizes.size() != fractions.size())
            throw InputError(fmt::format("{}: {} sizes but {} fractions: give one fraction per size",
                                         key, sizes.size(), fractions.size()));
        double sum = 0.0;
        for (std::size_t i = 0; i < sizes.size(); ++i) {
            if (!(sizes[i] > 0.0) || std::isinf(sizes[i]))
                throw InputError(fmt::format("{}.sizes[{}] = {}: must be a finite diameter > 0 m",
                                             key, i, sizes[i]));
            if (!(fractions[i] >= 0.0) || std::isinf(fractions[i]))
                throw InputError(fmt::format("{}.fractions[{}] = {}: must be a finite fraction >= 0",
                                             key, i, fractions[i]));
            sum += fractions[i];
        }
        if (!(std::abs(sum - 1.0) <= kFractionTolerance))
            throw InputError(fmt::format("{}.fractions sum to {:.9g}: must sum to 1 within {:g}", key,
                                         sum, kFractionTolerance));
        return;
    }
    }
}

double SizeDistribution::sample(Rng& rng) const {
    const double u = rng.uniform();
    switch (kind) {
    case Kind::mono: return diameter;
    case Kind::normal: return truncated_normal_quantile(mean, sigma, lower, upper, u);
    case Kind::lognormal: {
        const Gauss g = gauss_of(*this);
        return std::clamp(std::exp(truncated_normal_quantile(g.mu, g.sigma, g.a, g.b, u)), lower, upper);
    }
    case Kind::table: {
        double total = 0.0;
        for (std::size_t i = 0; i < sizes.size(); ++i) total += number_weight(*this, i);
        const double target = u * total;
        double cum = 0.0;
        for (std::size_t i = 0; i < sizes.size(); ++i) {
            cum += number_weight(*this, i);
            if (target < cum) return sizes[i];
        }
        // u * total rounded up to total: the last row with a non-zero weight.
        for (std::size_t i = sizes.size(); i-- > 0;)
            if (number_weight(*this, i) > 0.0) return sizes[i];
        return sizes.back();
    }
    }
    return 0.0;
}

std::vector<double> SizeDistribution::number_fractions() const {
    std::vector<double> n;
    if (kind != Kind::table) return n;
    double total = 0.0;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        n.push_back(number_weight(*this, i));
        total += n.back();
    }
    for (double& x : n) x /= total;
    return n;
}

double SizeDistribution::expected_moment(int k) const {
    switch (kind) {
    case Kind::mono: return std::pow(diameter, k);
    case Kind::normal: {
        // Moments of the truncated normal from its mean and variance (k <= 2), or by the
        // recurrence E[x^k] = mu E[x^(k-1)] + (k-1) sigma^2 E[x^(k-2)] - sigma [b^(k-1) phi(beta)
        // - a^(k-1) phi(alpha)] / Z for k = 3.
        const double m1 = truncated_normal_mean(mean, sigma, lower, upper);
        const double sd = truncated_normal_sd(mean, sigma, lower, upper);
        const double m2 = sd * sd + m1 * m1;
        if (k == 1) return m1;
        if (k == 2) return m2;
        if (sigma == 0.0) return std::pow(mean, k);
        const double alpha = (lower - mean) / sigma, beta = (upper - mean) / sigma;
        const double z = truncated_normal_mass(mean, sigma, lower, upper);
        const double tail_b = std::isinf(upper) ? 0.0 : upper * upper * normal_pdf(beta);
        const double tail_a = lower * lower * normal_pdf(alpha);
        return mean * m2 + 2.0 * sigma * sigma * m1 - sigma * (tail_b - tail_a) / z;
    }
    case Kind::lognormal: {
        // E[d^k | a <= d <= b] = exp(k mu + k^2 s^2 / 2) [Phi(beta - k s) - Phi(alpha - k s)] / Z.
        const Gauss g = gauss_of(*this);
        if (g.sigma == 0.0) return std::pow(median, k);
        const double alpha = (g.a - g.mu) / g.sigma, beta = (g.b - g.mu) / g.sigma;
        const double z = truncated_normal_mass(g.mu, g.sigma, g.a, g.b);
        const double ks = k * g.sigma;
        const double shifted = truncated_normal_mass(0.0, 1.0, alpha - ks, beta - ks);
        return std::exp(k * g.mu + 0.5 * ks * ks) * shifted / z;
    }
    case Kind::table: {
        const std::vector<double> n = number_fractions();
        double m = 0.0;
        for (std::size_t i = 0; i < n.size(); ++i) m += n[i] * std::pow(sizes[i], k);
        return m;
    }
    }
    return 0.0;
}

double SizeDistribution::expected_sigma() const {
    const double m1 = expected_moment(1);
    return std::sqrt(std::max(expected_moment(2) - m1 * m1, 0.0));
}

}  // namespace rheo
