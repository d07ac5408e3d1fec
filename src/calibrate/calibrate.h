// calibrate.h: the sequential, surrogate-based Bayesian calibration (docs/calibration.md).
//
//   round 0      the start design: `initial` points (Latin hypercube seeded with
//                derive_seed(seed, 0x4c4853, 0), or Sobol) of the mapped box;
//   each round   surrogates of every target fitted to all points so far, the posterior sampled
//                (mcmc.h), its 5/50/95 % quantiles compared with the previous round's; then
//                `batch` new points, each maximising
//                    a(u) = exp(log L(u) - max log L) * sum_k s_k^2(u) / (sd_k^2 + v_rep,k)
//                (the surrogates' variance where the posterior has its mass) over candidates
//                (a Latin hypercube of 512 points and 256 posterior samples), the surrogates
//                updated by the kriging believer after each choice;
//   stop         when the quantiles of every parameter moved by less than `tolerance` (mapped
//                units) in `patience` rounds in a row, or the budget is spent; then
//   verification the MAP point simulated (`verify`), compared with the surrogates' band.
// With a directory, every round's points and responses are kept in DIR/rounds/rNNN.json; a
// resumed calibration recomputes every decision from those files, so it gives the same bits as
// one that was never interrupted.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "calibrate/calibration_file.h"
#include "calibrate/identifiability.h"
#include "calibrate/likelihood.h"
#include "calibrate/mcmc.h"
#include "calibrate/model.h"
#include "calibrate/posterior_summary.h"

namespace rheo::calibrate {

struct CalibrationOptions {
    std::string out_dir;      // "" = keep nothing on disk
    bool resume = false;
    bool quiet = true;
    // --shard I/N: one of N processes running the same calibration on one directory (each
    // simulates its share of every round: the model's business); files written once, then
    // compared (calibration_dir.h).
    int shard_index = 0, shard_count = 1;
    McmcOptions mcmc;         // the seed is derived per round from spec.seed
    int lhs_candidates = 512;
    int posterior_candidates = 256;
};

struct Round {
    int index = 0;
    std::string kind;                        // "start", "sequential", "verify"
    Eigen::MatrixXd u;                       // mapped points
    std::vector<std::vector<double>> params; // parameter values
    std::vector<PointRuns> runs;
};

struct ConvergenceRow {
    int round = 0;            // the last round included
    int points = 0, simulations = 0;
    std::vector<ParameterSummary> parameters;
    double change = 0;        // max quantile move against the previous row (mapped; NaN first)
};

struct TargetFit {
    Target target;
    double map_mean = 0, map_sd = 0;   // surrogate at the MAP: mean and SD of the mean
    double replicate_sd = 0;
    double band05 = 0, band95 = 0;     // surrogate mean over the posterior samples
    double z = 0;                      // (map_mean - value) / sqrt(sd^2 + replicate var + map var)
    int simulated_n = 0;               // verification replicates giving the response
    double simulated_mean = 0, simulated_sd = 0;
};

struct CalibrationResult {
    std::vector<Round> rounds;
    std::vector<ConvergenceRow> convergence;
    McmcResult mcmc;
    PosteriorSummary posterior;
    std::vector<Direction> directions;
    std::vector<Suggestion> suggestions;
    std::vector<TargetFit> fits;
    std::vector<std::string> responses;   // every response the surrogates were fitted to
    std::string stop_reason;              // "converged", "budget"
    int points = 0, simulations = 0;      // verification included
};

CalibrationResult run_calibration(const CalibrationSpec& spec, CalibrationModel& model,
                                  const CalibrationOptions& options);

}  // namespace rheo::calibrate
