// gaussian_process.cpp: GP regression, its marginal likelihood fit and the acquisition helper.
#include "stats/gaussian_process.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <nlopt.h>

#include "core/error.h"

namespace rheo::stats {
namespace {

constexpr double kSqrt5 = 2.23606797749978969641;

double kernel_of_r2(GpKernel kernel, double r2, double signal_var) {
    if (kernel == GpKernel::squared_exponential) return signal_var * std::exp(-0.5 * r2);
    const double r = std::sqrt(r2);
    return signal_var * (1.0 + kSqrt5 * r + 5.0 * r2 / 3.0) * std::exp(-kSqrt5 * r);
}

double scaled_r2(const Eigen::MatrixXd& x, int i, const Eigen::VectorXd& b, const Eigen::VectorXd& length) {
    double r2 = 0.0;
    for (int j = 0; j < x.cols(); ++j) {
        const double u = (x(i, j) - b(j)) / length(j);
        r2 += u * u;
    }
    return r2;
}

// K = s2 R + diag(noise) + g I, factorised; jitter added only when the plain factorisation fails.
// Returns false when even the largest jitter does not make K positive definite.
bool factorise(const Eigen::MatrixXd& x, const Eigen::VectorXd& noise, GpKernel kernel, double signal_var,
               const Eigen::VectorXd& length, double nugget, Eigen::LLT<Eigen::MatrixXd>& llt, double& jitter) {
    const Eigen::Index n = x.rows();
    Eigen::MatrixXd k(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::VectorXd xi = x.row(i).transpose();
        for (Eigen::Index j = 0; j < i; ++j) {
            const double v = kernel_of_r2(kernel, scaled_r2(x, static_cast<int>(j), xi, length), signal_var);
            k(i, j) = v;
            k(j, i) = v;
        }
        k(i, i) = signal_var + noise(i) + nugget;
    }
    jitter = 0.0;
    llt.compute(k);
    if (llt.info() == Eigen::Success) return true;
    const double mean_diag = k.diagonal().mean();
    for (double f = 1e-12; f <= 1.01e-6; f *= 10.0) {
        jitter = f * mean_diag;
        Eigen::MatrixXd kj = k;
        kj.diagonal().array() += jitter;
        llt.compute(kj);
        if (llt.info() == Eigen::Success) return true;
    }
    return false;
}

double log_ml_of(const Eigen::LLT<Eigen::MatrixXd>& llt, const Eigen::VectorXd& resid, const Eigen::VectorXd& alpha) {
    const Eigen::Index n = resid.size();
    double log_det_half = 0.0;
    const Eigen::MatrixXd& l = llt.matrixLLT();
    for (Eigen::Index i = 0; i < n; ++i) log_det_half += std::log(l(i, i));
    return -0.5 * resid.dot(alpha) - log_det_half - 0.5 * static_cast<double>(n) * std::log(2.0 * std::numbers::pi);
}

void check_data(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& noise, bool nugget_positive,
                const char* where) {
    if (x.rows() < 1 || x.cols() < 1)
        throw InputError(fmt::format("{}: no training points ({} x {} inputs)", where, x.rows(), x.cols()));
    if (y.size() != x.rows())
        throw InputError(fmt::format("{}: {} responses for {} points (one each)", where, y.size(), x.rows()));
    if (noise.size() != x.rows())
        throw InputError(fmt::format("{}: {} noise variances for {} points (one each, or none)", where, noise.size(),
                                     x.rows()));
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
        for (Eigen::Index j = 0; j < x.cols(); ++j) {
            const double v = x(i, j);
            if (!std::isfinite(v) || v < -1e-12 || v > 1.0 + 1e-12)
                throw InputError(fmt::format("{}: point {} input {} = {}: inputs must be finite and scaled to [0, 1]",
                                             where, i + 1, j + 1, v));
        }
        if (!std::isfinite(y(i)))
            throw InputError(fmt::format("{}: point {} response = {}: must be finite", where, i + 1, y(i)));
        if (!std::isfinite(noise(i)) || noise(i) < 0.0)
            throw InputError(fmt::format("{}: point {} noise variance = {}: must be finite and >= 0", where, i + 1,
                                         noise(i)));
    }
    if (nugget_positive) return;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
        for (Eigen::Index j = 0; j < i; ++j)
            if (x.row(i) == x.row(j) && (noise(i) == 0.0 || noise(j) == 0.0))
                throw InputError(fmt::format("{}: points {} and {} have the same inputs and no noise: give both a "
                                             "noise variance > 0 (replicate variance / count), fit a nugget, or "
                                             "merge them", where, j + 1, i + 1));
}

// Uniform in [0, 1) from 53 bits: the same on every platform (unlike std::uniform_real_distribution).
double unit_draw(std::uint64_t& state) {
    state += 0x9e3779b97f4a7c15ULL;   // splitmix64
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
}

struct FitProblem {
    const Eigen::MatrixXd* x;
    const Eigen::VectorXd* y;
    const Eigen::VectorXd* noise;
    GpKernel kernel;
    bool fit_nugget;
    int evaluations = 0;
};

// Parameters p = (log l_1..l_d, log s2[, log g]); returns the profiled log marginal likelihood
// (and the mean it used), or -1e300 where K cannot be factorised.
double profiled_log_ml(const FitProblem& pr, const double* p, double* mean_out) {
    const int d = static_cast<int>(pr.x->cols());
    Eigen::VectorXd length(d);
    for (int j = 0; j < d; ++j) length(j) = std::exp(p[j]);
    const double s2 = std::exp(p[d]);
    const double g = pr.fit_nugget ? std::exp(p[d + 1]) : 0.0;
    Eigen::LLT<Eigen::MatrixXd> llt;
    double jitter = 0.0;
    if (!factorise(*pr.x, *pr.noise, pr.kernel, s2, length, g, llt, jitter)) return -1e300;
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(pr.y->size());
    const Eigen::VectorXd kinv_one = llt.solve(ones);
    const Eigen::VectorXd kinv_y = llt.solve(*pr.y);
    const double mean = kinv_y.sum() / kinv_one.sum();
    const Eigen::VectorXd resid = pr.y->array() - mean;
    const Eigen::VectorXd alpha = kinv_y - mean * kinv_one;
    const double value = log_ml_of(llt, resid, alpha);
    if (mean_out) *mean_out = mean;
    return std::isfinite(value) ? value : -1e300;
}

double nlopt_objective(unsigned n, const double* p, double* grad, void* data) {
    (void)n;
    (void)grad;   // BOBYQA is derivative-free
    auto* pr = static_cast<FitProblem*>(data);
    ++pr->evaluations;
    return profiled_log_ml(*pr, p, nullptr);
}

}  // namespace

