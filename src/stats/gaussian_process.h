// gaussian_process.h: Gaussian-process regression, the surrogate of `rheodem calibrate`
// (docs/calibration.md; Rasmussen & Williams 2006, ch. 2 and 5).
//
// Inputs x in [0,1]^d (the caller scales the parameters, log-scaled ones in log space); one
// scalar response y per point. Model: y_i = f(x_i) + e_i, f ~ GP(m, k), e_i ~ N(0, v_i + g):
//   m          a constant mean (profiled out: the generalised least-squares estimate
//              m = 1^T K^-1 y / 1^T K^-1 1 for the current kernel, or given when fixed);
//   k(a, b)    s2 * rho(r), r^2 = sum_j ((a_j - b_j) / l_j)^2 (one length scale per input):
//                squared exponential  rho = exp(-r^2 / 2),
//                Matern 5/2           rho = (1 + sqrt5 r + 5 r^2 / 3) exp(-sqrt5 r);
//   v_i        the known noise variance of point i (replicate variance / replicate count);
//   g          a homoscedastic nugget (fitted, or given).
// K = s2 R + diag(v) + g I is factorised by Cholesky; when that fails, jitter (1e-12, 1e-11, ...
// up to 1e-6 times the mean diagonal) is added to the diagonal and reported.
// Prediction at x*: mean m + k*^T K^-1 (y - m 1), variance of the latent f(x*):
// s2 - k*^T K^-1 k* (>= 0; the noise of a new measurement is not included).
// Fitting (fit_gaussian_process): the hyperparameters (log l_j, log s2, log g) maximise the log
// marginal likelihood log p(y | X) = -1/2 r^T K^-1 r - sum log L_ii - n/2 log 2 pi,
// r = y - m 1, within bounds, by NLopt's BOBYQA from several starts (the first at the centre of
// the bounds, the others drawn from a seeded generator: the same data and seed give the same
// bits).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Dense>

namespace rheo::stats {

enum class GpKernel { squared_exponential, matern52 };

struct GpHyper {
    double mean = 0.0;          // the constant mean m
    double signal_var = 1.0;    // s2
    Eigen::VectorXd length;     // l_j, one per input (> 0)
    double nugget = 0.0;        // g (>= 0)
};

struct GpFitOptions {
    GpKernel kernel = GpKernel::matern52;
    int starts = 8;                   // optimiser starts (>= 1)
    std::uint64_t seed = 1;           // of the starts after the first
    double length_min = 0.01, length_max = 10.0;   // bounds of l_j (inputs in [0,1])
    // s2 and g are bounded relative to the sample variance V of y (V = 1 when y is constant):
    double signal_min = 1e-4, signal_max = 1e2;    // s2 in [signal_min V, signal_max V]
    bool fit_nugget = true;                        // false: g = 0
    double nugget_min = 1e-10, nugget_max = 1.0;   // g in [nugget_min V, nugget_max V]
    int max_evaluations = 1000;       // per start
};

// Checks shared by the constructors (InputError naming `where`): X is n x d with n >= 1 and
// d >= 1, y and noise have n entries, every value finite, x in [0,1], noise >= 0, and two equal
// rows of X only where their noise, or the nugget, is > 0.
class GaussianProcess {
public:
    // Fixed hyperparameters (hyper.length has d entries). noise may be empty (all zero).
    GaussianProcess(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& noise,
                    GpKernel kernel, const GpHyper& hyper, const char* where = "gaussian process");

    struct Prediction {
        double mean;
        double variance;   // of the latent function, >= 0
    };
    Prediction predict(const Eigen::VectorXd& x) const;

    double log_marginal_likelihood() const { return log_ml_; }
    const GpHyper& hyper() const { return hyper_; }
    GpKernel kernel() const { return kernel_; }
    double jitter() const { return jitter_; }   // added to K's diagonal (0 when none was needed)
    int size() const { return static_cast<int>(x_.rows()); }
    int dimension() const { return static_cast<int>(x_.cols()); }
    double min_observed() const { return y_.minCoeff(); }

private:
    Eigen::MatrixXd x_;
    Eigen::VectorXd y_;
    GpKernel kernel_;
    GpHyper hyper_;
    Eigen::LLT<Eigen::MatrixXd> llt_;
    Eigen::VectorXd alpha_;   // K^-1 (y - m 1)
    double jitter_ = 0.0;
    double log_ml_ = 0.0;
};

// The kernel value s2 rho(r) between two points.
double gp_kernel(GpKernel kernel, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double signal_var,
                 const Eigen::VectorXd& length);

// Fit the hyperparameters by maximising the log marginal likelihood (the mean profiled out).
// Needs n >= 3 points; InputError for bad data or options.
GaussianProcess fit_gaussian_process(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                     const Eigen::VectorXd& noise, const GpFitOptions& options = {},
                                     const char* where = "gaussian process");

// Expected improvement below `best` (minimisation; Jones et al. 1998):
// EI = (best - mu) Phi(z) + s phi(z), z = (best - mu) / s; max(best - mu, 0) when s = 0.
double expected_improvement(double mean, double variance, double best);

enum class GpAcquisition { expected_improvement, max_variance };

// The row of `candidates` (points in [0,1]^d) that maximises the acquisition (EI below
// gp.min_observed() or, if given, below `best`; or the predictive variance). Ties go to the
// lowest row. InputError for an empty set or a wrong number of columns.
int propose_next(const GaussianProcess& gp, const Eigen::MatrixXd& candidates, GpAcquisition acquisition,
                 double best = std::numeric_limits<double>::quiet_NaN());

}  // namespace rheo::stats
