// point_stats.cpp: see point_stats.h.
#include "study/point_stats.h"

#include <cmath>
#include <map>
#include <set>

namespace rheo::study {

Summary summarize(const std::vector<double>& v) {
    Summary s;
    double sum = 0;
    for (double x : v)
        if (std::isfinite(x)) {
            sum += x;
            ++s.n;
        }
    if (s.n == 0) return s;
    s.mean = sum / s.n;
    double ss = 0;
    for (double x : v)
        if (std::isfinite(x)) ss += (x - s.mean) * (x - s.mean);
    s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
    s.rsd_pct = s.mean != 0 ? 100.0 * s.sd / std::abs(s.mean) : 0.0;
    return s;
}

std::vector<PointStat> point_stats(const Results& r) {
    std::map<int, std::vector<const ResultRow*>> by_point;
    for (const auto& row : r.rows)
        if (row.status == "complete") by_point[row.point].push_back(&row);
    std::vector<PointStat> out;
    for (const auto& [p, rows] : by_point) {
        PointStat ps;
        ps.point = p;
        ps.factors = rows.front()->factors;
        for (std::size_t k = 0; k < r.response_names.size(); ++k) {
            std::vector<double> v;
            for (const auto* row : rows) v.push_back(row->responses[k]);
            ps.responses.push_back(summarize(v));
        }
        out.push_back(ps);
    }
    return out;
}

std::vector<LevelMean> level_means(const Results& r, int max_levels) {
    const int nf = static_cast<int>(r.factor_labels.size());
    std::vector<std::set<double>> levels(static_cast<std::size_t>(nf));
    for (const auto& row : r.rows)
        for (int j = 0; j < nf; ++j) levels[j].insert(row.factors[j]);
    auto discrete = [&](int j) {
        return levels[j].size() >= 2 && static_cast<int>(levels[j].size()) <= max_levels;
    };
    std::vector<LevelMean> out;
    for (std::size_t k = 0; k < r.response_names.size(); ++k)
        for (int a = 0; a < nf; ++a) {
            if (!discrete(a)) continue;
            for (int b = a; b < nf; ++b) {
                if (!discrete(b)) continue;
                std::map<std::pair<double, double>, std::vector<double>> cells;
                for (const auto& row : r.rows) {
                    if (row.status != "complete") continue;
                    cells[{row.factors[a], b == a ? 0.0 : row.factors[b]}].push_back(row.responses[k]);
                }
                for (const auto& [lv, v] : cells)
                    out.push_back({static_cast<int>(k), a, b == a ? -1 : b, lv.first, lv.second, summarize(v)});
            }
        }
    return out;
}

}  // namespace rheo::study
