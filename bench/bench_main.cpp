// bench_main.cpp: Google Benchmark micro- and scenario benchmarks (not tests: speed is measured
// here, never asserted). Run: build/release/rheo_bench. Counters: contacts/s for the kernel,
// particle-steps/s and contacts/s for the bed.
#include <benchmark/benchmark.h>

#include <omp.h>

#include <vector>

#include "contact/registry.h"
#include "core/rng.h"
#include "measure/probes.h"
#include "run/simulation.h"
#include "step/step.h"

using namespace rheo;

namespace {

// The pair-force kernel alone on a batch of random touching contacts (Hertz + Mindlin history).
void BM_PairKernel(benchmark::State& st) {
    using Law = LawOf<TangentialModel::history, CohesionModel::none, RollingModel::none>;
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
    std::vector<double> hist(kN * Law::kHistorySlots, 0.0);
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
BENCHMARK(BM_PairKernel);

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
