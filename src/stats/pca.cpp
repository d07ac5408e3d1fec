// pca.cpp: see pca.h.
#include "stats/pca.h"

#include <cmath>
#include <numeric>

namespace rheo::stats {

Pca principal_components(const Eigen::MatrixXd& data, const std::vector<std::string>& names) {
    Pca p;
    const Eigen::Index n = data.rows();
    if (n < 2) return p;
    std::vector<Eigen::Index> cols;
    Eigen::MatrixXd z(n, data.cols());
    for (Eigen::Index j = 0; j < data.cols(); ++j) {
        const double m = data.col(j).mean();
        const double s = std::sqrt((data.col(j).array() - m).square().sum() / static_cast<double>(n - 1));
        // Constant to round-off (e.g. the mass of beds filled by count: equal but for the last
        // bits of a sum) carries no information; standardised it would be pure noise.
        if (!(s > 0) || s <= 1e-12 * std::abs(m)) continue;
        z.col(static_cast<Eigen::Index>(cols.size())) = (data.col(j).array() - m) / s;
        cols.push_back(j);
        p.variables.push_back(names[static_cast<std::size_t>(j)]);
    }
    const Eigen::Index k = static_cast<Eigen::Index>(cols.size());
    if (k == 0) return p;
    z.conservativeResize(n, k);
    const Eigen::MatrixXd r = z.transpose() * z / static_cast<double>(n - 1);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(r);
    // Eigen returns increasing eigenvalues: reverse.
    p.eigenvalues.resize(k);
    p.loadings.resize(k, k);
    for (Eigen::Index c = 0; c < k; ++c) {
        p.eigenvalues(c) = std::max(0.0, es.eigenvalues()(k - 1 - c));
        Eigen::VectorXd v = es.eigenvectors().col(k - 1 - c);
        Eigen::Index imax = 0;
        v.cwiseAbs().maxCoeff(&imax);
        if (v(imax) < 0) v = -v;
        p.loadings.col(c) = v;
    }
    p.explained = p.eigenvalues / p.eigenvalues.sum();
    p.scores = z * p.loadings;
    return p;
}

}  // namespace rheo::stats
