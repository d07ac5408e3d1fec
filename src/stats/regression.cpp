// regression.cpp: see regression.h.
#include "stats/regression.h"

#include <cmath>
#include <limits>
#include <set>

#include "stats/student_t.h"

namespace rheo::stats {

Eigen::MatrixXd code_factors(const Eigen::MatrixXd& x) {
    Eigen::MatrixXd c(x.rows(), x.cols());
    for (Eigen::Index j = 0; j < x.cols(); ++j) {
        const double lo = x.col(j).minCoeff(), hi = x.col(j).maxCoeff();
        const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
        for (Eigen::Index i = 0; i < x.rows(); ++i) c(i, j) = half > 0 ? (x(i, j) - mid) / half : 0.0;
    }
    return c;
}

namespace {

double sd(const Eigen::VectorXd& v) {
    if (v.size() < 2) return 0.0;
    const double m = v.mean();
    return std::sqrt((v.array() - m).square().sum() / static_cast<double>(v.size() - 1));
}

int rank_of(const Eigen::MatrixXd& a) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    qr.setThreshold(1e-9);
    return static_cast<int>(qr.rank());
}

}  // namespace

SurfaceFit fit_surface(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const std::string& model,
                       const std::vector<std::string>& names) {
    SurfaceFit f;
    f.model = model;
    f.n = static_cast<int>(y.size());
    const Eigen::MatrixXd c = code_factors(x);
    const Eigen::Index n = c.rows(), k = c.cols();
    struct Term {
        std::string name;
        int kind;
        Eigen::VectorXd col;
    };
    std::vector<Term> cand;
    for (Eigen::Index i = 0; i < k; ++i) cand.push_back({names[i], 1, c.col(i)});
    if (model != "linear")
        for (Eigen::Index i = 0; i < k; ++i)
            for (Eigen::Index j = i + 1; j < k; ++j)
                cand.push_back({names[i] + "*" + names[j], 2, c.col(i).cwiseProduct(c.col(j))});
    if (model == "quadratic")
        for (Eigen::Index i = 0; i < k; ++i) {
            std::set<double> levels(x.col(i).data(), x.col(i).data() + n);
            if (levels.size() >= 3) cand.push_back({names[i] + "^2", 3, c.col(i).cwiseProduct(c.col(i))});
        }
    // Greedy: keep a term only if it raises the rank.
    Eigen::MatrixXd a = Eigen::MatrixXd::Ones(n, 1);
    std::vector<const Term*> kept;
    for (const auto& t : cand) {
        Eigen::MatrixXd trial(n, a.cols() + 1);
        trial << a, t.col;
        if (rank_of(trial) == trial.cols()) {
            a = trial;
            kept.push_back(&t);
        } else {
            f.aliased.push_back(t.name);
        }
    }
    const Eigen::VectorXd b = a.colPivHouseholderQr().solve(y);
    f.intercept = b(0);
    const double sy = sd(y);
    for (std::size_t t = 0; t < kept.size(); ++t) {
        f.terms.push_back(kept[t]->name);
        f.kind.push_back(kept[t]->kind);
        f.coefficient.push_back(b(static_cast<Eigen::Index>(t) + 1));
        f.std_coefficient.push_back(sy > 0 ? b(static_cast<Eigen::Index>(t) + 1) * sd(kept[t]->col) / sy : 0.0);
    }
    const Eigen::VectorXd r = y - a * b;
    const double ss_tot = (y.array() - y.mean()).square().sum();
    f.r2 = ss_tot > 0 ? 1.0 - r.squaredNorm() / ss_tot : 1.0;
    f.dof = static_cast<int>(n - a.cols());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    f.residual_sd = f.dof > 0 ? std::sqrt(r.squaredNorm() / f.dof) : nan;
    // (A^T A)^-1 from the (full-rank) normal matrix.
    const Eigen::MatrixXd inv = (a.transpose() * a).ldlt().solve(Eigen::MatrixXd::Identity(a.cols(), a.cols()));
    for (std::size_t t = 0; t < kept.size(); ++t) {
        const auto i = static_cast<Eigen::Index>(t) + 1;
        const double se = f.dof > 0 ? f.residual_sd * std::sqrt(inv(i, i)) : nan;
        f.std_error.push_back(se);
        f.p_value.push_back(f.dof > 0 ? (se > 0 ? student_t_two_sided_p(b(i) / se, f.dof) : (b(i) == 0 ? 1.0 : 0.0))
                                      : nan);
    }
    return f;
}

}  // namespace rheo::stats
