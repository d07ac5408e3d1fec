// line_fit.h: the ordinary least-squares line y = intercept + slope x that the yield locus and
// the wall yield locus use (docs/ft4-modules.md "Fits").
#pragma once

#include <vector>

namespace rheo {

struct LineFit {
    bool ok = false;  // false with fewer than 2 points or all x equal: slope, intercept, r^2 NaN
    double slope = 0, intercept = 0;
    double r_squared = 0;  // 1 - SS_res / SS_tot; 1 when every y is equal (the fit is exact)
};

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace rheo
