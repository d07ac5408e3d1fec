// spatial_sort.cpp: see spatial_sort.h.
#include "collide/spatial_sort.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "collide/neighbor_list.h"
#include "state/particle_arrays.h"

namespace rheo {

namespace {

constexpr int kMortonBits = 10;  // per axis: 1024 levels over the longest side of the bed
constexpr int kMaxHistory = SortScratch::kMaxHistory;

// The 10 low bits of v spread to every third bit (bit b goes to bit 3b).
std::uint64_t spread_bits(std::uint64_t v) {
    v &= 0x3ff;
    v = (v | (v << 16)) & 0x030000ffULL;
    v = (v | (v << 8)) & 0x0300f00fULL;
    v = (v | (v << 4)) & 0x030c30c3ULL;
    v = (v | (v << 2)) & 0x09249249ULL;
    return v;
}

// s.sort.key[i] = Morton code of particle i (cubic cells over the bounding box) << 32 | i.
void morton_keys(State& s) {
    double lo[3], hi[3];
    particle_bounds(s, lo, hi);
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
    const double levels = static_cast<double>(1 << kMortonBits);
    const double inv = levels / extent;
    auto level = [&](double v, int d) {  // clamped in double first: NaN or a far position is an edge level
        const double q = std::floor((v - lo[d]) * inv);
        return q >= 0.0 ? static_cast<std::uint64_t>(std::min(q, levels - 1.0)) : std::uint64_t{0};
    };
    for (int i = 0; i < s.n; ++i) {
        const std::uint64_t code = spread_bits(level(s.x[i], 0)) |
                                   (spread_bits(level(s.y[i], 1)) << 1) |
                                   (spread_bits(level(s.z[i], 2)) << 2);
        s.sort.key[i] = (code << 32) | static_cast<std::uint64_t>(i);
    }
}

// v[p-th block] <- v[order[p]-th block] for every particle p, through the byte scratch.
template <class T>
void permute_blocks(std::vector<T>& v, int n, const std::vector<int>& order,
                    std::vector<unsigned char>& scratch) {
    if (v.empty()) return;
    const std::size_t bytes = v.size() / static_cast<std::size_t>(n) * sizeof(T);
    const auto* src = reinterpret_cast<const unsigned char*>(v.data());
    for (int p = 0; p < n; ++p)
        std::memcpy(scratch.data() + p * bytes, src + static_cast<std::size_t>(order[p]) * bytes,
                    bytes);
    std::memcpy(v.data(), scratch.data(), bytes * static_cast<std::size_t>(n));
}

// Re-maps the current neighbour list (rows, partners, history) to the new particle indices:
// each pair goes to the row of its smaller new index, its history mirrored if the pair turned
// round; rows are then sorted by partner. Uses the list's back buffers as the target.
void remap_pairs(const Model& m, State& s) {
    NeighborList& nl = s.nbr;
    if (nl.builds == 0) return;
    const int n = s.n;
    const int stride = m.history_stride;
    const std::vector<int>& inv = s.sort.inv;
    const double* sign = m.history_mirror.data();

    std::fill(nl.row_count.begin(), nl.row_count.begin() + n, 0);
    for (int o = 0; o < n; ++o)
        for (std::int64_t k = nl.start[o]; k < nl.start[o + 1]; ++k)
            ++nl.row_count[std::min(inv[o], inv[nl.j[k]])];
    nl.start_old[0] = 0;
    for (int r = 0; r < n; ++r) nl.start_old[r + 1] = nl.start_old[r] + nl.row_count[r];
    for (int r = 0; r < n; ++r) nl.row_count[r] = nl.start_old[r];  // fill cursors

    for (int o = 0; o < n; ++o)
        for (std::int64_t k = nl.start[o]; k < nl.start[o + 1]; ++k) {
            const int a = inv[o], b = inv[nl.j[k]];
            const std::int64_t pos = nl.row_count[std::min(a, b)]++;
            nl.j_old[pos] = std::max(a, b);
            const double* h = nl.hist.data() + k * stride;
            double* d = nl.hist_old.data() + pos * stride;
            for (int q = 0; q < stride; ++q) d[q] = a < b ? h[q] : sign[q] * h[q];
        }

    // Rows by ascending partner (insertion sort: rows are short), history moving along.
    double carry[kMaxHistory];
    for (int r = 0; r < n; ++r) {
        const std::int64_t begin = nl.start_old[r], end = nl.start_old[r + 1];
        for (std::int64_t e = begin + 1; e < end; ++e) {
            const int jj = nl.j_old[e];
            if (nl.j_old[e - 1] <= jj) continue;
            std::copy_n(nl.hist_old.data() + e * stride, stride, carry);
            std::int64_t f = e;
            for (; f > begin && nl.j_old[f - 1] > jj; --f) {
                nl.j_old[f] = nl.j_old[f - 1];
                std::copy_n(nl.hist_old.data() + (f - 1) * stride, stride,
                            nl.hist_old.data() + f * stride);
            }
            nl.j_old[f] = jj;
            std::copy_n(carry, stride, nl.hist_old.data() + f * stride);
        }
    }
    std::swap(nl.start, nl.start_old);
    std::swap(nl.j, nl.j_old);
    std::swap(nl.hist, nl.hist_old);
}

}  // namespace

bool spatial_sort_due(const Model& m, const State& s) {
    if (!spatial_sort_enabled(m, s.n) || s.sort.key.size() != static_cast<std::size_t>(s.n))
        return false;
    return s.nbr.builds == 0 || (s.step > 0 && s.step % m.sort_interval == 0);
}

void spatial_sort(const Model& m, State& s) {
    const int n = s.n;
    SortScratch& sc = s.sort;
    morton_keys(s);
    std::sort(sc.key.begin(), sc.key.begin() + n);
    for (int p = 0; p < n; ++p) {
        sc.order[p] = static_cast<int>(sc.key[p] & 0xffffffffULL);
        sc.inv[sc.order[p]] = p;
    }
    for_each_particle_array(s, [&](const char*, auto& v) { permute_blocks(v, n, sc.order, sc.block); });
    for (int& i : s.clumps.member) i = sc.inv[i];
    remap_pairs(m, s);
    std::fill(s.mesh.cache_count.begin(), s.mesh.cache_count.end(), -1);
    ++sc.sorts;
}

}  // namespace rheo
