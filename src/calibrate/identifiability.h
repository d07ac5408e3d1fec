// identifiability.h: what the targets pin down (docs/calibration.md "Identifiability").
//
// Per parameter: the 90 % interval's width over the prior's (ParameterSummary::width_ratio).
// Directions: the eigenvectors of the posterior covariance of u (mapped space), largest first,
// each with its SD over the prior's SD (1/sqrt(12) for the uniform prior on [0,1]): a direction
// with ratio >= kFlatRatio is "flat" (the targets hardly constrain it), one whose eigenvector
// has two or more components of magnitude >= 0.3 of parameters correlated by |r| >= kCorrelated
// is "correlated" (a combination is pinned more tightly than the parameters one by one), else
// "constrained".
// Next measurement: for each response the surrogates predict but no target measures, the
// posterior after measuring it too, linearised at the posterior median u_m: with g the gradient
// of its surrogate mean, s^2 its replicate variance plus surrogate variance at u_m and C the
// posterior covariance, C' = C - C g g^T C / (g^T C g + s^2); the predicted volume ratio
// sqrt(det C' / det C) = sqrt(s^2 / (g^T C g + s^2)) and each parameter's SD ratio
// sqrt(C'_jj / C_jj). The response with the smallest volume ratio would shrink it most.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "calibrate/calibration_file.h"
#include "calibrate/posterior_summary.h"
#include "calibrate/surrogate.h"

namespace rheo::calibrate {

inline constexpr double kFlatRatio = 0.6;
inline constexpr double kCorrelated = 0.5;

struct Direction {
    double sd = 0;           // posterior SD along it (mapped units)
    double sd_ratio = 0;     // over the prior's SD
    Eigen::VectorXd vector;  // unit, largest component positive
    std::string kind;        // "flat", "correlated", "constrained"
    std::string text;        // e.g. "+0.71 mu_s -0.70 mu_r"
};

struct Suggestion {
    std::string response;
    double predicted = 0;      // its surrogate mean at the posterior median
    double noise_sd = 0;       // sqrt(s^2)
    double volume_ratio = 1;   // predicted sqrt(det C'/det C)
    Eigen::VectorXd sd_ratio;  // per parameter
};

std::vector<Direction> posterior_directions(const PosteriorSummary& post, const std::vector<Parameter>& parameters);

// Sorted by volume_ratio, smallest first.
std::vector<Suggestion> suggest_measurements(const PosteriorSummary& post,
                                             const std::vector<ResponseSurrogate>& candidates);

}  // namespace rheo::calibrate
