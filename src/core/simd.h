// simd.h: W doubles as one value (W = 4 or 8 lanes), for kernels that evaluate W contacts at once.
//
// DoubleLanes<W> is a GCC/Clang vector of W doubles (D4, D8): +, -, *, / and comparisons act lane
// by lane, and the compiler maps them to the SIMD of the function they are compiled into (two SSE2
// halves on plain x86-64, one AVX register in a target("avx2") function, one 512-bit register in
// a target("avx512f") one). Each lane is computed with exactly the IEEE operations of the scalar
// code (no fused multiply-add: C++20 ISO mode keeps -ffp-contract=off), so a kernel written once
// with these types, in the same operation order as its scalar form, gives the same bits lane by
// lane at either width. Comparisons give a MaskLanes<W> (M4, M8: all ones = true);
// select(m, a, b) picks a where m holds. VecLanes<W> (V4, V8) is W 3-vectors.
//
// The eight-lane types are meant for code compiled for AVX-512F (dynamics/contact_batches.h's
// AVX-512 entry points, RHEO_AVX512_TARGET): sqrt_lanes(D8) is the instruction itself.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <utility>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

// Every helper is forced inline, so that a caller compiled for a wider target (the pair kernel's
// AVX2 and AVX-512 variants, __attribute__((target(...)))) gets them in its own instruction set.
#define RHEO_SIMD_INLINE inline __attribute__((always_inline))

// The eight-lane kernels exist with GCC only: Clang rejects 64-byte vector values in functions
// without AVX-512 even where they are always inlined into one with it (the fuzz preset's
// clang++-14 then runs the four-lane kernels).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RHEO_HAVE_AVX512_KERNELS 1
#define RHEO_AVX512_TARGET "avx512f,avx512dq,avx512vl"
#else
#define RHEO_HAVE_AVX512_KERNELS 0
#endif