double gp_kernel(GpKernel kernel, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double signal_var,
                 const Eigen::VectorXd& length) {
    double r2 = 0.0;
    for (Eigen::Index j = 0; j < a.size(); ++j) {
        const double u = (a(j) - b(j)) / length(j);
        r2 += u * u;
    }
    return kernel_of_r2(kernel, r2, signal_var);
}

GaussianProcess::GaussianProcess(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& noise,
                                 GpKernel kernel, const GpHyper& hyper, const char* where)
    : x_(x), y_(y), kernel_(kernel), hyper_(hyper) {
    const Eigen::VectorXd v = noise.size() == 0 ? Eigen::VectorXd::Zero(x.rows()) : noise;
    if (!std::isfinite(hyper.nugget) || hyper.nugget < 0.0)
        throw InputError(fmt::format("{}: nugget = {}: must be finite and >= 0", where, hyper.nugget));
    check_data(x, y, v, hyper.nugget > 0.0, where);
    if (hyper.length.size() != x.cols())
        throw InputError(fmt::format("{}: {} length scales for {} inputs (one each)", where, hyper.length.size(),
                                     x.cols()));
    for (Eigen::Index j = 0; j < hyper.length.size(); ++j)
        if (!std::isfinite(hyper.length(j)) || hyper.length(j) <= 0.0)
            throw InputError(fmt::format("{}: length scale {} = {}: must be finite and > 0", where, j + 1,
                                         hyper.length(j)));
    if (!std::isfinite(hyper.signal_var) || hyper.signal_var <= 0.0)
        throw InputError(fmt::format("{}: signal variance = {}: must be finite and > 0", where, hyper.signal_var));
    if (!std::isfinite(hyper.mean))
        throw InputError(fmt::format("{}: mean = {}: must be finite", where, hyper.mean));
    if (!factorise(x_, v, kernel_, hyper_.signal_var, hyper_.length, hyper_.nugget, llt_, jitter_))
        throw InputError(fmt::format("{}: the covariance matrix is not positive definite even with a jitter of "
                                     "1e-6 of its diagonal (near-duplicate points without noise?)", where));
    const Eigen::VectorXd resid = y_.array() - hyper_.mean;
    alpha_ = llt_.solve(resid);
    log_ml_ = log_ml_of(llt_, resid, alpha_);
}

