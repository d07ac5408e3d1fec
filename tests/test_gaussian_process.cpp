// test_gaussian_process.cpp: the Gaussian-process surrogate (src/stats/gaussian_process.h)
// against closed forms (interpolation, the prior far from data, the 2-point posterior and
// marginal likelihood by hand), the recovery of a known length scale, a smooth function from
// 30 points, determinism, the acquisition helper and the input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/error.h"
#include "stats/design.h"
#include "stats/gaussian_process.h"

using namespace rheo::stats;

namespace {

Eigen::MatrixXd lhs_points(int n, int d, std::uint64_t seed) {
    const auto m = latin_hypercube(n, d, seed);
    Eigen::MatrixXd x(n, d);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < d; ++j) x(i, j) = m[i][j];
    return x;
}

GpHyper hyper1(double mean, double s2, double l, double g) {
    GpHyper h;
    h.mean = mean;
    h.signal_var = s2;
    h.length = Eigen::VectorXd::Constant(1, l);
    h.nugget = g;
    return h;
}

// Branin on [-5,10] x [0,15] from u in [0,1]^2.
double branin(double u, double v) {
    const double x1 = -5.0 + 15.0 * u, x2 = 15.0 * v;
    const double pi = std::numbers::pi;
    const double b = 5.1 / (4.0 * pi * pi), c = 5.0 / pi, t = 1.0 / (8.0 * pi);
    const double q = x2 - b * x1 * x1 + c * x1 - 6.0;
    return q * q + 10.0 * (1.0 - t) * std::cos(x1) + 10.0;
}

// Uniform / normal draws for the sampled GP (splitmix64 + Box-Muller: the same on every platform).
struct Draws {
    std::uint64_t s;
    double unit() {
        s += 0x9e3779b97f4a7c15ULL;
        std::uint64_t z = s;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        z ^= z >> 31;
        return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;
    }
    double normal() { return std::sqrt(-2.0 * std::log(unit())) * std::cos(2.0 * std::numbers::pi * unit()); }
};

}  // namespace

TEST(GaussianProcess, InterpolatesNoiseFreeData) {
    const Eigen::MatrixXd x = lhs_points(12, 2, 7);
    Eigen::VectorXd y(12);
    for (int i = 0; i < 12; ++i) y(i) = std::sin(3.0 * x(i, 0)) + x(i, 1) * x(i, 1);
    for (GpKernel k : {GpKernel::squared_exponential, GpKernel::matern52}) {
        GpHyper h;
        h.mean = 0.5;
        h.signal_var = 1.0;
        h.length = Eigen::Vector2d(0.4, 0.6);
        h.nugget = 0.0;
        const GaussianProcess gp(x, y, Eigen::VectorXd(), k, h);
        for (int i = 0; i < 12; ++i) {
            const auto p = gp.predict(x.row(i).transpose());
            EXPECT_NEAR(p.mean, y(i), 1e-7);
            EXPECT_LT(p.variance, 1e-7);
        }
    }
}

TEST(GaussianProcess, PriorFarFromData) {
    Eigen::MatrixXd x(3, 1);
    x << 0.0, 0.05, 0.1;
    const Eigen::Vector3d y(1.0, 2.0, 1.5);
    const GaussianProcess gp(x, y, Eigen::VectorXd(), GpKernel::matern52, hyper1(0.7, 2.5, 0.02, 0.0));
    const auto p = gp.predict(Eigen::VectorXd::Constant(1, 1.0));   // 45 length scales away
    EXPECT_NEAR(p.variance, 2.5, 1e-12);
    EXPECT_NEAR(p.mean, 0.7, 1e-12);
}

