// test_study_analysis.cpp: effects, response surfaces, PCA and replicate statistics on
// matrices with known answers (src/stats/regression.h, student_t.h, pca.h; src/study/point_stats.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/rng.h"
#include "study/analyze.h"
#include "stats/design.h"
#include "stats/pca.h"
#include "study/point_stats.h"
#include "stats/regression.h"
#include "stats/student_t.h"
#include "support/files.h"

using namespace rheo::stats;
using namespace rheo::study;

namespace {

Eigen::MatrixXd to_eigen(const std::vector<std::vector<int>>& s) {
    Eigen::MatrixXd m(static_cast<Eigen::Index>(s.size()), static_cast<Eigen::Index>(s[0].size()));
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = 0; j < s[0].size(); ++j) m(i, j) = s[i][j];
    return m;
}

double find(const SurfaceFit& f, const std::string& term) {
    for (std::size_t t = 0; t < f.terms.size(); ++t)
        if (f.terms[t] == term) return f.coefficient[t];
    ADD_FAILURE() << "no term " << term;
    return NAN;
}

}  // namespace

TEST(StudyEffects, TwoLevelFactorialEffectsAreTheClassicalContrasts) {
    // 2^3 full factorial, y = 10 + 3 A - 2 B + 1.5 A B + 0.5 C (coded): effects are twice the
    // coefficients, i.e. the mean at + minus the mean at -. Levels in raw units (A: 0.1/0.5).
    const FractionalDesign d = fractional_factorial(3, {}, "t");
    Eigen::MatrixXd coded = to_eigen(d.signs);
    Eigen::MatrixXd raw = coded;
    raw.col(0) = 0.3 + 0.2 * coded.col(0).array();
    raw.col(1) = 1e5 + 5e4 * coded.col(1).array();
    Eigen::VectorXd y(8);
    for (int i = 0; i < 8; ++i)
        y(i) = 10 + 3 * coded(i, 0) - 2 * coded(i, 1) + 1.5 * coded(i, 0) * coded(i, 1) + 0.5 * coded(i, 2);
    const SurfaceFit f = fit_surface(raw, y, "interaction", {"A", "B", "C"});
    EXPECT_TRUE(f.aliased.empty());
    EXPECT_NEAR(2 * find(f, "A"), 6.0, 1e-12);
    EXPECT_NEAR(2 * find(f, "B"), -4.0, 1e-12);
    EXPECT_NEAR(2 * find(f, "A*B"), 3.0, 1e-12);
    EXPECT_NEAR(2 * find(f, "C"), 1.0, 1e-12);
    EXPECT_NEAR(find(f, "A*C"), 0.0, 1e-12);
    EXPECT_NEAR(f.intercept, 10.0, 1e-12);
    EXPECT_NEAR(f.r2, 1.0, 1e-12);
    // Classical contrast for A: mean(y | A = +) - mean(y | A = -).
    double plus = 0, minus = 0;
    for (int i = 0; i < 8; ++i) (coded(i, 0) > 0 ? plus : minus) += y(i) / 4;
    EXPECT_NEAR(plus - minus, 2 * find(f, "A"), 1e-12);
}

TEST(StudyEffects, ResolutionThreeFractionReportsAliasedInteractions) {
    // 2^(3-1), C = AB: the AB column equals C, so A*B is aliased with C and left out.
    const FractionalDesign d = fractional_factorial(3, {"C=AB"}, "t");
    const Eigen::MatrixXd x = to_eigen(d.signs);
    Eigen::VectorXd y(4);
    for (int i = 0; i < 4; ++i) y(i) = 1 + 2 * x(i, 0) + 3 * x(i, 2);
    const SurfaceFit f = fit_surface(x, y, "interaction", {"A", "B", "C"});
    EXPECT_NEAR(find(f, "A"), 2.0, 1e-12);
    EXPECT_NEAR(find(f, "C"), 3.0, 1e-12);
    EXPECT_EQ(f.aliased, (std::vector<std::string>{"A*B", "A*C", "B*C"}));
}

