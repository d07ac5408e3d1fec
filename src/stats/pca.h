// pca.h: principal component analysis of a data matrix (rows = observations, columns =
// variables: the factors and responses of a study, as in Wilkinson et al. 2017).
// Each column is standardised (mean 0, SD 1; columns constant to round-off, SD <= 1e-12 |mean|,
// are dropped), the correlation
// matrix R = Z^T Z / (n - 1) is diagonalised (Eigen's SelfAdjointEigenSolver), components are
// sorted by decreasing eigenvalue, and each eigenvector's sign is fixed so that its largest
// |entry| is positive (the result is then unique for distinct eigenvalues).
//   loadings(:, c) = eigenvector c (unit length);  scores = Z loadings;
//   explained(c) = lambda_c / sum(lambda)  (the variance fraction of component c).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace rheo::stats {

struct Pca {
    std::vector<std::string> variables;   // the non-constant columns used
    Eigen::VectorXd eigenvalues;          // decreasing
    Eigen::VectorXd explained;            // fractions, sum 1
    Eigen::MatrixXd loadings;             // [variable][component]
    Eigen::MatrixXd scores;               // [observation][component]
};

// Needs at least 2 rows; InputError-free: returns an empty Pca when nothing varies.
Pca principal_components(const Eigen::MatrixXd& data, const std::vector<std::string>& names);

}  // namespace rheo::stats