// Two points, squared exponential, fixed hyperparameters: K is 2x2, inverted by hand.
TEST(GaussianProcess, TwoPointPosteriorAndLikelihoodByHand) {
    const double x1 = 0.2, x2 = 0.5, y1 = 1.3, y2 = -0.4, v1 = 0.01, v2 = 0.04;
    const double m = 0.1, s2 = 1.7, l = 0.25, g = 0.002, xs = 0.4;
    Eigen::MatrixXd x(2, 1);
    x << x1, x2;
    const GaussianProcess gp(x, Eigen::Vector2d(y1, y2), Eigen::Vector2d(v1, v2), GpKernel::squared_exponential,
                             hyper1(m, s2, l, g));
    auto k = [&](double a, double b) { return s2 * std::exp(-0.5 * (a - b) * (a - b) / (l * l)); };
    const double a = s2 + v1 + g, d = s2 + v2 + g, b = k(x1, x2);
    const double det = a * d - b * b;
    const double i11 = d / det, i22 = a / det, i12 = -b / det;
    const double r1 = y1 - m, r2 = y2 - m;
    const double k1 = k(xs, x1), k2 = k(xs, x2);
    const double mean = m + k1 * (i11 * r1 + i12 * r2) + k2 * (i12 * r1 + i22 * r2);
    const double var = s2 - (k1 * k1 * i11 + 2.0 * k1 * k2 * i12 + k2 * k2 * i22);
    const auto p = gp.predict(Eigen::VectorXd::Constant(1, xs));
    EXPECT_NEAR(p.mean, mean, 1e-13);
    EXPECT_NEAR(p.variance, var, 1e-13);
    const double quad = r1 * r1 * i11 + 2.0 * r1 * r2 * i12 + r2 * r2 * i22;
    const double lml = -0.5 * quad - 0.5 * std::log(det) - std::log(2.0 * std::numbers::pi);
    EXPECT_NEAR(gp.log_marginal_likelihood(), lml, 1e-13);
    EXPECT_EQ(gp.jitter(), 0.0);
}

TEST(GaussianProcess, KernelValues) {
    const Eigen::Vector2d a(0.1, 0.2), b(0.4, 0.6), l(0.5, 2.0);
    const double r = std::sqrt(0.36 + 0.04);
    EXPECT_NEAR(gp_kernel(GpKernel::squared_exponential, a, b, 3.0, l), 3.0 * std::exp(-0.2), 1e-15);
    EXPECT_NEAR(gp_kernel(GpKernel::matern52, a, b, 3.0, l),
                3.0 * (1.0 + std::sqrt(5.0) * r + 5.0 * r * r / 3.0) * std::exp(-std::sqrt(5.0) * r), 1e-15);
}

// A sample drawn from a 1-D squared-exponential GP with l = 0.15 at 50 points (nugget 1e-4):
// the fitted length scale lies within 25 % of 0.15 for each of 5 seeds.
TEST(GaussianProcess, RecoversTheLengthScaleOfASample) {
    const int n = 50;
    const double l_true = 0.15, s2 = 1.0, g = 1e-4;
    Eigen::MatrixXd x(n, 1);
    for (int i = 0; i < n; ++i) x(i, 0) = (i + 0.5) / n;
    Eigen::MatrixXd k(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            k(i, j) = gp_kernel(GpKernel::squared_exponential, x.row(i).transpose(), x.row(j).transpose(), s2,
                                Eigen::VectorXd::Constant(1, l_true)) + (i == j ? g : 0.0);
    const Eigen::MatrixXd lower = k.llt().matrixL();
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        Draws dr{seed * 1000};
        Eigen::VectorXd z(n);
        for (int i = 0; i < n; ++i) z(i) = dr.normal();
        const Eigen::VectorXd y = lower * z;
        GpFitOptions o;
        o.kernel = GpKernel::squared_exponential;
        o.starts = 4;
        const GaussianProcess gp = fit_gaussian_process(x, y, Eigen::VectorXd(), o);
        const double l = gp.hyper().length(0);
        RecordProperty("length_seed_" + std::to_string(seed), std::to_string(l));
        EXPECT_NEAR(l / l_true, 1.0, 0.25) << "seed " << seed << ": fitted l = " << l;
    }
}

