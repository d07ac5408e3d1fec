// point_stats.h: replicate statistics and level means of a study's results.
//   mean, sample SD (n - 1; 0 for one replicate) and %RSD = 100 SD / |mean| over the complete
//   replicates of each design point; main-effect level means (each distinct level of a factor,
//   all rows at it) and two-factor cell means (each pair of levels of two factors).
#pragma once

#include <string>
#include <vector>

#include "study/results.h"

namespace rheo::study {

struct Summary {
    int n = 0;
    double mean = 0, sd = 0, rsd_pct = 0;
};
Summary summarize(const std::vector<double>& v);  // NaNs skipped

struct PointStat {
    int point = 0;
    std::vector<double> factors;
    std::vector<Summary> responses;  // per response name
};
std::vector<PointStat> point_stats(const Results& r);

struct LevelMean {
    int response = 0;
    int factor_a = 0, factor_b = -1;   // factor_b < 0: a main-effect level mean
    double level_a = 0, level_b = 0;
    Summary s;
};
// Only for factors with at most `max_levels` distinct values (factorial designs).
std::vector<LevelMean> level_means(const Results& r, int max_levels = 9);

}  // namespace rheo::study
