// bench.cpp: see bench.h.
#include "run/bench.h"

#include <omp.h>

#include <chrono>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "core/error.h"
#include "core/input_file.h"
#include "dynamics/contact_forces.h"
#include "dynamics/mesh_forces.h"
#include "ft4/helix_traverse.h"
#include "run/program_run.h"
#include "io/atomic_file.h"
#include "io/bed_file.h"
#include "measure/probes.h"
#include "run/ft4_case.h"
#include "run/liggghts_export.h"
#include "run/run_loop.h"
#include "state/state_memory.h"
#include "step/initial_forces.h"
#include "step/step.h"

namespace rheo {

namespace {

namespace fs = std::filesystem;

// FNV-1a, 64 bit: names the cache directory after the case text.
std::string text_hash(const std::string& text) {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return fmt::format("{:016x}", h);
}

// The blade's drive: tip height z (absolute), angle theta, on a downward helix from t = 0 for
// `steps` steps, with the axial speed multiplied by `axial_factor`.
Motion descent(const Model& m, int b, double z, double theta, const TestHelix& h, double axial_factor,
               std::int64_t steps) {
    MotionSegment seg = helix_segment(0.0, steps, true, h.tip_speed, h.angle_deg, m.meshes[b].tip_radius,
                                      m.dt, axial_factor).segment;
    seg.label = "bench";
    Motion mo;
    mo.origin0 = {0, 0, z};
    mo.theta0 = theta;
    mo.segments = {seg};
    return mo;
}

// The case's drives with the blade's replaced by `blade`.
std::vector<Motion> drives_with(const Model& m, int b, Motion blade) {
    std::vector<Motion> d = case_drives(m);
    d[static_cast<std::size_t>(b)] = std::move(blade);
    return d;
}

// The bench's steps: the run loop (run/run_loop.h) as a timed run (no series.csv, no
// checkpoints: no per-particle work beside the step); a numerical failure writes its snapshot
// into the cache directory. The run kind has no records of its own.
class BenchLoop final : public RunKind {
public:
    BenchLoop(const Model& m, const fs::path& dir) : m_(m), loop_(m, setup(dir), *this) {}
    // `count` steps of `s`.
    RunLoop::End run(State& s, std::int64_t count) {
        Segment seg;
        seg.model = &m_;
        seg.count = count;
        return loop_.run(s, seg);
    }
    void save(ByteWriter&, std::int64_t) const override {}
    void describe(nlohmann::ordered_json&, std::int64_t) const override {}

private:
    static RunLoopSetup setup(const fs::path& dir) {
        RunLoopSetup su;
        su.dir = dir.string();
        su.kind = "bench";
        su.quiet = true;
        su.timed = true;
        return su;
    }
    const Model& m_;
    RunLoop loop_;
};

// FNV-1a over the bits of positions, velocities and spins: equal bits, equal runs.
std::string state_checksum(const State& s) {
    std::uint64_t h = 1469598103934665603ULL;
    for (const auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.wx, &s.wy, &s.wz})
        for (double d : *v) {
            std::uint64_t u;
            std::memcpy(&u, &d, sizeof u);
            for (int k = 0; k < 8; ++k) {
                h ^= (u >> (8 * k)) & 0xffu;
                h *= 1099511628211ULL;
            }
        }
    return fmt::format("{:016x}", h);
}

bool say_failure(const State& s, std::ostream& out) {
    if (!s.diag.failed) return false;
    out << "error: " << s.diag.failure << "\n";
    return true;
}

void settle_bed(const Config& full, const fs::path& dir, bool quiet) {
    Config c = full;
    std::vector<ProgramStepConfig> keep;
    for (const auto& st : c.program.steps)
        if (st.kind == ProgramStepKind::fill || st.kind == ProgramStepKind::settle) keep.push_back(st);
    c.program.steps = keep;
    const CompiledCase cc = compile(c);
    ProgramRunOptions po;
    po.out_dir = dir.string();
    po.quiet = quiet;
    int code = 0;
    const auto result = run_program(c, cc, po, code);
    if (code != 0)
        throw std::runtime_error(fmt::format("bench preparation (fill + settle) ended '{}'",
                                             result["status"].get<std::string>()));
}

}  // namespace

