// design_sequences.cpp: low-discrepancy sequences for space-filling designs.
//   Sobol: Boost.Random's sobol_engine (Gray-code construction, Joe & Kuo 2008 direction numbers,
//   "new-joe-kuo-6.21201"), after the origin, which the engine skips.
//   Halton: radical inverse of the point index in the d-th prime, written here: neither Boost nor
//   any other dependency of ours has it (GSL's gsl_qrng_halton is GPL), and it is four lines.
#include <cstdint>

#include <boost/random/sobol.hpp>

#include <fmt/format.h>

#include "core/error.h"
#include "stats/design.h"

namespace rheo::stats {

namespace {

constexpr int kPrimes[kHaltonMaxDims] = {2,  3,  5,  7,  11, 13, 17, 19, 23, 29,
                                         31, 37, 41, 43, 47, 53, 59, 61, 67, 71};

void check(int n, int k, int max_k, const char* name, const std::string& where) {
    if (k < 1 || k > max_k)
        throw InputError(fmt::format("{}: the {} sequence supports 1 to {} factors, got {}", where, name,
                                     max_k, k));
    if (n < 1) throw InputError(fmt::format("{}: the {} design needs at least 1 point", where, name));
}

}  // namespace

Matrix sobol_sequence(int n, int k, const std::string& where) {
    check(n, k, kSobolMaxDims, "Sobol", where);
    Matrix m(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(k), 0.0));
    // 32-bit points, as 2^-32 multiples: the first point is the origin, the engine's are the rest.
    boost::random::sobol_engine<std::uint32_t, 32> engine(static_cast<std::size_t>(k));
    for (int i = 1; i < n; ++i)
        for (int d = 0; d < k; ++d) m[i][d] = static_cast<double>(engine()) * 0x1.0p-32;
    return m;
}

Matrix halton_sequence(int n, int k, const std::string& where) {
    check(n, k, kHaltonMaxDims, "Halton", where);
    Matrix m(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(k)));
    for (int d = 0; d < k; ++d) {
        const int b = kPrimes[d];
        for (int i = 0; i < n; ++i) {
            double f = 1.0, r = 0.0;
            for (long idx = i + 1; idx > 0; idx /= b) {
                f /= b;
                r += f * static_cast<double>(idx % b);
            }
            m[i][d] = r;
        }
    }
    return m;
}

}  // namespace rheo::stats
