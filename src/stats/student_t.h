// student_t.h: the Student t distribution's two-sided tail probability, for the significance
// of regression coefficients (stats/regression.h), from Boost.Math.
//
// P(|T| >= |t|) for T ~ t(dof) = I_x(dof/2, 1/2) with x = dof / (dof + t^2), where I_x(a, b) is
// the regularised incomplete beta function (boost::math::ibeta; Boost.Math's students_t
// complement gives the same tail).
#pragma once

namespace rheo::stats {

// Regularised incomplete beta I_x(a, b), a, b > 0, 0 <= x <= 1; NaN outside that domain.
double regularized_incomplete_beta(double a, double b, double x);

// Two-sided p-value of a t statistic with `dof` >= 1 degrees of freedom (NaN for dof < 1).
double student_t_two_sided_p(double t, int dof);

}  // namespace rheo::stats
