// bench_main.cpp: Google Benchmark micro- and scenario benchmarks (not tests: speed is measured
// here, never asserted). Run: build/release/rheo_bench. Counters: contacts/s for the kernel,
// particle-steps/s and contacts/s for the bed.
#include <benchmark/benchmark.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "contact/registry.h"
#include "mesh/blade.h"
#include "mesh/mesh_grid.h"
#include "mesh/mesh_topology.h"
#include "mesh/radial_profile.h"
#include "mesh/sphere_mesh_contact.h"
#include "core/rng.h"
#include "measure/probes.h"
#include "run/simulation.h"
#include "step/step.h"

using namespace rheo;

namespace {

// A contact kernel alone on a batch of random touching contacts: Hertz + Mindlin history, and the
// FT4 bench's full law (Hertz + history + SJKR + EPSD2).
template <class Law>
void BM_Kernel(benchmark::State& st) {
    constexpr int kN = 4096;
    Rng rng(7);
    std::vector<ContactGeometry> geo(kN);
    for (auto& g : geo) {
        g.n = normalized(Vec3{rng.normal(), rng.normal(), rng.normal()});
        g.overlap = 1e-6 * (1 + rng.uniform());
        g.r_i = g.r_j = 1e-3;
        g.r_eff = 5e-4;
        g.m_i = g.m_j = 1e-5;
        g.m_eff = 5e-6;
        g.v_rel = {rng.normal() * 0.01, rng.normal() * 0.01, rng.normal() * 0.01};
        g.w_i = {rng.normal(), rng.normal(), rng.normal()};
        g.w_j = {rng.normal(), rng.normal(), rng.normal()};
    }
    PairParams p;
    p.y_eff = 1e7;
    p.g_eff = 4e6;
    p.beta = -0.05;
    p.friction = 0.3;
    p.rolling_friction = 0.05;
    p.cohesion_energy_density = 1e5;
    std::vector<double> hist(kN * std::max(1, Law::kHistorySlots), 0.0);
    double sink = 0;
    for (auto _ : st) {
        for (int k = 0; k < kN; ++k) {
            ContactResult r;
            Law::evaluate(p, geo[k], 1e-5, hist.data() + k * Law::kHistorySlots, r);
            sink += r.force.x;
        }
        benchmark::DoNotOptimize(sink);
    }
    st.counters["contacts_per_s"] =
        benchmark::Counter(static_cast<double>(kN) * st.iterations(), benchmark::Counter::kIsRate);
}
using HertzHistory = LawOf<TangentialModel::history, CohesionModel::none, RollingModel::none>;
using Ft4Law = LawOf<TangentialModel::history, CohesionModel::sjkr, RollingModel::epsd2>;
BENCHMARK(BM_Kernel<HertzHistory>)->Name("BM_PairKernel");
BENCHMARK(BM_Kernel<Ft4Law>)->Name("BM_PairKernelSjkrEpsd2");

// The mesh narrow phase of the FT4 blade: random spheres (r = 1 mm) around the 23.5 mm blade,
// radial-profile cull, grid query and sphere-mesh contact (the work of the mesh pass per particle).
void BM_BladeNarrowPhase(benchmark::State& st) {
    const TriangleMesh mesh = generate_blade(ft4_blade_23_5mm());
    const MeshTopology topo = build_mesh_topology(mesh);
    const MeshGrid grid(mesh);
    const RadialProfile prof(mesh, {0, 0, 1}, 5e-4);
    Rng rng(11);
    std::vector<Vec3> c(4096);
    for (auto& p : c) {
        const double rho = 12e-3 * std::sqrt(rng.uniform()), phi = 2 * M_PI * rng.uniform();
        p = {rho * std::cos(phi), rho * std::sin(phi), -1e-3 + 8e-3 * rng.uniform()};
    }
    std::vector<int> cand;
    cand.reserve(mesh.triangles.size());
    std::vector<MeshContact> out(64);
    long contacts = 0;
    for (auto _ : st) {
        for (const Vec3& p : c) {
            if (!prof.may_touch(p, 1e-3)) continue;
            grid.query_sphere(p, 1e-3, cand);
            contacts += collide_sphere_mesh(p, 1e-3, mesh, topo, cand, out);
        }
        benchmark::DoNotOptimize(contacts);
    }
    st.counters["spheres_per_s"] = benchmark::Counter(static_cast<double>(c.size()) * st.iterations(),
                                                      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BladeNarrowPhase);

// A settled bed of 10,000 spheres of 2 mm (Table 1 particle material, mu = 0.5) in a box.
const char* kBed = R"(
[run]
dt = 1e-5
steps = 1
threads = 1
[contact]
tangential = "history"
[pairs.particle-particle]
friction = 0.5
[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 0, 1]
[[walls]]
point = [0, 0, 0]
normal = [1, 0, 0]
[[walls]]
point = [0.05, 0, 0]
normal = [-1, 0, 0]
[[walls]]
point = [0, 0, 0]
normal = [0, 1, 0]
[[walls]]
point = [0, 0.05, 0]
normal = [0, -1, 0]
[particles.lattice]
origin = [0.00125, 0.00125, 0.00125]
count = [20, 20, 25]
spacing = 0.0025
diameter = 0.002
jitter = 0.5
)";

Simulation& settled_bed() {
    static Simulation sim = [] {
        Simulation s = make_simulation_from_toml(kBed);
        s.advance(20000);  // 0.2 s: the lattice collapses and comes to rest
        return s;
    }();
    return sim;
}

void BM_SettledBed10k(benchmark::State& st) {
    omp_set_num_threads(static_cast<int>(st.range(0)));
    Simulation& sim = settled_bed();
    State copy = sim.state;
    constexpr int kSteps = 100;
    for (auto _ : st) {
        for (int k = 0; k < kSteps; ++k) step(sim.model(), copy);
    }
    st.counters["particle_steps_per_s"] = benchmark::Counter(
        static_cast<double>(copy.n) * kSteps * st.iterations(), benchmark::Counter::kIsRate);
    st.counters["contacts_per_s"] = benchmark::Counter(
        static_cast<double>(pair_contacts(copy) + wall_contacts(copy)) * kSteps * st.iterations(),
        benchmark::Counter::kIsRate);
    st.counters["contacts_per_particle"] =
        static_cast<double>(pair_contacts(copy)) / static_cast<double>(copy.n);
}
BENCHMARK(BM_SettledBed10k)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