TEST(StudySurface, QuadraticSurfaceRecoversItsCoefficients) {
    // 3^2 factorial on [0, 2] x [10, 30]; y quadratic in the coded factors.
    Factor a, b;
    a.levels = {0, 1, 2};
    b.levels = {10, 20, 30};
    const Matrix m = design_full_factorial({a, b});
    Eigen::MatrixXd x(9, 2);
    Eigen::VectorXd y(9);
    for (int i = 0; i < 9; ++i) {
        x(i, 0) = m[i][0];
        x(i, 1) = m[i][1];
        const double u = m[i][0] - 1, v = (m[i][1] - 20) / 10;
        y(i) = 5 + u - 2 * v + 0.5 * u * v + 3 * u * u - v * v;
    }
    const SurfaceFit f = fit_surface(x, y, "quadratic", {"a", "b"});
    EXPECT_NEAR(f.intercept, 5, 1e-10);
    EXPECT_NEAR(find(f, "a"), 1, 1e-10);
    EXPECT_NEAR(find(f, "b"), -2, 1e-10);
    EXPECT_NEAR(find(f, "a*b"), 0.5, 1e-10);
    EXPECT_NEAR(find(f, "a^2"), 3, 1e-10);
    EXPECT_NEAR(find(f, "b^2"), -1, 1e-10);
    EXPECT_NEAR(f.r2, 1.0, 1e-12);
    // Standardised coefficient of a term = b sd(x_term) / sd(y).
    const SurfaceFit lin = fit_surface(x, y, "linear", {"a", "b"});
    const double sy = std::sqrt((y.array() - y.mean()).square().sum() / 8);
    const double sa = std::sqrt(6.0 / 8);  // coded a = -1,0,1 three times each
    EXPECT_NEAR(lin.std_coefficient[0], lin.coefficient[0] * sa / sy, 1e-12);
    EXPECT_LT(lin.r2, 1.0);
}

// The incomplete beta and the t distribution against closed forms: I_x(a, 1) = x^a,
// I_x(1, b) = 1 - (1 - x)^b; two-sided p of t(1) = 1 - (2/pi) atan|t|, of t(2) =
// 1 - |t| / sqrt(2 + t^2); and the tabulated 97.5 % quantiles t(10) = 2.228139,
// t(30) = 2.042272 (p = 0.05), tolerance 1e-6; the normal limit 1.959964 at dof 1e5.
TEST(StudyStats, StudentTTailMatchesClosedForms) {
    for (double x : {0.01, 0.3, 0.5, 0.77, 0.99})
        for (double a : {0.5, 2.0, 7.5}) {
            EXPECT_NEAR(regularized_incomplete_beta(a, 1.0, x), std::pow(x, a), 1e-12) << a << " " << x;
            EXPECT_NEAR(regularized_incomplete_beta(1.0, a, x), 1 - std::pow(1 - x, a), 1e-12) << a << " " << x;
        }
    for (double t : {0.0, 0.3, 1.0, 2.5, 12.0, -4.0}) {
        EXPECT_NEAR(student_t_two_sided_p(t, 1), 1 - 2 / M_PI * std::atan(std::abs(t)), 1e-12) << t;
        EXPECT_NEAR(student_t_two_sided_p(t, 2), 1 - std::abs(t) / std::sqrt(2 + t * t), 1e-12) << t;
    }
    EXPECT_NEAR(student_t_two_sided_p(2.228139, 10), 0.05, 1e-6);
    EXPECT_NEAR(student_t_two_sided_p(2.042272, 30), 0.05, 1e-6);
    EXPECT_NEAR(student_t_two_sided_p(1.959964, 100000), 0.05, 1e-5);
    EXPECT_TRUE(std::isnan(student_t_two_sided_p(1.0, 0)));
}