namespace rheo {

template <int W>
struct SimdTypes;
template <>
struct SimdTypes<4> {
    using D = double __attribute__((vector_size(32)));
    using M = std::int64_t __attribute__((vector_size(32)));
};
template <>
struct SimdTypes<8> {
    using D = double __attribute__((vector_size(64)));
    using M = std::int64_t __attribute__((vector_size(64)));
};

template <int W>
using DoubleLanes = typename SimdTypes<W>::D;
template <int W>
using MaskLanes = typename SimdTypes<W>::M;
using D4 = DoubleLanes<4>;
using M4 = MaskLanes<4>;
using D8 = DoubleLanes<8>;
using M8 = MaskLanes<8>;

// A lane value (D4 or D8), its lane count and its mask type.
template <class D>
concept LaneValue = std::same_as<D, D4> || std::same_as<D, D8>;
template <LaneValue D>
inline constexpr int kLanesOf = static_cast<int>(sizeof(D) / sizeof(double));
template <LaneValue D>
using MaskOf = MaskLanes<kLanesOf<D>>;

template <int W>
RHEO_SIMD_INLINE DoubleLanes<W> splat(double v) noexcept {
    DoubleLanes<W> r;
    for (int l = 0; l < W; ++l) r[l] = v;
    return r;
}

template <LaneValue D>
RHEO_SIMD_INLINE D select(MaskOf<D> m, D a, D b) noexcept {
    const MaskOf<D> r = (__builtin_bit_cast(MaskOf<D>, a) & m) | (__builtin_bit_cast(MaskOf<D>, b) & ~m);
    return __builtin_bit_cast(D, r);
}

// |a| (clears the sign bit: exact, as std::fabs).
template <LaneValue D>
RHEO_SIMD_INLINE D abs_lanes(D a) noexcept {
    const MaskOf<D> r = __builtin_bit_cast(MaskOf<D>, a) & INT64_MAX;
    return __builtin_bit_cast(D, r);
}

// Correctly rounded square root per lane (as std::sqrt; IEEE 754 requires it of the SSE2, AVX
// and AVX-512 instructions alike).
RHEO_SIMD_INLINE D4 sqrt_lanes(D4 a) noexcept {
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

#if RHEO_HAVE_AVX512_KERNELS
// One vsqrtpd on a 512-bit register. Written as an instruction, not as _mm512_sqrt_pd: an
// intrinsic of a wider target cannot be inlined into these helpers, which have none of their
// own (they take the target of the AVX-512 entry point they are inlined into). Only ever
// compiled into such a function.
RHEO_SIMD_INLINE D8 sqrt_lanes(D8 a) noexcept {
    D8 r;
    asm("vsqrtpd %1, %0" : "=v"(r) : "v"(a));
    return r;
}
#endif

// Three lane values: W 3-vectors, lane by lane.
template <int W>
struct VecLanes {
    DoubleLanes<W> x, y, z;
};
using V4 = VecLanes<4>;
using V8 = VecLanes<8>;

template <int W>
RHEO_SIMD_INLINE VecLanes<W> operator+(const VecLanes<W>& a, const VecLanes<W>& b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <int W>
RHEO_SIMD_INLINE VecLanes<W> operator-(const VecLanes<W>& a, const VecLanes<W>& b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <int W>
RHEO_SIMD_INLINE VecLanes<W> operator*(DoubleLanes<W> s, const VecLanes<W>& a) noexcept {
    return {s * a.x, s * a.y, s * a.z};
}
template <int W>
RHEO_SIMD_INLINE DoubleLanes<W> dot(const VecLanes<W>& a, const VecLanes<W>& b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <int W>
RHEO_SIMD_INLINE VecLanes<W> cross(const VecLanes<W>& a, const VecLanes<W>& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <int W>
RHEO_SIMD_INLINE VecLanes<W> reject(const VecLanes<W>& a, const VecLanes<W>& n) noexcept {
    return a - dot(a, n) * n;
}
template <int W>
RHEO_SIMD_INLINE VecLanes<W> zero_lanes() noexcept {
    const DoubleLanes<W> z = splat<W>(0.0);
    return {z, z, z};
}
// Lane l of v set to (x, y, z), and read back.
template <int W>
RHEO_SIMD_INLINE void set_lane(VecLanes<W>& v, int l, double x, double y, double z) noexcept {
    v.x[l] = x;
    v.y[l] = y;
    v.z[l] = z;
}
template <int W>
RHEO_SIMD_INLINE void get_lane(const VecLanes<W>& v, int l, double* xyz) noexcept {
    xyz[0] = v.x[l];
    xyz[1] = v.y[l];
    xyz[2] = v.z[l];
}
template <int W>
RHEO_SIMD_INLINE VecLanes<W> select(MaskLanes<W> m, const VecLanes<W>& a, const VecLanes<W>& b) noexcept {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

// W lanes read at once: lane l = a[idx[l]] (W scalar loads combined in registers, no gather
// instruction), and the three columns of a structure-of-arrays 3-vector the same way. Building
// the whole value instead of setting it lane by lane (set_lane) lets the compiler keep it in
// registers: in the pair batches that was 30 % of the four-lane loading's instructions
// (docs/performance.md, 2026-12-25).
template <int W, std::size_t... L>
RHEO_SIMD_INLINE DoubleLanes<W> gather_at(const double* a, const int* idx, std::index_sequence<L...>) noexcept {
    return DoubleLanes<W>{a[idx[L]]...};
}
template <int W>
RHEO_SIMD_INLINE DoubleLanes<W> gather(const double* a, const int* idx) noexcept {
    return gather_at<W>(a, idx, std::make_index_sequence<W>{});
}
template <int W>
RHEO_SIMD_INLINE VecLanes<W> gather(const double* x, const double* y, const double* z, const int* idx) noexcept {
    return {gather<W>(x, idx), gather<W>(y, idx), gather<W>(z, idx)};
}
// Lane l = (row[l][first], row[l][first + 1], row[l][first + 2]): a 3-vector per lane from
// per-lane records (a contact's history slots).
template <int W, std::size_t... L>
RHEO_SIMD_INLINE DoubleLanes<W> gather_rows_at(double* const* row, int k, std::index_sequence<L...>) noexcept {
    return DoubleLanes<W>{row[L][k]...};
}
template <int W>
RHEO_SIMD_INLINE VecLanes<W> gather_rows(double* const* row, int first) noexcept {
    constexpr auto lanes = std::make_index_sequence<W>{};
    return {gather_rows_at<W>(row, first, lanes), gather_rows_at<W>(row, first + 1, lanes),
            gather_rows_at<W>(row, first + 2, lanes)};
}

}  // namespace rheo
