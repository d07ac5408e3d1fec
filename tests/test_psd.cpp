// Size distributions and PSD statistics: sampled moments against the closed forms, cuts,
// table sampling, mass -> number conversion, percentiles on known data, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/rng.h"
#include "particles/psd_stats.h"
#include "particles/size_distribution.h"
#include "particles/truncated_normal.h"
#include "support/input_error.h"

namespace rheo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> draw(const SizeDistribution& s, int n, std::uint64_t seed = 7) {
    s.validate("test.size");
    Rng rng(seed);
    std::vector<double> d(n);
    for (double& x : d) x = s.sample(rng);
    return d;
}

using test::expect_input_error;

TEST(TruncatedNormal, ClosedFormsAgainstKnownValues) {
    // Untruncated: the normal itself.
    EXPECT_NEAR(truncated_normal_mean(2.0, 0.5, -kInf, kInf), 2.0, 1e-15);
    EXPECT_NEAR(truncated_normal_sd(2.0, 0.5, -kInf, kInf), 0.5, 1e-15);
    // Half-normal (cut at the mean): mean = mu + sigma sqrt(2/pi), sd = sigma sqrt(1 - 2/pi).
    const double pi = 3.14159265358979323846;
    EXPECT_NEAR(truncated_normal_mean(0.0, 1.0, 0.0, kInf), std::sqrt(2.0 / pi), 1e-14);
    EXPECT_NEAR(truncated_normal_sd(0.0, 1.0, 0.0, kInf), std::sqrt(1.0 - 2.0 / pi), 1e-14);
    // Symmetric window [-1, 1]: mean 0, variance 1 - 2 phi(1) / (2 Phi(1) - 1) = 0.29113.
    const double var = 1.0 - 2.0 * normal_pdf(1.0) / (2.0 * normal_cdf(1.0) - 1.0);
    EXPECT_NEAR(truncated_normal_mean(0.0, 1.0, -1.0, 1.0), 0.0, 1e-15);
    EXPECT_NEAR(truncated_normal_sd(0.0, 1.0, -1.0, 1.0), std::sqrt(var), 1e-14);
    EXPECT_NEAR(var, 0.29112509, 1e-8);  // tabulated variance of N(0,1) on [-1, 1]
    // Mass far in the upper tail stays accurate (mirrored): Phi(-8) = 6.22096e-16.
    EXPECT_NEAR(truncated_normal_mass(0.0, 1.0, 8.0, kInf) / 6.220960574271784e-16, 1.0, 1e-9);
}

TEST(TruncatedNormal, QuantileInvertsTheCdfAndStaysInTheWindow) {
    for (double u : {0.0, 1e-9, 0.1, 0.5, 0.9, 1.0 - 1e-12, 1.0}) {
        const double x = truncated_normal_quantile(2.0, 0.6, 0.6, kInf, u);
        EXPECT_GE(x, 0.6);
        const double a = (0.6 - 2.0) / 0.6;
        const double p = (normal_cdf((x - 2.0) / 0.6) - normal_cdf(a)) / (1.0 - normal_cdf(a));
        EXPECT_NEAR(p, u, 1e-12) << u;
    }
    // A window entirely in the upper tail: u = 0.5 gives the conditional median.
    const double x = truncated_normal_quantile(0.0, 1.0, 6.0, 7.0, 0.5);
    const double m = (normal_cdf(-x) - normal_cdf(-7.0)) / (normal_cdf(-6.0) - normal_cdf(-7.0));
    EXPECT_NEAR(m, 0.5, 1e-9);
}

