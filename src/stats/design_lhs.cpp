// design_lhs.cpp: Latin hypercube sampling (McKay, Beckman & Conover 1979).
#include <numeric>
#include <utility>

#include "core/rng.h"
#include "stats/design.h"

namespace rheo::stats {

Matrix latin_hypercube(int n, int k, std::uint64_t seed, bool centred) {
    Matrix m(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(k)));
    Rng rng(seed);
    std::vector<int> perm(static_cast<std::size_t>(n));
    for (int j = 0; j < k; ++j) {
        std::iota(perm.begin(), perm.end(), 0);
        for (int i = n - 1; i > 0; --i) {  // Fisher-Yates
            const int r = static_cast<int>(rng.next() % static_cast<std::uint64_t>(i + 1));
            std::swap(perm[i], perm[r]);
        }
        for (int i = 0; i < n; ++i) {
            const double u = centred ? 0.5 : rng.uniform();
            m[i][j] = (perm[i] + u) / n;
        }
    }
    return m;
}

}  // namespace rheo::stats
