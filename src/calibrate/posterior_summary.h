// posterior_summary.h: credible intervals, MAP, median and correlations of the posterior samples.
// Quantiles are of each parameter's samples (linear interpolation between order statistics at
// (n - 1) p); the correlation and covariance are of the mapped coordinates u (log of a log-scale
// parameter), the space the prior is uniform in.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "calibrate/calibration_file.h"
#include "calibrate/mcmc.h"

namespace rheo::calibrate {

struct ParameterSummary {
    double q05 = 0, q50 = 0, q95 = 0, mean = 0, map = 0;   // parameter units
    double u05 = 0, u50 = 0, u95 = 0;                      // mapped
    double width_ratio = 0;   // (u95 - u05) / 0.9: the 90 % interval over the prior's
};

struct PosteriorSummary {
    std::vector<ParameterSummary> parameters;
    Eigen::VectorXd map_u, median_u, mean_u;
    Eigen::MatrixXd covariance_u, correlation;
    Eigen::VectorXd rhat;
    double acceptance = 0;
    int samples = 0, chains = 0;
};

// The p-quantile of `v` (sorted copy).
double quantile(std::vector<double> v, double p);

PosteriorSummary summarise_posterior(const McmcResult& mcmc, const std::vector<Parameter>& parameters);

}  // namespace rheo::calibrate