// The paper's PSDs: d0 = 2 mm, sigma 0.2/0.4/0.6 mm, cut at 0.6 mm. 1e5 draws: mean and sigma
// within 2 % of the truncated-normal closed form (the statistical error is ~0.1 % and ~0.3 %),
// nothing below the cut.
TEST(SizeDistribution, PaperNormalPsdMatchesTruncatedNormal) {
    for (double sigma : {0.2e-3, 0.4e-3, 0.6e-3}) {
        const SizeDistribution s = SizeDistribution::normal_distribution(2e-3, sigma, 0.6e-3);
        const std::vector<double> d = draw(s, 100000);
        const PsdStats st = psd_stats(d);
        const double m = truncated_normal_mean(2e-3, sigma, 0.6e-3, kInf);
        const double sd = truncated_normal_sd(2e-3, sigma, 0.6e-3, kInf);
        EXPECT_NEAR(st.mean / m, 1.0, 0.02) << sigma;
        EXPECT_NEAR(st.sigma / sd, 1.0, 0.02) << sigma;
        EXPECT_GE(st.min, 0.6e-3);
        EXPECT_NEAR(s.expected_mean(), m, 1e-15);
        EXPECT_NEAR(s.expected_sigma(), sd, 1e-12 * sd);
    }
    // sigma 0.6 mm: the cut removes 1 - Phi(-7/3) = 0.98 % of the normal and lifts the mean 0.8 %.
    EXPECT_NEAR(truncated_normal_mean(2e-3, 0.6e-3, 0.6e-3, kInf), 2.015889e-3, 1e-9);
}

TEST(SizeDistribution, UpperCutAndThirdMoment) {
    const SizeDistribution s = SizeDistribution::normal_distribution(2e-3, 0.5e-3, 1.2e-3, 2.5e-3);
    const std::vector<double> d = draw(s, 100000, 11);
    double m3 = 0;
    for (double x : d) {
        ASSERT_GE(x, 1.2e-3);
        ASSERT_LE(x, 2.5e-3);
        m3 += x * x * x;
    }
    m3 /= d.size();
    EXPECT_NEAR(m3 / s.expected_moment(3), 1.0, 0.005);
    EXPECT_NEAR(psd_stats(d).mean / s.expected_mean(), 1.0, 0.005);
}

TEST(SizeDistribution, SamplingIsDeterministicForAGivenRngState) {
    const SizeDistribution s = SizeDistribution::normal_distribution(2e-3, 0.4e-3, 0.6e-3);
    EXPECT_EQ(draw(s, 1000, 99), draw(s, 1000, 99));
    EXPECT_NE(draw(s, 1000, 99), draw(s, 1000, 100));
}

TEST(SizeDistribution, SigmaZeroAndMonoAreMonosized) {
    for (double d : draw(SizeDistribution::normal_distribution(2e-3, 0.0, 0.6e-3), 100)) EXPECT_EQ(d, 2e-3);
    for (double d : draw(SizeDistribution::monosized(1.5e-3), 100)) EXPECT_EQ(d, 1.5e-3);
    const PsdStats st = psd_stats(draw(SizeDistribution::monosized(1.5e-3), 10));
    EXPECT_NEAR(st.sigma, 0.0, 1e-15);  // round-off of the mean only
    EXPECT_EQ(st.by_mass.d10, 1.5e-3);
    EXPECT_EQ(st.by_number.d90, 1.5e-3);
}

TEST(SizeDistribution, LognormalMomentsByNumber) {
    // Untruncated: mean = median exp(s^2/2), variance = mean^2 (exp(s^2) - 1), s = ln(gs).
    const double median = 1e-3, gs = 1.5, s = std::log(gs);
    const SizeDistribution ln = SizeDistribution::lognormal_distribution(median, gs);
    const double mean = median * std::exp(0.5 * s * s);
    const double sd = mean * std::sqrt(std::exp(s * s) - 1.0);
    EXPECT_NEAR(ln.expected_mean() / mean, 1.0, 1e-12);
    EXPECT_NEAR(ln.expected_sigma() / sd, 1.0, 1e-9);
    const std::vector<double> d = draw(ln, 100000, 3);
    const PsdStats st = psd_stats(d);
    EXPECT_NEAR(st.mean / mean, 1.0, 0.01);
    EXPECT_NEAR(st.sigma / sd, 1.0, 0.02);
    EXPECT_NEAR(st.by_number.d50 / median, 1.0, 0.01);  // the median is a parameter
    // With cuts: samples inside them, sampled mean matches the truncated closed form.
    const SizeDistribution cut = SizeDistribution::lognormal_distribution(median, gs, 0.8e-3, 1.6e-3);
    const std::vector<double> dc = draw(cut, 100000, 5);
    const PsdStats sc = psd_stats(dc);
    EXPECT_GE(sc.min, 0.8e-3);
    EXPECT_LE(sc.max, 1.6e-3);
    EXPECT_NEAR(sc.mean / cut.expected_mean(), 1.0, 0.005);
    EXPECT_NEAR(sc.sigma / cut.expected_sigma(), 1.0, 0.02);
}