// Straight line y = 1 + 0.5 x + noise on x = 0..11: the coded slope's SE is the textbook
// s / sqrt(sum (x_c - mean)^2) with s^2 = RSS / (n - 2), its p the t(n - 2) tail (1e-12).
// An exact fit with no residual degree of freedom has NaN SE and p.
TEST(StudySurface, CoefficientStandardErrorsAndPValues) {
    const int n = 12;
    Eigen::MatrixXd x(n, 1);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) {
        x(i, 0) = i;
        y(i) = 1 + 0.5 * i + 0.8 * std::sin(1.7 * i);
    }
    const SurfaceFit f = fit_surface(x, y, "linear", {"x"});
    ASSERT_EQ(f.dof, n - 2);
    const Eigen::VectorXd xc = (x.col(0).array() - 5.5) / 5.5;
    const double slope = find(f, "x");
    const Eigen::VectorXd res = y.array() - f.intercept - slope * xc.array();
    const double s = std::sqrt(res.squaredNorm() / (n - 2));
    const double se = s / std::sqrt((xc.array() - xc.mean()).square().sum());
    EXPECT_NEAR(f.residual_sd, s, 1e-12);
    ASSERT_EQ(f.std_error.size(), 1u);
    EXPECT_NEAR(f.std_error[0], se, 1e-12);
    EXPECT_NEAR(f.p_value[0], student_t_two_sided_p(slope / se, n - 2), 1e-12);
    EXPECT_LT(f.p_value[0], 1e-4);  // a slope of 5.5 mJ over the range against noise of 0.8
    // A pure-noise column is not significant here (p well above 0.05).
    Eigen::MatrixXd x2(n, 2);
    x2 << x, Eigen::VectorXd::LinSpaced(n, 0, 1).unaryExpr([](double v) { return std::cos(40 * v); });
    const SurfaceFit g2 = fit_surface(x2, y, "linear", {"x", "noise"});
    EXPECT_GT(g2.p_value[1], 0.05) << g2.coefficient[1];
    // 2^(3-1) fraction fitted exactly: 4 runs, 3 terms + intercept, dof 0.
    const FractionalDesign d = fractional_factorial(3, {"C=AB"}, "t");
    Eigen::VectorXd y4(4);
    const Eigen::MatrixXd x4 = to_eigen(d.signs);
    for (int i = 0; i < 4; ++i) y4(i) = 1 + 2 * x4(i, 0) + 3 * x4(i, 2);
    const SurfaceFit e = fit_surface(x4, y4, "interaction", {"A", "B", "C"});
    EXPECT_EQ(e.dof, 0);
    EXPECT_TRUE(std::isnan(e.std_error[0]));
    EXPECT_TRUE(std::isnan(e.p_value[0]));
}

// A factor sampled on a log scale is coded on log10: y = log10(k) over k = 10 ... 1e5 is then a
// straight line, effect 4 (low -> high, exact to 1e-9) with no residual; coded on the raw value
// the same data are curved and the effect is not 4.
TEST(StudyEffects, LogScaleFactorsAreCodedOnTheirLogarithm) {
    Results r;
    r.factor_labels = {"k"};
    r.factor_categories = {{}};
    r.factor_log = {true};
    r.response_names = {"flow_energy_mJ"};
    for (int i = 0; i < 9; ++i) {
        ResultRow row;
        row.id = "p" + std::to_string(i);
        row.point = i;
        row.status = "complete";
        const double k = std::pow(10.0, 1 + 0.5 * i);
        row.factors = {k};
        row.responses = {std::log10(k)};
        r.rows.push_back(row);
    }
    const auto dir = rheo::test::temp_dir("log_coding");
    AnalyzeOptions opt;
    opt.model = "linear";
    const auto j = analyze_results(r, dir.string(), opt);
    EXPECT_NEAR(j["effects"][0]["effect"].get<double>(), 4.0, 1e-9);
    EXPECT_NEAR(j["surface"]["flow_energy_mJ"]["r2"].get<double>(), 1.0, 1e-12);
    r.factor_log = {false};
    const auto raw = analyze_results(r, dir.string(), opt);
    EXPECT_GT(std::abs(raw["effects"][0]["effect"].get<double>() - 4.0), 0.1);
    EXPECT_LT(raw["surface"]["flow_energy_mJ"]["r2"].get<double>(), 0.9);
    std::filesystem::remove_all(dir);
}

TEST(StudyPca, PerfectlyCorrelatedVariablesHaveOneComponent) {
    Eigen::MatrixXd d(5, 3);
    for (int i = 0; i < 5; ++i) {
        d(i, 0) = i;
        d(i, 1) = 2 * i + 1;  // +1 correlated
        d(i, 2) = -3 * i;     // -1 correlated
    }
    const Pca p = principal_components(d, {"x", "y", "z"});
    ASSERT_EQ(p.explained.size(), 3);
    EXPECT_NEAR(p.explained(0), 1.0, 1e-12);
    EXPECT_NEAR(p.eigenvalues(0), 3.0, 1e-12);  // the trace of a 3x3 correlation matrix
    const double s = 1 / std::sqrt(3.0);
    EXPECT_NEAR(std::abs(p.loadings(0, 0)), s, 1e-12);
    EXPECT_NEAR(p.loadings(0, 0) * p.loadings(1, 0), s * s, 1e-12);   // same sign
    EXPECT_NEAR(p.loadings(0, 0) * p.loadings(2, 0), -s * s, 1e-12);  // opposite sign
}

