// identifiability.cpp: see identifiability.h.
#include "calibrate/identifiability.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

namespace rheo::calibrate {

std::vector<Direction> posterior_directions(const PosteriorSummary& post, const std::vector<Parameter>& parameters) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(post.covariance_u);
    const int d = static_cast<int>(post.covariance_u.rows());
    const double prior_sd = 1.0 / std::sqrt(12.0);
    std::vector<Direction> out;
    for (int k = d - 1; k >= 0; --k) {  // eigenvalues ascending: largest first
        Direction dir;
        dir.sd = std::sqrt(std::max(es.eigenvalues()(k), 0.0));
        dir.sd_ratio = dir.sd / prior_sd;
        dir.vector = es.eigenvectors().col(k);
        Eigen::Index big = 0;
        dir.vector.cwiseAbs().maxCoeff(&big);
        if (dir.vector(big) < 0) dir.vector = -dir.vector;
        std::vector<int> large;
        for (int j = 0; j < d; ++j) {
            if (std::abs(dir.vector(j)) >= 0.3) large.push_back(j);
            if (std::abs(dir.vector(j)) >= 0.1)
                dir.text += fmt::format("{}{:+.2f} {}", dir.text.empty() ? "" : " ", dir.vector(j),
                                        parameters[static_cast<std::size_t>(j)].label);
        }
        double corr = 0;  // the strongest correlation among the direction's large components
        for (std::size_t a = 0; a < large.size(); ++a)
            for (std::size_t b = a + 1; b < large.size(); ++b)
                corr = std::max(corr, std::abs(post.correlation(large[a], large[b])));
        dir.kind = dir.sd_ratio >= kFlatRatio ? "flat" : corr >= kCorrelated ? "correlated" : "constrained";
        out.push_back(dir);
    }
    return out;
}

std::vector<Suggestion> suggest_measurements(const PosteriorSummary& post,
                                             const std::vector<ResponseSurrogate>& candidates) {
    std::vector<Suggestion> out;
    const Eigen::MatrixXd& c = post.covariance_u;
    for (const auto& s : candidates) {
        Suggestion g;
        g.response = s.response();
        const auto p = s.predict(post.median_u);
        g.predicted = p.mean;
        const double noise = std::max(s.replicate_variance() + p.variance, 1e-300);
        g.noise_sd = std::sqrt(noise);
        const Eigen::VectorXd grad = s.gradient(post.median_u);
        const Eigen::VectorXd cg = c * grad;
        const double q = grad.dot(cg);
        g.volume_ratio = std::sqrt(noise / (q + noise));
        const Eigen::MatrixXd c2 = c - cg * cg.transpose() / (q + noise);
        g.sd_ratio.resize(c.rows());
        for (Eigen::Index j = 0; j < c.rows(); ++j)
            g.sd_ratio(j) = c(j, j) > 0 ? std::sqrt(std::max(c2(j, j), 0.0) / c(j, j)) : 1.0;
        out.push_back(g);
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Suggestion& a, const Suggestion& b) { return a.volume_ratio < b.volume_ratio; });
    return out;
}

}  // namespace rheo::calibrate
