// likelihood.h: the calibration's posterior on the surrogates (docs/calibration.md "Method").
//
// Prior: uniform on the mapped box [0,1]^d. Likelihood: independent Gaussian targets,
//   log L(u) = sum_k -1/2 [ (y*_k - mu_k(u))^2 / V_k(u) + log V_k(u) ],
//   V_k(u) = sd_k^2 + v_rep,k + s_k^2(u),
// with y*_k, sd_k the measured value and SD, mu_k, s_k^2 the surrogate's mean and variance and
// v_rep,k its replicate variance (a single bed's seed-to-seed scatter, which the sample that was
// measured has as well). The surrogate's variance makes the likelihood broader where the
// surrogate is uncertain, so too few simulations widen the intervals instead of faking
// precision. log_posterior = log L inside the box, -infinity outside.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "calibrate/calibration_file.h"
#include "calibrate/surrogate.h"

namespace rheo::calibrate {

class Likelihood {
public:
    // One surrogate per target, in the same order; `replicate_variance` false leaves v_rep,k out
    // of V_k and of the acquisition's weights (targets that are means over as many beds as their
    // sd accounts for).
    Likelihood(std::vector<ResponseSurrogate> surrogates, std::vector<Target> targets,
               bool replicate_variance = true);

    double log_posterior(const Eigen::VectorXd& u) const;
    // The acquisition's weight: sum_k s_k^2(u) / (sd_k^2 + v_rep,k), the surrogates' variance in
    // units of the measurement's.
    double emulator_variance(const Eigen::VectorXd& u) const;

    const std::vector<ResponseSurrogate>& surrogates() const { return surrogates_; }
    const std::vector<Target>& targets() const { return targets_; }
    // The same likelihood on the believer surrogates (one more point at u each).
    Likelihood believer(const Eigen::VectorXd& u) const;

private:
    std::vector<ResponseSurrogate> surrogates_;
    std::vector<Target> targets_;
    bool replicate_variance_ = true;
    double v_rep(std::size_t k) const { return replicate_variance_ ? surrogates_[k].replicate_variance() : 0.0; }
};

}  // namespace rheo::calibrate
