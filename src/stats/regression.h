// regression.h: least-squares response surfaces on coded factors, and factor effects.
//
// Factors are coded to [-1, 1] (x_c = (x - mid) / half-range over the observed values; a
// constant column codes to 0). A model is an intercept plus terms: main effects x_i,
// two-factor interactions x_i x_j ("interaction" model) and squares x_i^2 ("quadratic", only
// for factors with three or more distinct levels). Terms are added in that order and a term
// whose column is a linear combination of the columns before it (aliased, e.g. AB = C in a
// resolution III fraction, or more terms than runs) is left out and listed as aliased.
// Effect of a term = 2 b (coded coefficient): the mean change from the low to the high level,
// which for a balanced two-level design is the classical effect (mean at + minus mean at -).
// Standardised coefficient = b sd(term column) / sd(y).
// Significance: with dof = n - p > 0 residual degrees of freedom (p = intercept + kept terms),
// s^2 = RSS / dof, SE(b_j) = sqrt(s^2 [(A^T A)^-1]_jj), t = b / SE and the two-sided p-value of
// t(dof) (stats/student_t.h): the classical t test of each coefficient, its error estimated
// from the residuals (pure replicate error plus lack of fit). With dof = 0 they are NaN.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace rheo::stats {

Eigen::MatrixXd code_factors(const Eigen::MatrixXd& x);

struct SurfaceFit {
    std::string model;                    // "linear", "interaction", "quadratic"
    std::vector<std::string> terms;       // "A", "A*B", "A^2" (factor names as given)
    std::vector<int> kind;                // 1 main, 2 interaction, 3 square
    std::vector<double> coefficient;      // coded units; terms[k] <-> coefficient[k]
    std::vector<double> std_coefficient;
    std::vector<double> std_error;        // SE of coefficient[k] (coded units; NaN when dof = 0)
    std::vector<double> p_value;          // two-sided t test of coefficient[k] = 0
    std::vector<std::string> aliased;     // terms left out
    double intercept = 0;
    double r2 = 0;
    int n = 0;                            // observations
    int dof = 0;                          // residual degrees of freedom, n - 1 - terms
    double residual_sd = 0;               // s = sqrt(RSS / dof) (NaN when dof = 0)
};

// `x` raw factor values (rows = observations), `y` the response.
SurfaceFit fit_surface(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const std::string& model,
                       const std::vector<std::string>& names);

}  // namespace rheo::stats
