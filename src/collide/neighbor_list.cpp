// neighbor_list.cpp: see neighbor_list.h.
#include "collide/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "state/team_rows.h"

namespace rheo {

void particle_bounds(const State& s, double lo[3], double hi[3]) {
    for (int d = 0; d < 3; ++d) {
        lo[d] = INFINITY;
        hi[d] = -INFINITY;
    }
    for (int i = 0; i < s.n; ++i) {
        lo[0] = std::min(lo[0], s.x[i]); hi[0] = std::max(hi[0], s.x[i]);
        lo[1] = std::min(lo[1], s.y[i]); hi[1] = std::max(hi[1], s.y[i]);
        lo[2] = std::min(lo[2], s.z[i]); hi[2] = std::max(hi[2], s.z[i]);
    }
}

void flag_stale_neighbor_list(const Model& m, const State& s, int& stale) {
    bool moved = s.nbr.builds == 0;
    const double lim2 = 0.25 * m.skin * m.skin;
    const Rows rows = team_rows(s);
    const double *x = s.x.data(), *y = s.y.data(), *z = s.z.data();
    const double *x0 = s.nbr.x0.data(), *y0 = s.nbr.y0.data(), *z0 = s.nbr.z0.data();
    for (int i = rows.begin; i < rows.end; ++i) {
        const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
        moved |= dx * dx + dy * dy + dz * dz > lim2;
    }
    if (moved) {
#pragma omp atomic write
        stale = 1;
    }
}

namespace {

// A build that cannot complete (one thread): the run stops with `why` in s.diag, and the
// previous list is left in place.
void abandon_build(State& s, std::string why) {
    NeighborList& nl = s.nbr;
    s.diag.failed = true;
    s.diag.fail_step = s.step;
    s.diag.failure = std::move(why);
    std::swap(nl.start, nl.start_old);
    std::swap(nl.j, nl.j_old);
    std::swap(nl.hist, nl.hist_old);
    nl.overflowed = true;
}

// The cell of coordinate v on an axis of `n` cells from `lo`, in [0, n): computed in double and
// clamped before the conversion, so a position far outside the grid or not a number (the
// checks stage reports it after this step) gives an edge cell, never an out-of-range index.
int cell_of(double v, double lo, double inv, int n) {
    const double q = (v - lo) * inv;
    if (!(q >= 0.0)) return 0;  // also NaN
    return q < static_cast<double>(n) ? static_cast<int>(q) : n - 1;
}

// Bins particles into a uniform grid by counting sort. Cells are at least `cell` wide; the grid
// is coarsened (in double, before any conversion to int) until the cells fit max_cells. Returns
// false, with a message in `why`, if the particles' bounding box is not finite (no grid can hold
// it); the grid is then left as it was.
bool bin_particles(State& s, double cell, std::string& why) {
    CellGrid& g = s.grid;
    double lo[3], hi[3];
    particle_bounds(s, lo, hi);
    for (int d = 0; d < 3; ++d)
        if (s.n > 0 && !std::isfinite(hi[d] - lo[d])) {
            why = fmt::format("the particles' bounding box along axis {} ({} .. {} m) is not finite: no cell "
                              "grid can hold it", "xyz"[d], lo[d], hi[d]);
            return false;
        }
    if (s.n == 0)
        for (int d = 0; d < 3; ++d) lo[d] = hi[d] = 0.0;
    auto dims = [&](double c, int d) { return std::floor((hi[d] - lo[d]) / c) + 1.0; };
    if (!(cell > 0.0) || !std::isfinite(cell)) cell = 1.0;
    while (dims(cell, 0) * dims(cell, 1) * dims(cell, 2) > static_cast<double>(g.max_cells)) cell *= 1.5;
    g.cell = cell;
    g.origin = {lo[0], lo[1], lo[2]};
    g.nx = static_cast<int>(dims(cell, 0));  // each <= max_cells, which fits an int
    g.ny = static_cast<int>(dims(cell, 1));
    g.nz = static_cast<int>(dims(cell, 2));
    const std::int64_t cells = static_cast<std::int64_t>(g.nx) * g.ny * g.nz;
    std::fill(g.cell_start.begin(), g.cell_start.begin() + cells + 1, 0);
    const double inv = 1.0 / cell;
    for (int i = 0; i < s.n; ++i) {
        const int cx = cell_of(s.x[i], lo[0], inv, g.nx);
        const int cy = cell_of(s.y[i], lo[1], inv, g.ny);
        const int cz = cell_of(s.z[i], lo[2], inv, g.nz);
        const std::int64_t c = (static_cast<std::int64_t>(cz) * g.ny + cy) * g.nx + cx;
        g.particle_cell[i] = c;
        ++g.cell_start[c + 1];
    }
    for (std::int64_t c = 0; c < cells; ++c) g.cell_start[c + 1] += g.cell_start[c];
    // Fill in particle order so each cell lists its particles by ascending index.
    for (std::int64_t c = cells; c > 0; --c) g.cell_start[c] = g.cell_start[c - 1];
    g.cell_start[0] = 0;
    for (int i = 0; i < s.n; ++i) g.cell_particles[g.cell_start[g.particle_cell[i] + 1]++] = i;
    return true;
}

// Visits every j > i within the cutoff of i (surfaces closer than `reach`).
template <class F>
void for_each_near(const State& s, int i, double reach, F&& f) {
    const CellGrid& g = s.grid;
    const std::int64_t c = g.particle_cell[i];
    const int cx = static_cast<int>(c % g.nx);
    const int cy = static_cast<int>((c / g.nx) % g.ny);
    const int cz = static_cast<int>(c / (static_cast<std::int64_t>(g.nx) * g.ny));
    for (int z = std::max(0, cz - 1); z <= std::min(g.nz - 1, cz + 1); ++z)
        for (int y = std::max(0, cy - 1); y <= std::min(g.ny - 1, cy + 1); ++y)
            for (int x = std::max(0, cx - 1); x <= std::min(g.nx - 1, cx + 1); ++x) {
                const std::int64_t cc = (static_cast<std::int64_t>(z) * g.ny + y) * g.nx + x;
                for (std::int64_t k = g.cell_start[cc]; k < g.cell_start[cc + 1]; ++k) {
                    const int j = g.cell_particles[k];
                    if (j <= i) continue;
                    if (s.body[i] >= 0 && s.body[i] == s.body[j]) continue;  // same clump
                    const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j], dz = s.z[i] - s.z[j];
                    const double cut = s.radius[i] + s.radius[j] + reach;
                    if (dx * dx + dy * dy + dz * dz < cut * cut) f(j);
                }
            }
}

}  // namespace

