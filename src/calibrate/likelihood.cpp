// likelihood.cpp: see likelihood.h.
#include "calibrate/likelihood.h"

#include <cmath>
#include <limits>

namespace rheo::calibrate {

Likelihood::Likelihood(std::vector<ResponseSurrogate> surrogates, std::vector<Target> targets,
                       bool replicate_variance)
    : surrogates_(std::move(surrogates)), targets_(std::move(targets)), replicate_variance_(replicate_variance) {}

double Likelihood::log_posterior(const Eigen::VectorXd& u) const {
    for (int j = 0; j < u.size(); ++j)
        if (!(u(j) >= 0.0 && u(j) <= 1.0)) return -std::numeric_limits<double>::infinity();
    double l = 0;
    for (std::size_t k = 0; k < targets_.size(); ++k) {
        const auto p = surrogates_[k].predict(u);
        const double v = targets_[k].sd * targets_[k].sd + v_rep(k) + p.variance;
        const double r = targets_[k].value - p.mean;
        l -= 0.5 * (r * r / v + std::log(v));
    }
    return l;
}

double Likelihood::emulator_variance(const Eigen::VectorXd& u) const {
    double w = 0;
    for (std::size_t k = 0; k < targets_.size(); ++k)
        w += surrogates_[k].predict(u).variance /
             (targets_[k].sd * targets_[k].sd + v_rep(k));
    return w;
}

Likelihood Likelihood::believer(const Eigen::VectorXd& u) const {
    std::vector<ResponseSurrogate> s;
    for (const auto& x : surrogates_) s.push_back(x.believer(u));
    return Likelihood(std::move(s), targets_, replicate_variance_);
}

}  // namespace rheo::calibrate