// A column equal but for round-off (7.33 g beds whose masses differ in the last bits) is
// dropped like an exactly constant one.
TEST(StudyPca, ColumnsConstantToRoundOffAreDropped) {
    Eigen::MatrixXd d(6, 3);
    for (int i = 0; i < 6; ++i) {
        d(i, 0) = i;
        d(i, 1) = std::sin(i);
        d(i, 2) = 7.33 * (1 + 1e-15 * (i % 3));
    }
    const Pca p = principal_components(d, {"x", "y", "mass"});
    EXPECT_EQ(p.variables, (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(p.explained.size(), 2);
}

TEST(StudyPca, KnownCorrelationMatrixEigenvalues) {
    // Two standardised variables with correlation rho: eigenvalues 1 + rho and 1 - rho,
    // eigenvectors (1, 1)/sqrt2 and (1, -1)/sqrt2. Data built with exact correlation 0.6.
    const int n = 4000;
    rheo::Rng rng(3);
    Eigen::MatrixXd d(n, 3);
    for (int i = 0; i < n; ++i) {
        d(i, 0) = rng.normal();
        d(i, 1) = rng.normal();
        d(i, 2) = 7.0;  // constant: dropped
    }
    // Orthonormalise the two columns (zero mean, unit SD, zero correlation), then mix.
    for (int j = 0; j < 2; ++j) d.col(j).array() -= d.col(j).mean();
    d.col(1) -= d.col(0) * (d.col(0).dot(d.col(1)) / d.col(0).squaredNorm());
    for (int j = 0; j < 2; ++j) d.col(j) /= std::sqrt(d.col(j).squaredNorm() / (n - 1));
    const double rho = 0.6;
    Eigen::MatrixXd mixed(n, 3);
    mixed.col(0) = d.col(0);
    mixed.col(1) = rho * d.col(0) + std::sqrt(1 - rho * rho) * d.col(1);
    mixed.col(2) = d.col(2);
    const Pca p = principal_components(mixed, {"a", "b", "c"});
    ASSERT_EQ(p.variables, (std::vector<std::string>{"a", "b"}));
    EXPECT_NEAR(p.eigenvalues(0), 1 + rho, 1e-10);
    EXPECT_NEAR(p.eigenvalues(1), 1 - rho, 1e-10);
    EXPECT_NEAR(p.explained(0), (1 + rho) / 2, 1e-10);
    EXPECT_NEAR(p.loadings(0, 0), std::sqrt(0.5), 1e-10);
    EXPECT_NEAR(p.loadings(1, 0), std::sqrt(0.5), 1e-10);
    EXPECT_NEAR(std::abs(p.loadings(0, 1)), std::sqrt(0.5), 1e-10);
    EXPECT_NEAR(p.loadings(0, 1) * p.loadings(1, 1), -0.5, 1e-10);
    // Scores have the component variances.
    const double v0 = p.scores.col(0).squaredNorm() / (n - 1);
    EXPECT_NEAR(v0, 1 + rho, 1e-9);
}

TEST(StudyStats, ReplicateMeanSdAndRsd) {
    const Summary s = summarize({2, 4, 4, 4, 5, 5, 7, 9, NAN});
    EXPECT_EQ(s.n, 8);
    EXPECT_DOUBLE_EQ(s.mean, 5.0);
    EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7), 1e-14);
    EXPECT_NEAR(s.rsd_pct, 100 * std::sqrt(32.0 / 7) / 5, 1e-12);
    EXPECT_EQ(summarize({3}).sd, 0.0);

    Results r;
    r.factor_labels = {"a", "b"};
    r.response_names = {"y"};
    // Two points x two replicates; point 1 has a failed replicate.
    r.rows = {{"p0_r0", 0, 0, 1, {0, 1}, {1.0}, 0, "complete"}, {"p0_r1", 0, 1, 2, {0, 1}, {3.0}, 0, "complete"},
              {"p1_r0", 1, 0, 1, {1, 1}, {5.0}, 0, "complete"}, {"p1_r1", 1, 1, 2, {1, 1}, {NAN}, 0, "failed"}};
    const auto ps = point_stats(r);
    ASSERT_EQ(ps.size(), 2u);
    EXPECT_EQ(ps[0].responses[0].n, 2);
    EXPECT_DOUBLE_EQ(ps[0].responses[0].mean, 2.0);
    EXPECT_NEAR(ps[0].responses[0].sd, std::sqrt(2.0), 1e-15);
    EXPECT_EQ(ps[1].responses[0].n, 1);
    // Level means: a = 0 -> 2 (two rows), a = 1 -> 5 (the complete row); b has one level.
    const auto lm = level_means(r);
    ASSERT_EQ(lm.size(), 2u);
    EXPECT_DOUBLE_EQ(lm[0].s.mean, 2.0);
    EXPECT_DOUBLE_EQ(lm[1].s.mean, 5.0);
}
