// design_factorial.cpp: one-at-a-time and full factorial designs (design.h).
#include "stats/design.h"

#include <cmath>

namespace rheo::stats {

Matrix design_one_at_a_time(const std::vector<Factor>& factors) {
    std::vector<double> base;
    for (const auto& f : factors) base.push_back(f.base);
    Matrix m{base};
    for (std::size_t j = 0; j < factors.size(); ++j)
        for (double level : factors[j].levels) {
            if (level == factors[j].base) continue;
            std::vector<double> row = base;
            row[j] = level;
            m.push_back(row);
        }
    return m;
}

Matrix design_full_factorial(const std::vector<Factor>& factors) {
    std::size_t n = 1;
    for (const auto& f : factors) n *= f.levels.size();
    Matrix m;
    if (factors.empty()) return m;
    m.reserve(n);
    for (std::size_t r = 0; r < n; ++r) {
        std::vector<double> row;
        std::size_t rest = r;
        for (const auto& f : factors) {
            row.push_back(f.levels[rest % f.levels.size()]);
            rest /= f.levels.size();
        }
        m.push_back(row);
    }
    return m;
}

double to_factor_value(const Factor& f, double u) {
    double v = f.log_scale ? f.min * std::pow(f.max / f.min, u) : f.min + u * (f.max - f.min);
    if (f.integer) v = std::floor(v + 0.5);
    return v;
}

}  // namespace rheo::stats