GaussianProcess::Prediction GaussianProcess::predict(const Eigen::VectorXd& x) const {
    const Eigen::Index n = x_.rows();
    Eigen::VectorXd ks(n);
    for (Eigen::Index i = 0; i < n; ++i)
        ks(i) = kernel_of_r2(kernel_, scaled_r2(x_, static_cast<int>(i), x, hyper_.length), hyper_.signal_var);
    const double mean = hyper_.mean + ks.dot(alpha_);
    const Eigen::VectorXd w = llt_.matrixL().solve(ks);
    const double var = hyper_.signal_var - w.squaredNorm();
    return {mean, std::max(var, 0.0)};
}

GaussianProcess fit_gaussian_process(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& noise,
                                     const GpFitOptions& o, const char* where) {
    const Eigen::VectorXd v = noise.size() == 0 ? Eigen::VectorXd::Zero(x.rows()) : noise;
    check_data(x, y, v, o.fit_nugget, where);
    if (x.rows() < 3)
        throw InputError(fmt::format("{}: {} training points: fitting the hyperparameters needs at least 3", where,
                                     x.rows()));
    if (o.starts < 1 || o.max_evaluations < 10)
        throw InputError(fmt::format("{}: starts = {}, max_evaluations = {}: need >= 1 and >= 10", where, o.starts,
                                     o.max_evaluations));
    if (!(o.length_min > 0.0 && o.length_min < o.length_max && o.signal_min > 0.0 && o.signal_min < o.signal_max &&
          o.nugget_min > 0.0 && o.nugget_min < o.nugget_max))
        throw InputError(fmt::format("{}: hyperparameter bounds must satisfy 0 < min < max (length [{}, {}], signal "
                                     "[{}, {}], nugget [{}, {}])", where, o.length_min, o.length_max, o.signal_min,
                                     o.signal_max, o.nugget_min, o.nugget_max));
    const int d = static_cast<int>(x.cols());
    const int np = d + 1 + (o.fit_nugget ? 1 : 0);
    const double ymean = y.mean();
    double var_y = (y.array() - ymean).square().sum() / std::max<Eigen::Index>(y.size() - 1, 1);
    if (!(var_y > 0.0)) var_y = 1.0;

    std::vector<double> lo(np), hi(np);
    for (int j = 0; j < d; ++j) {
        lo[j] = std::log(o.length_min);
        hi[j] = std::log(o.length_max);
    }
    lo[d] = std::log(o.signal_min * var_y);
    hi[d] = std::log(o.signal_max * var_y);
    if (o.fit_nugget) {
        lo[d + 1] = std::log(o.nugget_min * var_y);
        hi[d + 1] = std::log(o.nugget_max * var_y);
    }

    FitProblem pr{&x, &y, &v, o.kernel, o.fit_nugget};
    std::uint64_t state = o.seed;
    std::vector<double> best_p;
    double best_value = -std::numeric_limits<double>::infinity();
    for (int s = 0; s < o.starts; ++s) {
        std::vector<double> p(np);
        if (s == 0) {
            // length 0.3 (clamped into the bounds), s2 = V, g = 1e-4 V (clamped).
            for (int j = 0; j < d; ++j) p[j] = std::clamp(std::log(0.3), lo[j], hi[j]);
            p[d] = std::clamp(std::log(var_y), lo[d], hi[d]);
            if (o.fit_nugget) p[d + 1] = std::clamp(std::log(1e-4 * var_y), lo[d + 1], hi[d + 1]);
        } else {
            for (int k = 0; k < np; ++k) p[k] = lo[k] + unit_draw(state) * (hi[k] - lo[k]);
        }
        nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, static_cast<unsigned>(np));
        nlopt_set_lower_bounds(opt, lo.data());
        nlopt_set_upper_bounds(opt, hi.data());
        nlopt_set_max_objective(opt, nlopt_objective, &pr);
        nlopt_set_xtol_abs1(opt, 1e-6);
        nlopt_set_ftol_abs(opt, 1e-10);
        nlopt_set_maxeval(opt, o.max_evaluations);
        std::vector<double> step(np);
        for (int k = 0; k < np; ++k) step[k] = 0.25 * (hi[k] - lo[k]);
        nlopt_set_initial_step(opt, step.data());
        double value = -std::numeric_limits<double>::infinity();
        const nlopt_result rc = nlopt_optimize(opt, p.data(), &value);
        nlopt_destroy(opt);
        if (rc < 0) value = profiled_log_ml(pr, p.data(), nullptr);   // keep what it reached
        if (value > best_value) {
            best_value = value;
            best_p = p;
        }
    }
    if (best_p.empty() || !(best_value > -1e299))
        throw InputError(fmt::format("{}: no hyperparameters in the bounds give a positive definite covariance", where));
    GpHyper h;
    h.length.resize(d);
    for (int j = 0; j < d; ++j) h.length(j) = std::exp(best_p[j]);
    h.signal_var = std::exp(best_p[d]);
    h.nugget = o.fit_nugget ? std::exp(best_p[d + 1]) : 0.0;
    profiled_log_ml(pr, best_p.data(), &h.mean);
    return GaussianProcess(x, y, v, o.kernel, h, where);
}

