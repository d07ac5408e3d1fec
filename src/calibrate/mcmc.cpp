// mcmc.cpp: see mcmc.h.
#include "calibrate/mcmc.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/rng.h"

namespace rheo::calibrate {

McmcResult random_walk_metropolis(const std::function<double(const Eigen::VectorXd&)>& log_density,
                                  const std::vector<Eigen::VectorXd>& starts, const McmcOptions& options) {
    if (starts.empty()) throw InputError("MCMC: no chain starts");
    const int d = static_cast<int>(starts[0].size());
    const int chains = static_cast<int>(starts.size());
    McmcResult res;
    res.chains = chains;
    res.per_chain = options.samples;
    res.samples.resize(static_cast<Eigen::Index>(chains) * options.samples, d);
    res.log_density.resize(static_cast<Eigen::Index>(chains) * options.samples);
    long accepted_kept = 0;
    for (int c = 0; c < chains; ++c) {
        std::uint64_t s = options.seed;
        const std::uint64_t a = splitmix64(s);
        std::uint64_t s2 = a ^ static_cast<std::uint64_t>(c);
        Rng rng(splitmix64(s2));
        Eigen::VectorXd x = starts[c];
        double lx = log_density(x);
        if (!std::isfinite(lx)) throw InputError("MCMC: a chain starts where the posterior is zero");
        Eigen::MatrixXd cov = Eigen::MatrixXd::Identity(d, d) * 0.01;
        Eigen::MatrixXd chol = cov.llt().matrixL();
        double log_scale = 0.0;
        const int window = 100;
        int window_acc = 0;
        bool reset = false;
        const int adapt_from = options.burn_in / 4;
        Eigen::VectorXd sum = Eigen::VectorXd::Zero(d);
        Eigen::MatrixXd sum2 = Eigen::MatrixXd::Zero(d, d);
        long nsum = 0;
        Eigen::VectorXd z(d);
        const int total = options.burn_in + options.samples;
        for (int it = 0; it < total; ++it) {
            for (int j = 0; j < d; ++j) z(j) = rng.normal();
            const Eigen::VectorXd y = x + std::exp(log_scale) * (chol * z);
            const double ly = log_density(y);
            const double u = rng.uniform();
            const bool accept = std::isfinite(ly) && (ly >= lx || u < std::exp(ly - lx));
            if (accept) {
                x = y;
                lx = ly;
            }
            if (it < options.burn_in) {
                window_acc += accept ? 1 : 0;
                if (it >= adapt_from) {
                    sum += x;
                    sum2 += x * x.transpose();
                    ++nsum;
                }
                if ((it + 1) % window == 0) {
                    log_scale += static_cast<double>(window_acc) / window - 0.234;
                    window_acc = 0;
                    if (it + 1 >= options.burn_in / 2 && nsum > 2 * d + 10) {
                        const Eigen::VectorXd m = sum / static_cast<double>(nsum);
                        Eigen::MatrixXd cv = sum2 / static_cast<double>(nsum) - m * m.transpose();
                        cv += Eigen::MatrixXd::Identity(d, d) * 1e-8;
                        Eigen::LLT<Eigen::MatrixXd> llt(cv);
                        if (llt.info() == Eigen::Success) {
                            chol = llt.matrixL();
                            if (!reset) {
                                log_scale = std::log(2.38 / std::sqrt(static_cast<double>(d)));
                                reset = true;
                            }
                        }
                    }
                }
            } else {
                const Eigen::Index row = static_cast<Eigen::Index>(c) * options.samples + (it - options.burn_in);
                res.samples.row(row) = x.transpose();
                res.log_density(row) = lx;
                accepted_kept += accept ? 1 : 0;
            }
        }
    }
    res.acceptance = static_cast<double>(accepted_kept) / (static_cast<double>(chains) * options.samples);
    res.rhat = split_rhat(res.samples, chains);
    return res;
}

Eigen::VectorXd split_rhat(const Eigen::MatrixXd& samples, int chains) {
    const Eigen::Index d = samples.cols();
    const Eigen::Index per = samples.rows() / chains;
    const Eigen::Index half = per / 2;
    Eigen::VectorXd r(d);
    if (half < 2) {
        r.setConstant(std::numeric_limits<double>::quiet_NaN());
        return r;
    }
    const int m = 2 * chains;
    for (Eigen::Index j = 0; j < d; ++j) {
        Eigen::VectorXd means(m), vars(m);
        for (int c = 0; c < m; ++c) {
            const Eigen::Index start = (c / 2) * per + (c % 2) * half;
            const Eigen::VectorXd seg = samples.block(start, j, half, 1);
            means(c) = seg.mean();
            vars(c) = (seg.array() - means(c)).square().sum() / static_cast<double>(half - 1);
        }
        const double w = vars.mean();
        const double b = static_cast<double>(half) * (means.array() - means.mean()).square().sum() / (m - 1);
        const double var_plus = (static_cast<double>(half - 1) / half) * w + b / half;
        r(j) = w > 0 ? std::sqrt(var_plus / w) : 1.0;
    }
    return r;
}

}  // namespace rheo::calibrate
