// contact_forces.cpp: see contact_forces.h. The batch loops are templates over the contact law
// (dynamics/contact_batches.h); contact/registry.h picks the instantiation for the case's models
// among the built-in combinations, and a combination registered at run time brings its own
// (dynamics/law_kernels.h).
#include "dynamics/contact_forces.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "contact/registry.h"
#include "core/vec3_columns.h"
#include "dynamics/contact_batches.h"
#include "dynamics/law_kernels.h"

namespace rheo {

namespace {

// The lane kernels in order of preference, the default first (docs/performance.md, "The
// eight-lane kernel"): the first one the build, the CPU and RHEO_PAIR_KERNEL allow is used.
constexpr LaneKernel kPreference[kLaneKernels] = {LaneKernel::avx512_x8, LaneKernel::avx512_x4, LaneKernel::avx2_x4};

bool cpu_has(LaneKernel k) {
    static const bool avx2 = __builtin_cpu_supports("avx2");
    static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                               __builtin_cpu_supports("avx512vl");
    return k == LaneKernel::avx2_x4 ? avx2 : avx512;
}

// RHEO_PAIR_KERNEL (unset or empty: no limit): "scalar" runs the scalar kernels, a lane kernel's
// name ("avx2-x4", "avx512-x4", "avx512-x8") that one where the CPU has it, else the next in
// kPreference. For measurements (docs/performance.md): the results are the same bits whichever
// runs. Read once, when the program starts (kKernelLimitRead below): an unknown value stops it
// there with exit code 2, before it has written anything.
struct KernelLimit {
    bool scalar = false;
    int first = 0;  // index into kPreference
};

KernelLimit read_kernel_limit() {
    KernelLimit lim;
    const char* v = std::getenv("RHEO_PAIR_KERNEL");
    if (!v || !*v) return lim;
    const std::string value{v};
    if (value == "scalar") {
        lim.scalar = true;
        return lim;
    }
    for (int p = 0; p < kLaneKernels; ++p) {
        std::string name{lane_kernel_name(kPreference[p])};
        std::replace(name.begin(), name.end(), ' ', '-');
        if (value == name) {
            lim.first = p;
            return lim;
        }
    }
    std::fprintf(stderr,
                 "error: environment variable RHEO_PAIR_KERNEL = '%s': allowed are scalar, avx2-x4, avx512-x4, "
                 "avx512-x8 (or unset: the fastest the CPU has)\n",
                 v);
    std::exit(2);
}

const KernelLimit& kernel_limit() {
    static const KernelLimit lim = read_kernel_limit();
    return lim;
}

[[maybe_unused]] const bool kKernelLimitRead = (kernel_limit(), true);

struct KernelPair {
    BatchFn pair = nullptr;
    BatchFn wall = nullptr;
    const char* name = "scalar";
};

// The first lane form of `lanes` the build, the CPU and RHEO_PAIR_KERNEL allow, else the scalar
// batches `scalar`.
KernelPair choose(const Model& m, const LaneBatches* lanes, KernelPair scalar) {
    const KernelLimit& lim = kernel_limit();
    if (!m.simd || lim.scalar) return scalar;
    for (int p = lim.first; p < kLaneKernels; ++p) {
        const LaneKernel k = kPreference[p];
        const LaneBatches& b = lanes[static_cast<int>(k)];
        if (b.pair && cpu_has(k)) return {b.pair, b.wall, lane_kernel_name(k)};
    }
    return scalar;
}

// The built-in combination's batches, else the registered ones (compile() accepts no other).
KernelPair select(const Model& m) {
    KernelPair k;
    const bool builtin = dispatch_law(m.models, [&](auto tag) {
        using Law = typename decltype(tag)::type;
        static const auto lanes = batches::lane_batches<Law>();
        k = choose(m, lanes.data(), {&batches::pair_batch<Law>, &batches::wall_batch<Law>});
    });
    if (!builtin) {
        const LawKernels& r = *registered_kernels(m.models);
        k = choose(m, r.lanes, {r.pair, r.wall});
    }
    return k;
}

}  // namespace

void compute_pair_forces(const Model& m, State& s, int begin, int end) {
    // Each row is evaluated by one thread, whatever the split: the same bits for any thread count.
    select(m).pair(m, s, begin, end);
}

const char* pair_kernel_name(const Model& m) { return select(m).name; }

void compute_wall_forces(const Model& m, State& s, int begin, int end) {
    std::fill(s.boundary_max_overlap.begin() + begin, s.boundary_max_overlap.begin() + end, 0.0);
    if (s.n_walls == 0) return;
    select(m).wall(m, s, begin, end);
}

void mark_particles_near_walls(const Model& m, State& s) {
    const int nw = s.n_walls;
    const int stride = m.history_stride;
    // A particle moves at most skin/2 between builds (flag_stale_neighbor_list), and the walls
    // do not move: beyond reach + skin now, a wall stays out of reach until the next build.
    const double margin = m.interaction_range + m.skin;
#pragma omp for schedule(static)
    for (int i = 0; i < s.n; ++i) {
        const Vec3 x{s.x[i], s.y[i], s.z[i]};
        const double r = s.radius[i] + margin;
        bool near = false;
        for (int w = 0; w < nw && !near; ++w) {
            const Wall& wall = m.walls[w];
            if (wall.kind == WallKind::plane) {
                near = dot(x - wall.point, wall.normal) < r;
            } else {
                const double ex = x.x - wall.center_x, ey = x.y - wall.center_y;
                const double inner = wall.radius - r;
                near = x.z >= wall.z_min - margin && x.z <= wall.z_max + margin &&
                       (inner <= 0.0 || ex * ex + ey * ey > inner * inner);
            }
        }
        if (!near && s.wall_near[i]) {  // clear its slots, as the wall pass would each step
            const std::size_t first = static_cast<std::size_t>(i) * nw;
            std::fill_n(s.wall_hist.begin() + static_cast<std::ptrdiff_t>(first * stride), nw * stride, 0.0);
            std::fill_n(s.wall_touch.begin() + static_cast<std::ptrdiff_t>(first), nw, 0);
        }
        s.wall_near[i] = near ? 1 : 0;
    }
}

void gather_forces(State& s, int begin, int end) {
    const NeighborList& nl = s.nbr;
    const int nw = s.n_walls;
    for (int i = begin; i < end; ++i) {
        // Weight and own row, summed by the pair pass in entry order (only touching entries
        // carry results: skipping the others leaves every sum as it would be with their zeros
        // added), then the transposed entries, mesh contacts and walls.
        const double* own = s.pair_sum.data() + 6 * static_cast<std::size_t>(i);
        Vec3 f{own[0], own[1], own[2]};
        Vec3 t{own[3], own[4], own[5]};
        for (std::int64_t r = nl.rev_start[i]; r < nl.rev_start[i + 1]; ++r) {
            const std::int64_t k = nl.rev_entry[r];
            if (!nl.touching[k]) continue;
            const double* fk = nl.result_of(k) + NeighborList::kForce;
            const double* tk = nl.result_of(k) + NeighborList::kTorqueJ;
            f -= Vec3{fk[0], fk[1], fk[2]};
            t += Vec3{tk[0], tk[1], tk[2]};
        }
        const MeshContacts& mc = s.mesh;
        for (int c = 0; c < mc.count[i]; ++c) {
            const std::size_t slot = static_cast<std::size_t>(i) * mc.slots + c;
            f += get_vec3(mc.fx, mc.fy, mc.fz, slot);
            t += get_vec3(mc.tx, mc.ty, mc.tz, slot);
        }
        for (int w = 0; w < nw && s.wall_near[i]; ++w) {
            const auto slot = static_cast<std::size_t>(i) * static_cast<std::size_t>(nw) + static_cast<std::size_t>(w);
            if (!s.wall_touch[slot]) continue;
            f += get_vec3(s.wall_fx, s.wall_fy, s.wall_fz, slot);
            t += get_vec3(s.wall_tx, s.wall_ty, s.wall_tz, slot);
        }
        set_vec3(s.fx, s.fy, s.fz, i, f);
        set_vec3(s.tx, s.ty, s.tz, i, t);
    }
}

}  // namespace rheo
