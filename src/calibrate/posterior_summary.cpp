// posterior_summary.cpp: see posterior_summary.h.
#include "calibrate/posterior_summary.h"

#include <algorithm>
#include <cmath>

namespace rheo::calibrate {

double quantile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    if (v.empty()) return std::nan("");
    const double at = p * static_cast<double>(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(at));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

PosteriorSummary summarise_posterior(const McmcResult& mcmc, const std::vector<Parameter>& parameters) {
    PosteriorSummary s;
    const Eigen::MatrixXd& x = mcmc.samples;
    const int d = static_cast<int>(x.cols());
    const Eigen::Index n = x.rows();
    s.samples = static_cast<int>(n);
    s.chains = mcmc.chains;
    s.rhat = mcmc.rhat;
    s.acceptance = mcmc.acceptance;
    Eigen::Index best = 0;
    for (Eigen::Index i = 1; i < n; ++i)
        if (mcmc.log_density(i) > mcmc.log_density(best)) best = i;
    s.map_u = x.row(best).transpose();
    s.mean_u = x.colwise().mean().transpose();
    s.median_u.resize(d);
    const Eigen::MatrixXd centred = x.rowwise() - s.mean_u.transpose();
    s.covariance_u = centred.transpose() * centred / static_cast<double>(std::max<Eigen::Index>(n - 1, 1));
    s.correlation.resize(d, d);
    for (int a = 0; a < d; ++a)
        for (int b = 0; b < d; ++b) {
            const double den = std::sqrt(s.covariance_u(a, a) * s.covariance_u(b, b));
            s.correlation(a, b) = a == b ? 1.0 : den > 0 ? s.covariance_u(a, b) / den : 0.0;
        }
    for (int j = 0; j < d; ++j) {
        std::vector<double> col(x.col(j).data(), x.col(j).data() + n);
        ParameterSummary p;
        p.u05 = quantile(col, 0.05);
        p.u50 = quantile(col, 0.50);
        p.u95 = quantile(col, 0.95);
        s.median_u(j) = p.u50;
        const Parameter& par = parameters[static_cast<std::size_t>(j)];
        p.q05 = from_unit(par, p.u05);
        p.q50 = from_unit(par, p.u50);
        p.q95 = from_unit(par, p.u95);
        double m = 0;
        for (double u : col) m += from_unit(par, u);
        p.mean = m / static_cast<double>(n);
        p.map = from_unit(par, s.map_u(j));
        p.width_ratio = (p.u95 - p.u05) / 0.9;
        s.parameters.push_back(p);
    }
    return s;
}

}  // namespace rheo::calibrate
