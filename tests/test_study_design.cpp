// test_study_design.cpp: the design generators and the seed derivation of studies
// (src/stats/design.h, src/study/seeds.h). Exact answers: every check is an identity or a count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "stats/design.h"
#include "study/seeds.h"

using namespace rheo::stats;
using namespace rheo::study;

namespace {

Factor lv(std::vector<double> levels, double base = 0) {
    Factor f;
    f.levels = std::move(levels);
    f.base = base;
    return f;
}

}  // namespace

TEST(StudyDesign, FullFactorialHasEveryCombinationOnce) {
    const Matrix m = design_full_factorial({lv({1, 2, 3}), lv({10, 20}), lv({-1, 0, 1, 2})});
    ASSERT_EQ(m.size(), 24u);
    std::set<std::vector<double>> seen(m.begin(), m.end());
    EXPECT_EQ(seen.size(), 24u);  // all distinct, so every one of the 3*2*4 combinations
    // Yates order: the first factor varies fastest.
    EXPECT_EQ(m[0], (std::vector<double>{1, 10, -1}));
    EXPECT_EQ(m[1], (std::vector<double>{2, 10, -1}));
    EXPECT_EQ(m[3], (std::vector<double>{1, 20, -1}));
    EXPECT_EQ(m[6], (std::vector<double>{1, 10, 0}));
}

TEST(StudyDesign, OneAtATimeVariesOneFactorFromTheBase) {
    const Matrix m = design_one_at_a_time({lv({0.1, 0.3, 0.5}, 0.3), lv({1, 2}, 1)});
    ASSERT_EQ(m.size(), 4u);  // base + 2 other levels of A + 1 other level of B
    EXPECT_EQ(m[0], (std::vector<double>{0.3, 1}));
    for (std::size_t i = 1; i < m.size(); ++i) {
        int changed = (m[i][0] != 0.3) + (m[i][1] != 1);
        EXPECT_EQ(changed, 1) << i;
    }
}

TEST(StudyDesign, FractionalFactorialHalfFractionIsResolutionFour) {
    // 2^(4-1), D = ABC: I = ABCD, resolution IV, 8 runs.
    const FractionalDesign d = fractional_factorial(4, {"D=ABC"}, "t");
    ASSERT_EQ(d.signs.size(), 8u);
    EXPECT_EQ(d.resolution, 4);
    ASSERT_EQ(d.defining_relation.size(), 1u);
    EXPECT_EQ(d.defining_relation[0], "ABCD");
    std::set<std::vector<int>> distinct;
    for (const auto& r : d.signs) {
        EXPECT_EQ(r[3], r[0] * r[1] * r[2]);
        distinct.insert(r);
    }
    EXPECT_EQ(distinct.size(), 8u);
    // Every column balanced and every pair of columns orthogonal.
    for (int a = 0; a < 4; ++a) {
        int sum = 0;
        for (const auto& r : d.signs) sum += r[a];
        EXPECT_EQ(sum, 0);
        for (int b = a + 1; b < 4; ++b) {
            int dot = 0;
            for (const auto& r : d.signs) dot += r[a] * r[b];
            EXPECT_EQ(dot, 0) << a << b;
        }
    }
}

TEST(StudyDesign, FractionalFactorialResolutionFromTheDefiningRelation) {
    // 2^(5-2) with D = AB, E = AC: I = ABD = ACE = BCDE -> resolution III.
    const FractionalDesign d3 = fractional_factorial(5, {"D=AB", "E=AC"}, "t");
    EXPECT_EQ(d3.signs.size(), 8u);
    EXPECT_EQ(d3.resolution, 3);
    EXPECT_EQ(d3.defining_relation, (std::vector<std::string>{"ABD", "ACE", "BCDE"}));
    // 2^(5-1) with E = -ABCD: I = -ABCDE, resolution V; E is minus the product.
    const FractionalDesign d5 = fractional_factorial(5, {"E=-ABCD"}, "t");
    EXPECT_EQ(d5.signs.size(), 16u);
    EXPECT_EQ(d5.resolution, 5);
    EXPECT_EQ(d5.defining_relation[0], "-ABCDE");
    for (const auto& r : d5.signs) EXPECT_EQ(r[4], -r[0] * r[1] * r[2] * r[3]);
    // No generators: the full 2^k factorial.
    EXPECT_EQ(fractional_factorial(3, {}, "t").signs.size(), 8u);
}