TEST(SizeDistribution, TableSamplesTheNumberFractions) {
    const SizeDistribution t = SizeDistribution::table_distribution({1e-3, 2e-3, 3e-3}, {0.2, 0.5, 0.3},
                                                                    SizeDistribution::Basis::number);
    const std::vector<double> d = draw(t, 100000, 13);
    int n[3] = {0, 0, 0};
    for (double x : d) n[x == 1e-3 ? 0 : x == 2e-3 ? 1 : 2]++;
    // Binomial standard error for 1e5 draws is <= 0.0016: 0.005 is three of them.
    EXPECT_NEAR(n[0] / 1e5, 0.2, 0.005);
    EXPECT_NEAR(n[1] / 1e5, 0.5, 0.005);
    EXPECT_NEAR(n[2] / 1e5, 0.3, 0.005);
    EXPECT_NEAR(t.expected_mean(), 0.2e-3 + 1.0e-3 + 0.9e-3, 1e-15);
}

TEST(SizeDistribution, MassFractionsAreConvertedByDCubed) {
    // Equal mass in 1 mm and 2 mm spheres: 8 times as many 1 mm spheres -> number 8/9, 1/9.
    const SizeDistribution t = SizeDistribution::table_distribution({1e-3, 2e-3}, {0.5, 0.5},
                                                                    SizeDistribution::Basis::mass);
    const std::vector<double> nf = t.number_fractions();
    ASSERT_EQ(nf.size(), 2u);
    EXPECT_NEAR(nf[0], 8.0 / 9.0, 1e-14);
    EXPECT_NEAR(nf[1], 1.0 / 9.0, 1e-14);
    const std::vector<double> d = draw(t, 90000, 17);
    double m_small = 0, m_total = 0;
    for (double x : d) {
        m_total += x * x * x;
        if (x == 1e-3) m_small += x * x * x;
    }
    EXPECT_NEAR(m_small / m_total, 0.5, 0.02);  // the sampled mass fraction comes back
}

TEST(PsdStats, PercentilesOnKnownData) {
    // 1..10 by number: P_k = (k - 1/2)/10, so d10 = 1.5, d50 = 5.5, d90 = 9.5.
    std::vector<double> d;
    for (int k = 10; k >= 1; --k) d.push_back(k);  // unsorted input
    const PsdStats s = psd_stats(d);
    EXPECT_EQ(s.count, 10u);
    EXPECT_DOUBLE_EQ(s.mean, 5.5);
    EXPECT_NEAR(s.sigma, std::sqrt(8.25), 1e-14);  // population variance (n^2 - 1)/12
    EXPECT_EQ(s.min, 1.0);
    EXPECT_EQ(s.max, 10.0);
    EXPECT_NEAR(s.by_number.d10, 1.5, 1e-14);
    EXPECT_NEAR(s.by_number.d50, 5.5, 1e-14);
    EXPECT_NEAR(s.by_number.d90, 9.5, 1e-14);
    // By mass, two sizes 1 and 2 (weights 1 and 8): positions 1/18 and 10/18.
    const std::vector<double> two = {1.0, 2.0};
    const PsdStats m = psd_stats(two);
    EXPECT_NEAR(m.by_mass.d10, 1.0 + (0.1 - 1.0 / 18) / (10.0 / 18 - 1.0 / 18), 1e-14);
    EXPECT_EQ(m.by_mass.d90, 2.0);
    EXPECT_NEAR(m.by_mass.d50, 1.0 + (0.5 - 1.0 / 18) / (9.0 / 18), 1e-14);
    // Sampled normal: d50 by number near the mean, mass percentiles above the number ones.
    const PsdStats n = psd_stats(draw(SizeDistribution::normal_distribution(2e-3, 0.2e-3, 0.6e-3), 100000));
    EXPECT_NEAR(n.by_number.d50 / 2e-3, 1.0, 0.005);
    EXPECT_NEAR(n.by_number.d10 / (2e-3 - 1.2815516 * 0.2e-3), 1.0, 0.01);  // z(0.9) = 1.2815516
    EXPECT_GT(n.by_mass.d50, n.by_number.d50);
}

