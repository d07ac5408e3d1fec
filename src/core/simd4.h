// simd4.h: four doubles as one value, for kernels that evaluate four contacts at once.
//
// D4 is a GCC/Clang vector of four doubles: +, -, *, / and comparisons act lane by lane, and the
// compiler maps them to the widest SIMD the build targets (two SSE2 halves on plain x86-64, one
// AVX register with -mavx). Each lane is computed with exactly the IEEE operations of the scalar
// code (no fused multiply-add: C++20 ISO mode keeps -ffp-contract=off), so a kernel written with
// D4 in the same operation order as its scalar form gives the same bits lane by lane.
// Comparisons give an M4 mask (all ones = true); select(m, a, b) picks a where m holds.
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

// Every helper is forced inline, so that a caller compiled for a wider target (the pair kernel's
// AVX2 variant, __attribute__((target("avx2")))) gets them in its own instruction set.
#define RHEO_SIMD_INLINE inline __attribute__((always_inline))

namespace rheo {

using D4 = double __attribute__((vector_size(32)));
using M4 = std::int64_t __attribute__((vector_size(32)));

inline constexpr int kLanes = 4;

RHEO_SIMD_INLINE D4 splat(double v) noexcept { return D4{v, v, v, v}; }

RHEO_SIMD_INLINE D4 select(M4 m, D4 a, D4 b) noexcept {
    const M4 r = (__builtin_bit_cast(M4, a) & m) | (__builtin_bit_cast(M4, b) & ~m);
    return __builtin_bit_cast(D4, r);
}

// |a| (clears the sign bit: exact, as std::fabs).
RHEO_SIMD_INLINE D4 abs4(D4 a) noexcept {
    const M4 r = __builtin_bit_cast(M4, a) & M4{INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX};
    return __builtin_bit_cast(D4, r);
}

// Correctly rounded square root per lane (as std::sqrt).
RHEO_SIMD_INLINE D4 sqrt4(D4 a) noexcept {
#if defined(__AVX__)
    return __builtin_bit_cast(D4, _mm256_sqrt_pd(__builtin_bit_cast(__m256d, a)));
#elif defined(__SSE2__)
    const __m128d lo = _mm_sqrt_pd(_mm_set_pd(a[1], a[0]));
    const __m128d hi = _mm_sqrt_pd(_mm_set_pd(a[3], a[2]));
    return D4{lo[0], lo[1], hi[0], hi[1]};
#else
    return D4{std::sqrt(a[0]), std::sqrt(a[1]), std::sqrt(a[2]), std::sqrt(a[3])};
#endif
}

// Mask from four booleans.
RHEO_SIMD_INLINE M4 mask4(bool a, bool b, bool c, bool d) noexcept {
    return M4{-std::int64_t{a}, -std::int64_t{b}, -std::int64_t{c}, -std::int64_t{d}};
}

// Three D4 components: four 3-vectors, lane by lane.
struct V4 {
    D4 x, y, z;
};

RHEO_SIMD_INLINE V4 operator+(const V4& a, const V4& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
RHEO_SIMD_INLINE V4 operator-(const V4& a, const V4& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
RHEO_SIMD_INLINE V4 operator*(D4 s, const V4& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
RHEO_SIMD_INLINE D4 dot(const V4& a, const V4& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
RHEO_SIMD_INLINE V4 cross(const V4& a, const V4& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
RHEO_SIMD_INLINE V4 reject(const V4& a, const V4& n) noexcept { return a - dot(a, n) * n; }
// Lane l of v set to (x, y, z), and read back.
RHEO_SIMD_INLINE void set_lane(V4& v, int l, double x, double y, double z) noexcept {
    v.x[l] = x;
    v.y[l] = y;
    v.z[l] = z;
}
RHEO_SIMD_INLINE void get_lane(const V4& v, int l, double* xyz) noexcept {
    xyz[0] = v.x[l];
    xyz[1] = v.y[l];
    xyz[2] = v.z[l];
}
RHEO_SIMD_INLINE V4 select(M4 m, const V4& a, const V4& b) noexcept {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

// Four lanes read at once: lane l = a[idx[l]] (four scalar loads combined in registers, no gather
// instruction), and the three columns of a structure-of-arrays 3-vector the same way. Building
// the whole value instead of setting it lane by lane (set_lane) lets the compiler keep it in
// registers: in the pair batches that was 30 % of the four-lane loading's instructions
// (docs/performance.md, 2026-12-25).
RHEO_SIMD_INLINE D4 gather4(const double* a, const int idx[kLanes]) noexcept {
    return D4{a[idx[0]], a[idx[1]], a[idx[2]], a[idx[3]]};
}
RHEO_SIMD_INLINE V4 gather4(const double* x, const double* y, const double* z, const int idx[kLanes]) noexcept {
    return {gather4(x, idx), gather4(y, idx), gather4(z, idx)};
}
// Lane l = (row[l][first], row[l][first + 1], row[l][first + 2]): a 3-vector per lane from
// per-lane records (a contact's history slots).
RHEO_SIMD_INLINE V4 gather_rows(const double* const row[kLanes], int first) noexcept {
    return {D4{row[0][first], row[1][first], row[2][first], row[3][first]},
            D4{row[0][first + 1], row[1][first + 1], row[2][first + 1], row[3][first + 1]},
            D4{row[0][first + 2], row[1][first + 2], row[2][first + 2], row[3][first + 2]}};
}

}  // namespace rheo