int run_bench(const BenchOptions& o, std::ostream& out) {
    const std::string text = read_input_file(o.case_path, "bench case");
    const LoadedConfig lc = load_config_file(o.case_path, {});
    const Config& cfg = lc.config;
    // The window's overrides are checked now, before minutes of preparation.
    if (!o.window_overrides.empty()) load_config_file(o.case_path, o.window_overrides);
    if (cfg.vessel_diameter <= 0)
        throw InputError(fmt::format("{}: a bench case needs a [vessel] preset", o.case_path));
    const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
    omp_set_num_threads(threads);
    const fs::path dir = fs::path(o.cache_dir) / (fs::path(o.case_path).stem().string() + "-" + text_hash(text));
    fs::create_directories(dir);
    const double floor_z = cfg.vessel_floor_z, vessel_r = 0.5 * cfg.vessel_diameter;
    const TestHelix helix = first_test_helix(cfg);

    // 1. Settled bed (cached).
    const fs::path settled = dir / "bed_settled.csv";
    if (!fs::exists(settled)) {
        if (!o.quiet) std::cerr << "bench: preparing the settled bed in " << dir.string() << "\n";
        settle_bed(cfg, dir, o.quiet);
    }
    // 2. The blade driven into the bed (cached).
    const fs::path start = dir / "start_bed.csv", pose = dir / "start_pose.json";
    if (!fs::exists(start) || !fs::exists(pose)) {
        const CaseOnBed cb = compile_with_bed(o.case_path, settled.string());
        const CompiledCase& cc = cb.compiled;
        const Model& m = cc.model;
        const int b = blade_index(m, o.case_path);
        State probe = make_state(m, cc.particles);
        const double top = bed_top(probe, floor_z, vessel_r);
        constexpr double kFast = 10.0, kGap = 5e-4;
        const double v_fast = kFast * helix.tip_speed * std::tan(std::fabs(helix.angle_deg * M_PI / 180.0));
        const auto n = static_cast<std::int64_t>(std::llround((o.approach_depth + kGap) / v_fast / m.dt));
        State s = make_state(m, cc.particles, drives_with(m, b, descent(m, b, top + kGap, 0.0, helix, kFast, n)));
        compute_initial_forces(m, s);
        if (!o.quiet) std::cerr << fmt::format("bench: driving the blade {:.1f} mm into the bed ({} steps)\n",
                                               o.approach_depth * 1e3, n);
        const RunLoop::End end = BenchLoop(m, dir).run(s, n);
        if (say_failure(s, out)) return kExitNumerical;
        if (end == RunLoop::End::interrupted) return kExitInterrupted;
        write_bed_file(start.string(), m, s);
        const nlohmann::json pj = {{"tip_z_m", s.bodies[b].origin.z}, {"theta_rad", s.bodies[b].theta},
                                   {"bed_top_m", top}};
        write_file_atomic(pose.string(), pj.dump(2) + "\n");
    }

    // 3. The timed window.
    nlohmann::json pj;
    std::ifstream(pose) >> pj;
    const double z0 = pj["tip_z_m"].get<double>(), th0 = pj["theta_rad"].get<double>();
    const CaseOnBed cb = compile_with_bed(o.case_path, start.string(), o.window_overrides);
    const CompiledCase& cc = cb.compiled;
    const Model& m = cc.model;
    const int b = blade_index(m, o.case_path);
    const Motion drive = descent(m, b, z0, th0, helix, 1.0, o.steps);
    if (!o.liggghts_dir.empty())
        write_liggghts_inputs(o.liggghts_dir, cfg, m, cc.particles, b, drive, o.steps);
    State s = make_state(m, cc.particles, drives_with(m, b, drive));
    compute_initial_forces(m, s);
    s.profile = Profile{};
    const std::int64_t builds0 = s.nbr.builds;
    const std::size_t mem0 = state_bytes(s);
    BenchLoop loop(m, dir);
    const auto t0 = std::chrono::steady_clock::now();
    const RunLoop::End end = loop.run(s, o.steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (say_failure(s, out)) return kExitNumerical;
    if (end == RunLoop::End::interrupted) return kExitInterrupted;
    const std::size_t mem1 = state_bytes(s);

    const Profile& p = s.profile;
    const double ns = static_cast<double>(o.steps);
    out << fmt::format("rheodem bench: {}, {} particles, {} thread(s), {} steps of dt {:g} s\n",
                       o.case_path, s.n, threads, o.steps, m.dt);
    out << fmt::format("blade: tip {:.2f} -> {:.2f} mm above the floor, {:.2f} rad turned, {} "
                       "blade contacts at the end\n", (z0 - floor_z) * 1e3,
                       (s.bodies[b].origin.z - floor_z) * 1e3, s.bodies[b].theta - th0,
                       s.bodies[b].contacts);
    out << fmt::format("{:<18}{:>12}{:>8}\n", "stage", "us/step", "share");
    const std::pair<const char*, double> stages[] = {
        {"neighbour build", p.neighbor}, {"pair forces", p.pair_forces}, {"wall forces", p.wall_forces},
        {"mesh contacts", p.mesh_forces}, {"force gather", p.gather}, {"integration", p.integrate},
        {"kinematics", p.kinematics}, {"measurement", p.checks}};
    for (const auto& [name, t] : stages)
        out << fmt::format("{:<18}{:>12.2f}{:>7.1f}%\n", name, 1e6 * t / ns, p.total > 0 ? 100 * t / p.total : 0.0);
    out << fmt::format("{:<18}{:>12.2f}\n", "step total", 1e6 * p.total / ns);
    const std::int64_t builds = s.nbr.builds - builds0;
    out << fmt::format("neighbour builds: {} ({:.1f} steps per build)\n", builds,
                       builds > 0 ? ns / static_cast<double>(builds) : ns);
    out << fmt::format("pair list at the end: {} entries, {} touching; {} wall contacts\n",
                       s.nbr.start[s.n], pair_contacts(s), wall_contacts(s));
    out << fmt::format("spatial sorts: {} (neighbor.sort_interval = {})\n", s.sort.sorts,
                       m.sort_interval);
    out << fmt::format("pair kernel: {} (run.simd = {})\n", pair_kernel_name(m), m.simd);
    if (s.team.threads > 1 && s.team.since_made > 0) {
        // The force-to-checks part of the step, per thread, over the steps since the split
        // was last made (step/team_balance.h).
        const TeamSplit& ts = s.team;
        const double k = 1e6 / static_cast<double>(ts.since_made);
        out << fmt::format("threads (us/step over the last {} steps: own rows / other threads' rows / "
                           "waiting; rows owned):", ts.since_made);
        for (int t = 0; t < ts.threads; ++t) {
            const double* v = ts.busy.data() + static_cast<std::size_t>(t) * TeamSplit::kStride;
            out << fmt::format(" {}: {:.1f} / {:.1f} / {:.1f}; {}", t, k * v[TeamSplit::kOwnTotal],
                               k * v[TeamSplit::kHelpTotal], k * v[TeamSplit::kWaitTotal],
                               ts.first[static_cast<std::size_t>(t) + 1] - ts.first[static_cast<std::size_t>(t)]);
        }
        out << "\n";
    }
    out << fmt::format("memory: {:.0f} bytes per particle at the start, {:.0f} at the end ({})\n",
                       static_cast<double>(mem0) / s.n, static_cast<double>(mem1) / s.n,
                       mem1 == mem0 ? "no growth" : "GREW");
    out << fmt::format("state checksum: {}\n", state_checksum(s));
    out << fmt::format("wall_s: {:.3f}\n", wall);
    out << fmt::format("particle_steps_per_s: {:.0f}\n", wall > 0 ? ns * s.n / wall : 0.0);
    return mem1 == mem0 ? kExitOk : kExitNumerical;
}

}  // namespace rheo