// Branin (range about 0.4 .. 308) from 30 Latin-hypercube points: the RMS error over a 21 x 21
// grid is below 3 % of the function's range.
TEST(GaussianProcess, PredictsBraninFromThirtyPoints) {
    const Eigen::MatrixXd x = lhs_points(30, 2, 11);
    Eigen::VectorXd y(30);
    for (int i = 0; i < 30; ++i) y(i) = branin(x(i, 0), x(i, 1));
    const GaussianProcess gp = fit_gaussian_process(x, y, Eigen::VectorXd());
    double sse = 0.0, lo = 1e300, hi = -1e300;
    int count = 0;
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j) {
            const double u = i / 20.0, v = j / 20.0, f = branin(u, v);
            const double e = gp.predict(Eigen::Vector2d(u, v)).mean - f;
            sse += e * e;
            lo = std::min(lo, f);
            hi = std::max(hi, f);
            ++count;
        }
    const double rel = std::sqrt(sse / count) / (hi - lo);
    RecordProperty("branin_relative_rms", std::to_string(rel));
    EXPECT_LT(rel, 0.03);
}

TEST(GaussianProcess, NoisyReplicatesAndFittedNugget) {
    // sin on 20 points, each point's value carrying a known noise variance 1e-3 (and two duplicates).
    Eigen::MatrixXd x(22, 1);
    Eigen::VectorXd y(22), v = Eigen::VectorXd::Constant(22, 1e-3);
    Draws dr{42};
    for (int i = 0; i < 20; ++i) x(i, 0) = i / 19.0;
    x(20, 0) = x(5, 0);
    x(21, 0) = x(12, 0);
    for (int i = 0; i < 22; ++i) y(i) = std::sin(6.0 * x(i, 0)) + std::sqrt(1e-3) * dr.normal();
    const GaussianProcess gp = fit_gaussian_process(x, y, v);
    double worst = 0.0;
    for (int i = 0; i <= 50; ++i) {
        const double u = i / 50.0;
        worst = std::max(worst, std::abs(gp.predict(Eigen::VectorXd::Constant(1, u)).mean - std::sin(6.0 * u)));
    }
    EXPECT_LT(worst, 0.1);
    // the posterior at a data point is tighter than its measurement noise
    EXPECT_LT(gp.predict(x.row(5).transpose()).variance, 1e-3);
}

TEST(GaussianProcess, FitIsDeterministic) {
    const Eigen::MatrixXd x = lhs_points(15, 3, 3);
    Eigen::VectorXd y(15);
    for (int i = 0; i < 15; ++i) y(i) = x(i, 0) + std::exp(x(i, 1)) * x(i, 2);
    const GaussianProcess a = fit_gaussian_process(x, y, Eigen::VectorXd());
    const GaussianProcess b = fit_gaussian_process(x, y, Eigen::VectorXd());
    EXPECT_EQ(a.hyper().mean, b.hyper().mean);
    EXPECT_EQ(a.hyper().signal_var, b.hyper().signal_var);
    EXPECT_EQ(a.hyper().nugget, b.hyper().nugget);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(a.hyper().length(j), b.hyper().length(j));
    const Eigen::Vector3d q(0.3, 0.6, 0.9);
    EXPECT_EQ(a.predict(q).mean, b.predict(q).mean);
    EXPECT_EQ(a.predict(q).variance, b.predict(q).variance);
}