TEST(PsdStats, JsonShapeAndEmptyList) {
    const std::vector<double> d = {1e-3, 2e-3};
    const nlohmann::json j = to_json(psd_stats(d));
    EXPECT_EQ(j.at("count"), 2);
    EXPECT_DOUBLE_EQ(j.at("mean_m").get<double>(), 1.5e-3);
    // Flat, the unit in every name (docs/outputs.md "Tables and units").
    EXPECT_EQ(j.size(), 11u) << j.dump();
    for (const char* k : {"sigma_m", "min_m", "max_m", "d10_number_m", "d50_number_m", "d90_number_m",
                          "d10_mass_m", "d50_mass_m", "d90_mass_m"})
        EXPECT_TRUE(j.at(k).is_number()) << k;
    const nlohmann::json e = to_json(psd_stats(std::vector<double>{}));
    EXPECT_EQ(e.at("count"), 0);
    EXPECT_TRUE(e.at("mean_m").is_null());
    EXPECT_TRUE(e.at("d10_mass_m").is_null());
}

TEST(SizeDistribution, BadInputNamesKeyValueAndRange) {
    const std::string k = "particles.fill.size";
    expect_input_error([&] { SizeDistribution::normal_distribution(2e-3, -0.1e-3, 0.6e-3).validate(k); },
                       {"particles.fill.size.sigma", "-0.0001", ">= 0"});
    expect_input_error([&] { SizeDistribution::normal_distribution(-2e-3, 0.1e-3).validate(k); },
                       {"particles.fill.size.mean", "> 0"});
    expect_input_error([&] { SizeDistribution::normal_distribution(2e-3, 0.1e-3, 3e-3, 2e-3).validate(k); },
                       {"particles.fill.size.upper", "particles.fill.size.lower", "greater"});
    expect_input_error([&] { SizeDistribution::normal_distribution(2e-3, 0.1e-3, -1e-3).validate(k); },
                       {"particles.fill.size.lower", ">= 0"});
    // Cut 10 sigma above the mean: a window with vanishing probability.
    expect_input_error([&] { SizeDistribution::normal_distribution(2e-3, 0.1e-3, 3e-3).validate(k); },
                       {"particles.fill.size", "keep a fraction", "at least 1e-06"});
    expect_input_error([&] { SizeDistribution::normal_distribution(2e-3, 0.0, 2.5e-3).validate(k); },
                       {"keep a fraction 0"});
    expect_input_error([&] { SizeDistribution::lognormal_distribution(1e-3, 0.5).validate(k); },
                       {"particles.fill.size.geometric_sigma", "0.5", ">= 1"});
    expect_input_error([&] { SizeDistribution::monosized(0.0).validate(k); },
                       {"particles.fill.size.diameter", "> 0"});
    using B = SizeDistribution::Basis;
    expect_input_error([&] { SizeDistribution::table_distribution({}, {}, B::number).validate(k); },
                       {"particles.fill.size.sizes", "empty"});
    expect_input_error([&] { SizeDistribution::table_distribution({1e-3, 2e-3}, {0.5, 0.4}, B::mass).validate(k); },
                       {"particles.fill.size.fractions", "sum to 0.9", "within 1e-06"});
    expect_input_error([&] { SizeDistribution::table_distribution({1e-3, -2e-3}, {0.5, 0.5}, B::number).validate(k); },
                       {"particles.fill.size.sizes[1]", "-0.002", "> 0"});
    expect_input_error([&] { SizeDistribution::table_distribution({1e-3}, {0.5, 0.5}, B::number).validate(k); },
                       {"1 sizes but 2 fractions"});
    expect_input_error([&] { SizeDistribution::table_distribution({1e-3, 2e-3}, {1.5, -0.5}, B::number).validate(k); },
                       {"particles.fill.size.fractions[1]", ">= 0"});
    // Within the 1e-6 tolerance is fine.
    EXPECT_NO_THROW(SizeDistribution::table_distribution({1e-3, 2e-3}, {0.5, 0.5000005}, B::number).validate(k));
}

}  // namespace
}  // namespace rheo
