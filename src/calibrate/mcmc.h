// mcmc.h: posterior samples by random-walk Metropolis with an adaptive Gaussian step, several
// chains, and the split-chain potential scale reduction R-hat (Gelman et al., Bayesian Data
// Analysis, 3rd ed., sec. 11.4).
//
// Each chain c starts at starts[c] and draws from rheo::Rng(splitmix64 of seed and c). During
// burn-in the step is N(0, a^2 C): C starts as 0.1^2 I; every 100 iterations log a moves by
// (acceptance of those 100 - 0.234), and from the middle of the burn-in C is the chain's sample
// covariance since a quarter of the burn-in (plus 1e-8 I), a reset to 2.38 / sqrt(d) once then.
// After the burn-in the step is frozen, so the kept samples are those of a plain Metropolis
// chain. Deterministic: the same density, starts and seed give the same samples.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Dense>

namespace rheo::calibrate {

struct McmcOptions {
    int burn_in = 1500;   // iterations per chain, not kept
    int samples = 2000;   // kept iterations per chain
    std::uint64_t seed = 1;
};

struct McmcResult {
    Eigen::MatrixXd samples;       // (chains x samples) rows, chain-major, d columns
    Eigen::VectorXd log_density;   // of each row
    int chains = 0, per_chain = 0;
    Eigen::VectorXd rhat;          // split-chain R-hat per column
    double acceptance = 0;         // of the kept iterations, all chains
};

McmcResult random_walk_metropolis(const std::function<double(const Eigen::VectorXd&)>& log_density,
                                  const std::vector<Eigen::VectorXd>& starts, const McmcOptions& options);

// Split-chain R-hat of each column of `samples` (chain-major blocks of equal length).
Eigen::VectorXd split_rhat(const Eigen::MatrixXd& samples, int chains);

}  // namespace rheo::calibrate