TEST(GaussianProcess, ExpectedImprovementAndProposal) {
    EXPECT_NEAR(expected_improvement(0.0, 1.0, 0.0), 1.0 / std::sqrt(2.0 * std::numbers::pi), 1e-15);
    EXPECT_EQ(expected_improvement(2.0, 0.0, 1.0), 0.0);
    EXPECT_EQ(expected_improvement(0.5, 0.0, 1.0), 0.5);
    // z = 1: EI = s (z Phi(z) + phi(z))
    const double phi1 = std::exp(-0.5) / std::sqrt(2.0 * std::numbers::pi), cdf1 = 0.5 * std::erfc(-1.0 / std::sqrt(2.0));
    EXPECT_NEAR(expected_improvement(1.0, 4.0, 3.0), 2.0 * (cdf1 + phi1), 1e-14);

    Eigen::MatrixXd x(3, 1);
    x << 0.1, 0.5, 0.9;
    const GaussianProcess gp(x, Eigen::Vector3d(1.0, -1.0, 1.0), Eigen::VectorXd(), GpKernel::matern52,
                             hyper1(0.0, 1.0, 0.2, 0.0));
    Eigen::MatrixXd cand(4, 1);
    cand << 0.1, 0.45, 0.7, 0.95;
    EXPECT_EQ(propose_next(gp, cand, GpAcquisition::expected_improvement), 1);   // beside the minimum
    EXPECT_EQ(propose_next(gp, cand, GpAcquisition::max_variance), 2);          // farthest from data
    EXPECT_THROW(propose_next(gp, Eigen::MatrixXd(0, 1), GpAcquisition::max_variance), rheo::InputError);
    EXPECT_THROW(propose_next(gp, Eigen::MatrixXd::Zero(2, 2), GpAcquisition::max_variance), rheo::InputError);
}

TEST(GaussianProcess, ClearErrors) {
    Eigen::MatrixXd x(2, 1);
    x << 0.2, 0.4;
    const Eigen::Vector2d y(1.0, 2.0);
    const GpHyper h = hyper1(0.0, 1.0, 0.3, 0.0);
    EXPECT_THROW(fit_gaussian_process(x, y, Eigen::VectorXd()), rheo::InputError);   // 2 < 3 points
    Eigen::MatrixXd xn = x;
    xn(1, 0) = std::nan("");
    EXPECT_THROW(GaussianProcess(xn, y, Eigen::VectorXd(), GpKernel::matern52, h), rheo::InputError);
    EXPECT_THROW(GaussianProcess(x, Eigen::Vector2d(1.0, std::nan("")), Eigen::VectorXd(), GpKernel::matern52, h),
                 rheo::InputError);
    Eigen::MatrixXd xo = x;
    xo(0, 0) = 1.5;
    EXPECT_THROW(GaussianProcess(xo, y, Eigen::VectorXd(), GpKernel::matern52, h), rheo::InputError);
    EXPECT_THROW(GaussianProcess(x, Eigen::Vector3d(1, 2, 3), Eigen::VectorXd(), GpKernel::matern52, h),
                 rheo::InputError);
    EXPECT_THROW(GaussianProcess(x, y, Eigen::Vector2d(0.1, -0.1), GpKernel::matern52, h), rheo::InputError);
    EXPECT_THROW(GaussianProcess(x, y, Eigen::VectorXd(), GpKernel::matern52, hyper1(0.0, 1.0, 0.0, 0.0)),
                 rheo::InputError);
    // duplicate inputs: an error without noise, fine with a noise variance or a nugget
    Eigen::MatrixXd xd(3, 1);
    xd << 0.3, 0.3, 0.8;
    const Eigen::Vector3d yd(1.0, 1.2, 0.0);
    try {
        GaussianProcess(xd, yd, Eigen::VectorXd(), GpKernel::matern52, h);
        FAIL() << "duplicate inputs without noise accepted";
    } catch (const rheo::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("points 1 and 2 have the same inputs"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(GaussianProcess(xd, yd, Eigen::Vector3d(0.01, 0.01, 0.0), GpKernel::matern52, h));
    EXPECT_NO_THROW(GaussianProcess(xd, yd, Eigen::VectorXd(), GpKernel::matern52, hyper1(0.0, 1.0, 0.3, 1e-3)));
    GpFitOptions o;
    o.fit_nugget = false;
    EXPECT_THROW(fit_gaussian_process(xd, yd, Eigen::VectorXd(), o), rheo::InputError);
}