TEST(StudyDesign, FractionalFactorialRejectsBadGenerators) {
    EXPECT_THROW(fractional_factorial(3, {"Z=AB"}, "t"), rheo::InputError);
    EXPECT_THROW(fractional_factorial(3, {"C=A"}, "t"), rheo::InputError);    // aliases two mains
    EXPECT_THROW(fractional_factorial(3, {"C=AC"}, "t"), rheo::InputError);   // C on both sides
    EXPECT_THROW(fractional_factorial(4, {"C=AB", "D=AC"}, "t"), rheo::InputError);  // C generated
    EXPECT_THROW(fractional_factorial(3, {"CAB"}, "t"), rheo::InputError);
    try {
        fractional_factorial(3, {"C=AX"}, "study.toml: [design]");
        FAIL();
    } catch (const rheo::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("study.toml: [design]"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("C=AX"), std::string::npos) << e.what();
    }
}

TEST(StudyDesign, LatinHypercubeHasOnePointPerStratumInEveryColumn) {
    const int n = 37, k = 5;
    const Matrix m = latin_hypercube(n, k, 12345);
    ASSERT_EQ(m.size(), static_cast<std::size_t>(n));
    for (int j = 0; j < k; ++j) {
        std::vector<int> count(n, 0);
        for (const auto& r : m) {
            ASSERT_GE(r[j], 0.0);
            ASSERT_LT(r[j], 1.0);
            ++count[static_cast<int>(std::floor(r[j] * n))];
        }
        for (int s = 0; s < n; ++s) EXPECT_EQ(count[s], 1) << "column " << j << " stratum " << s;
    }
    // Deterministic in the seed; another seed gives another design.
    EXPECT_EQ(m, latin_hypercube(n, k, 12345));
    EXPECT_NE(m, latin_hypercube(n, k, 12346));
    // Centred: the stratum midpoints exactly.
    for (const auto& r : latin_hypercube(4, 2, 1, true))
        for (double u : r) EXPECT_DOUBLE_EQ(std::fmod(u * 4, 1.0), 0.5);
}

TEST(StudyDesign, SobolMatchesTheKnownFirstPoints) {
    // Dimensions 1 and 2 of the Sobol sequence (Gray-code order, Joe-Kuo direction numbers).
    const Matrix m = sobol_sequence(8, 2, "t");
    const double d1[8] = {0, 0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125};
    const double d2[8] = {0, 0.5, 0.25, 0.75, 0.375, 0.875, 0.125, 0.625};
    for (int i = 0; i < 8; ++i) {
        EXPECT_DOUBLE_EQ(m[i][0], d1[i]) << i;
        EXPECT_DOUBLE_EQ(m[i][1], d2[i]) << i;
    }
}

TEST(StudyDesign, SobolFirstPowerOfTwoPointsStratifyEveryDimension) {
    // Each 1-D projection of the first 2^m points holds one point in each [j/2^m, (j+1)/2^m).
    const int n = 64;
    const Matrix m = sobol_sequence(n, kSobolMaxDims, "t");  // every dimension of Boost's table
    for (int d = 0; d < kSobolMaxDims; ++d) {
        std::set<int> strata;
        for (const auto& r : m) strata.insert(static_cast<int>(r[d] * n));
        EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "dimension " << d + 1;
    }
    // Dimensions 1-2 form a (0, m, 2)-net: every 8 x 8 box of the 64 points holds one point.
    std::set<std::pair<int, int>> boxes;
    for (const auto& r : m) boxes.insert({static_cast<int>(r[0] * 8), static_cast<int>(r[1] * 8)});
    EXPECT_EQ(boxes.size(), 64u);
    EXPECT_THROW(sobol_sequence(4, kSobolMaxDims + 1, "t"), rheo::InputError);
}