double expected_improvement(double mean, double variance, double best) {
    const double s = std::sqrt(std::max(variance, 0.0));
    const double gain = best - mean;
    if (!(s > 0.0)) return std::max(gain, 0.0);
    const double z = gain / s;
    const double cdf = 0.5 * std::erfc(-z / std::numbers::sqrt2);
    const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
    return gain * cdf + s * pdf;
}

int propose_next(const GaussianProcess& gp, const Eigen::MatrixXd& candidates, GpAcquisition acquisition, double best) {
    if (candidates.rows() < 1)
        throw InputError("gaussian process: no candidate points to propose from");
    if (candidates.cols() != gp.dimension())
        throw InputError(fmt::format("gaussian process: candidates have {} inputs, the surrogate {}", candidates.cols(),
                                     gp.dimension()));
    const double target = std::isnan(best) ? gp.min_observed() : best;
    int arg = 0;
    double top = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < candidates.rows(); ++i) {
        const auto p = gp.predict(candidates.row(i).transpose());
        const double a = acquisition == GpAcquisition::expected_improvement
                             ? expected_improvement(p.mean, p.variance, target)
                             : p.variance;
        if (a > top) {
            top = a;
            arg = static_cast<int>(i);
        }
    }
    return arg;
}

}  // namespace rheo::stats
