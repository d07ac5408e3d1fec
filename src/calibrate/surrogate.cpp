// surrogate.cpp: see surrogate.h.
#include "calibrate/surrogate.h"

#include <cmath>

namespace rheo::calibrate {

std::optional<ResponseSurrogate> ResponseSurrogate::fit(const Eigen::MatrixXd& u, const std::vector<PointRuns>& runs,
                                                        const std::string& response, std::uint64_t seed) {
    std::vector<int> rows;
    std::vector<double> means, vars;
    double pooled = 0;
    int pooled_dof = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const auto it = runs[i].find(response);
        if (it == runs[i].end()) continue;
        double sum = 0;
        int r = 0;
        for (double v : it->second)
            if (std::isfinite(v)) sum += v, ++r;
        if (r == 0) continue;
        const double m = sum / r;
        double ss = 0;
        for (double v : it->second)
            if (std::isfinite(v)) ss += (v - m) * (v - m);
        rows.push_back(static_cast<int>(i));
        means.push_back(m);
        vars.push_back(static_cast<double>(r));  // replicate count for now: v_i below
        if (r >= 2) pooled += ss, pooled_dof += r - 1;
    }
    const int n = static_cast<int>(rows.size());
    if (n < 3) return std::nullopt;
    double mean = 0;
    for (double m : means) mean += m;
    mean /= n;
    double var = 0;
    for (double m : means) var += (m - mean) * (m - mean);
    var /= (n - 1);
    if (!(var > 0)) return std::nullopt;
    // v_i = pooled variance / r_i: a per-point sample variance of 2 or 3 replicates is too noisy
    // (1 or 2 degrees of freedom) to weight points by.
    const double v_pool = pooled_dof > 0 ? pooled / pooled_dof : 0.0;
    for (double& v : vars) v = v_pool / v;
    ResponseSurrogate s;
    s.response_ = response;
    s.shift_ = mean;
    s.scale_ = std::sqrt(var);
    s.x_.resize(n, u.cols());
    s.y_.resize(n);
    s.noise_.resize(n);
    for (int k = 0; k < n; ++k) {
        s.x_.row(k) = u.row(rows[k]);
        s.y_(k) = (means[k] - mean) / s.scale_;
        s.noise_(k) = vars[k] / var;
    }
    stats::GpFitOptions opt;
    opt.seed = seed;
    s.gp_ = std::make_shared<stats::GaussianProcess>(
        stats::fit_gaussian_process(s.x_, s.y_, s.noise_, opt, "calibration surrogate"));
    s.replicate_var_ = pooled_dof > 0 ? pooled / pooled_dof : s.gp_->hyper().nugget * var;
    return s;
}

ResponseSurrogate::Prediction ResponseSurrogate::predict(const Eigen::VectorXd& u) const {
    const auto p = gp_->predict(u);
    return {shift_ + scale_ * p.mean, scale_ * scale_ * p.variance};
}

Eigen::VectorXd ResponseSurrogate::gradient(const Eigen::VectorXd& u) const {
    const double h = 1e-4;
    Eigen::VectorXd g(u.size());
    for (int j = 0; j < u.size(); ++j) {
        Eigen::VectorXd a = u, b = u;
        a(j) = std::max(0.0, u(j) - h);
        b(j) = std::min(1.0, u(j) + h);
        g(j) = (predict(b).mean - predict(a).mean) / (b(j) - a(j));
    }
    return g;
}

ResponseSurrogate ResponseSurrogate::believer(const Eigen::VectorXd& u) const {
    ResponseSurrogate s = *this;
    const int n = static_cast<int>(x_.rows());
    s.x_.conservativeResize(n + 1, Eigen::NoChange);
    s.x_.row(n) = u.transpose();
    s.y_.conservativeResize(n + 1);
    s.y_(n) = gp_->predict(u).mean;
    s.noise_.conservativeResize(n + 1);
    s.noise_(n) = 0.0;
    s.gp_ = std::make_shared<stats::GaussianProcess>(s.x_, s.y_, s.noise_, gp_->kernel(), gp_->hyper(),
                                                     "calibration surrogate");
    return s;
}

}  // namespace rheo::calibrate