void build_neighbor_list(const Model& m, State& s) {
    NeighborList& nl = s.nbr;
    const int n = s.n;
    const int stride = m.history_stride;
    const double reach = m.skin + m.interaction_range;

    const bool have_old = nl.builds > 0;
#pragma omp single
    {
        nl.overflowed = false;
        // Keep the old list for the history carry-over.
        std::swap(nl.start, nl.start_old);
        std::swap(nl.j, nl.j_old);
        std::swap(nl.hist, nl.hist_old);
        double r_max = 0;
        for (int i = 0; i < n; ++i) r_max = std::max(r_max, s.radius[i]);
        std::string why;
        if (!bin_particles(s, std::max(2.0 * r_max + reach, 1e-12), why)) {
            abandon_build(s, "neighbour list: " + why);
        }
    }
    if (nl.overflowed) return;  // every thread sees it after the single's barrier

#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
        std::int64_t count = 0;
        for_each_near(s, i, reach, [&](int) { ++count; });
        nl.row_count[i] = count;
    }
#pragma omp single
    {
        nl.start[0] = 0;
        for (int i = 0; i < n; ++i) nl.start[i + 1] = nl.start[i] + nl.row_count[i];
        if (nl.start[n] > nl.capacity) {
            abandon_build(s, fmt::format(
                "the neighbour list needs {} entries but has capacity {} ({} per particle): raise "
                "neighbor.capacity_per_particle (the bed is denser or more polydisperse than the "
                "capacity assumes)", nl.start[n], nl.capacity, m.capacity_per_particle));
        }
    }
    if (nl.overflowed) return;  // every thread sees it after the single's barrier

#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
        std::int64_t k = nl.start[i];
        for_each_near(s, i, reach, [&](int j) { nl.j[k++] = j; });
        std::sort(nl.j.begin() + nl.start[i], nl.j.begin() + nl.start[i + 1]);
        // Carry history by merging the sorted old and new rows.
        double* h_new = nl.hist.data() + nl.start[i] * stride;
        std::fill(h_new, h_new + (nl.start[i + 1] - nl.start[i]) * stride, 0.0);
        if (have_old && stride > 0) {
            std::int64_t a = nl.start_old[i], a_end = nl.start_old[i + 1];
            for (std::int64_t b = nl.start[i]; b < nl.start[i + 1] && a < a_end; ++b) {
                while (a < a_end && nl.j_old[a] < nl.j[b]) ++a;
                if (a < a_end && nl.j_old[a] == nl.j[b])
                    std::copy_n(nl.hist_old.data() + a * stride, stride,
                                nl.hist.data() + b * stride);
            }
        }
        nl.x0[i] = s.x[i];
        nl.y0[i] = s.y[i];
        nl.z0[i] = s.z[i];
    }

    // Transposed index, filled in entry order (deterministic).
#pragma omp single
    {
        std::fill(nl.rev_start.begin(), nl.rev_start.begin() + n + 1, 0);
        const std::int64_t total = nl.start[n];
        for (std::int64_t k = 0; k < total; ++k) ++nl.rev_start[nl.j[k] + 1];
        for (int i = 0; i < n; ++i) nl.rev_start[i + 1] += nl.rev_start[i];
        for (int i = 0; i < n; ++i) nl.row_count[i] = nl.rev_start[i];
        for (std::int64_t k = 0; k < total; ++k) nl.rev_entry[nl.row_count[nl.j[k]]++] = k;
        ++nl.builds;
    }
}

}  // namespace rheo
