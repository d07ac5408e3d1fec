// design.h: design-of-simulations generators (docs/studies.md "Designs").
//
// A design is a matrix, one row per design point and one column per factor. The factorial
// designs return factor values (from each factor's levels); the space-filling ones (Latin
// hypercube, Sobol, Halton) return points of the unit cube [0, 1)^k that to_factor_value() maps
// onto each factor's range. Every generator is deterministic: the same arguments give the same
// matrix (the Latin hypercube takes its seed as an argument).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rheo::stats {

using Matrix = std::vector<std::vector<double>>;  // [point][factor]

struct Factor {
    // number: any numeric key. string / boolean (categorical): the base case's value of `key` is
    // a string (e.g. particles.fill.shape) or a boolean; `categories` holds the level texts in
    // order and the design values of the factor are level indices 0, 1, 2, ... (factorial,
    // one-at-a-time and list designs only; factor_level.h turns an index back into its text).
    enum class Type { number, string, boolean };
    Type type = Type::number;
    std::vector<std::string> categories;
    bool categorical() const { return type != Type::number; }

    std::string key;              // dotted case key, e.g. "pairs.particle-particle.friction"
    std::string label;            // short name for tables and plots (default: the key)
    std::vector<double> levels;   // factorial, one-at-a-time and fractional designs
    double min = 0, max = 0;      // space-filling designs (default: the extreme levels)
    double base = 0;              // one-at-a-time centre (default: the base case's value)
    bool log_scale = false;       // space-filling designs sample log(x) uniformly
    bool integer = false;         // values are rounded and passed as TOML integers
};

// One-at-a-time: the base point (every factor at its base), then for each factor in order each
// of its levels that differs from its base, the other factors at their bases.
Matrix design_one_at_a_time(const std::vector<Factor>& factors);

// Full factorial over every factor's levels; the first factor varies fastest (Yates order).
Matrix design_full_factorial(const std::vector<Factor>& factors);

// Two-level fractional factorial 2^(k-p). Factors are named A, B, C, ... in order; each
// generator "D=ABC" (or "D=-ABC") defines one factor as the product of base-factor columns.
struct FractionalDesign {
    std::vector<std::vector<int>> signs;         // [run][factor], -1 or +1
    std::vector<std::string> defining_relation;  // words of I = ..., e.g. "ABCD", "-ABD"
    int resolution = 0;                          // length of the shortest word (0: full factorial)
};
// Throws InputError naming `where` on a malformed generator.
FractionalDesign fractional_factorial(int k, const std::vector<std::string>& generators,
                                      const std::string& where);

// Latin hypercube of n points in [0,1)^k: each column is a random permutation of the n strata
// [j/n, (j+1)/n), one point per stratum, placed uniformly within it (centred if `centred`).
Matrix latin_hypercube(int n, int k, std::uint64_t seed, bool centred = false);

// Sobol sequence (Gray-code order, starting at the origin; Boost.Random's engine with Joe & Kuo's
// direction numbers), up to kSobolMaxDims dimensions (Boost's table); Halton sequence (radical
// inverses in the first k primes, indices 1..n; beyond 20 primes its projections correlate).
// Throw InputError naming `where` beyond the supported dimension.
inline constexpr int kSobolMaxDims = 3667;
inline constexpr int kHaltonMaxDims = 20;
Matrix sobol_sequence(int n, int k, const std::string& where);
Matrix halton_sequence(int n, int k, const std::string& where);

// A unit-cube coordinate u in [0,1) onto the factor's [min, max] (log-uniform if log_scale;
// rounded if integer).
double to_factor_value(const Factor& f, double u);

}  // namespace rheo::stats
