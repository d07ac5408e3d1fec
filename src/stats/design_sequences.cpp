// design_sequences.cpp: low-discrepancy sequences for space-filling designs.
//   Sobol: Bratley & Fox (1988) Gray-code construction with the primitive polynomials and
//   initial direction numbers of Joe & Kuo (2008, "new-joe-kuo-6.21201", dimensions 2-10).
//   Halton: radical inverse of the point index in the d-th prime.
#include <cstdint>

#include <fmt/format.h>

#include "core/error.h"
#include "stats/design.h"

namespace rheo::stats {

namespace {

struct SobolPoly {
    int s;       // degree
    unsigned a;  // interior coefficients
    unsigned m[5];
};

// Dimensions 2..10 (dimension 1 is the van der Corput sequence, v_k = 2^-k).
constexpr SobolPoly kPolys[kSobolMaxDims - 1] = {
    {1, 0, {1}},          {2, 1, {1, 3}},          {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},    {4, 1, {1, 1, 3, 3}},    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}}, {5, 4, {1, 1, 5, 5, 5}}, {5, 7, {1, 1, 7, 11, 19}},
};

constexpr int kBits = 32;

// Direction numbers v_1..v_32 of dimension d (0-based), scaled by 2^32.
void direction_numbers(int d, std::uint32_t v[kBits + 1]) {
    if (d == 0) {
        for (int k = 1; k <= kBits; ++k) v[k] = 1u << (kBits - k);
        return;
    }
    const SobolPoly& p = kPolys[d - 1];
    for (int k = 1; k <= p.s; ++k) v[k] = p.m[k - 1] << (kBits - k);
    for (int k = p.s + 1; k <= kBits; ++k) {
        std::uint32_t x = v[k - p.s] ^ (v[k - p.s] >> p.s);
        for (int j = 1; j < p.s; ++j)
            if ((p.a >> (p.s - 1 - j)) & 1u) x ^= v[k - j];
        v[k] = x;
    }
}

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
    Matrix m(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(k)));
    for (int d = 0; d < k; ++d) {
        std::uint32_t v[kBits + 1];
        direction_numbers(d, v);
        std::uint32_t x = 0;
        for (int i = 0; i < n; ++i) {
            m[i][d] = static_cast<double>(x) * 0x1.0p-32;
            // Next point: flip the direction number of the lowest zero bit of i.
            int c = 1;
            for (unsigned t = static_cast<unsigned>(i); t & 1u; t >>= 1) ++c;
            if (c <= kBits) x ^= v[c];
        }
    }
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