TEST(StudyDesign, SobolIsTheDesignOfTheFormerOwnImplementation) {
    // Boost.Random's engine replaced rheodem's own Bratley & Fox code (to 2026-12): the first
    // 1,024 points in 10 dimensions, hashed over their 32-bit integers, are what that code gave,
    // so every committed Sobol study keeps its points.
    const Matrix m = sobol_sequence(1024, 10, "t");
    std::uint64_t h = 0;
    for (const auto& r : m)
        for (double v : r) h = h * 1000003u + static_cast<std::uint64_t>(v * 0x1.0p32);
    EXPECT_EQ(h, 615948604313436160ull);
    // Beyond the 10 dimensions of the former table: still stratified (checked above at 64 points).
    const Matrix wide = sobol_sequence(64, 40, "t");
    std::set<int> strata;
    for (const auto& r : wide) strata.insert(static_cast<int>(r[39] * 64));
    EXPECT_EQ(strata.size(), 64u);
}

TEST(StudyDesign, HaltonIsTheRadicalInverse) {
    const Matrix m = halton_sequence(4, 3, "t");
    const double b2[4] = {0.5, 0.25, 0.75, 0.125}, b3[4] = {1. / 3, 2. / 3, 1. / 9, 4. / 9},
                 b5[4] = {0.2, 0.4, 0.6, 0.8};
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(m[i][0], b2[i], 1e-15);
        EXPECT_NEAR(m[i][1], b3[i], 1e-15);
        EXPECT_NEAR(m[i][2], b5[i], 1e-15);
    }
}

TEST(StudyDesign, UnitValuesMapOntoTheFactorRange) {
    Factor f;
    f.min = 0.1;
    f.max = 0.5;
    EXPECT_DOUBLE_EQ(to_factor_value(f, 0.0), 0.1);
    EXPECT_DOUBLE_EQ(to_factor_value(f, 0.5), 0.3);
    f.log_scale = true;
    f.min = 1e3;
    f.max = 1e5;
    EXPECT_NEAR(to_factor_value(f, 0.5), 1e4, 1e-9);
    f.integer = true;
    f.log_scale = false;
    f.min = 1;
    f.max = 10;
    EXPECT_EQ(to_factor_value(f, 0.51), 6.0);
}

TEST(StudySeeds, DerivationIsAPureDocumentedFunction) {
    // The documented chain (seeds.h), written out here with its constants.
    auto mix = [](std::uint64_t& s) {
        std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    };
    for (std::uint64_t master : {0ULL, 1ULL, 42ULL, 0xffffffffffffULL})
        for (std::uint64_t p = 0; p < 5; ++p)
            for (std::uint64_t r = 0; r < 4; ++r) {
                std::uint64_t s = master;
                s = mix(s) ^ p;
                s = mix(s) ^ r;
                EXPECT_EQ(derive_seed(master, p, r), mix(s) >> 11);
            }
    // Pinned values (docs/studies.md example): a change here changes every published study.
    EXPECT_EQ(derive_seed(5, 0, 0), 5878213397686701ULL);
    EXPECT_EQ(derive_seed(5, 0, 1), 8434049424184168ULL);
    std::set<std::uint64_t> seen;
    for (std::uint64_t p = 0; p < 100; ++p)
        for (std::uint64_t r = 0; r < 10; ++r) {
            const std::uint64_t s = derive_seed(7, p, r);
            EXPECT_LT(s, std::uint64_t{1} << 53);
            seen.insert(s);
        }
    EXPECT_EQ(seen.size(), 1000u);  // no collisions among 1000 cases
}
