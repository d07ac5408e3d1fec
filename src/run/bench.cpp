// bench.cpp: see bench.h.
#include "run/bench.h"

#include <omp.h>
#include <sys/resource.h>

#include <array>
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

constexpr std::int64_t kWindowSteps = 10000;
constexpr double kWindowDepth = 0.010;  // [m]

// FNV-1a, 64 bit: names the cache directory after the case text.
std::string text_hash(const std::string& text) {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return fmt::format("{:016x}", h);
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s.append(x).append("\n");
    return s;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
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

// The stages of the step, in the order printed (Profile fields).
struct Stage {
    const char* name;
    double Profile::*field;
};
constexpr std::array<Stage, 8> kStages = {{{"neighbour build", &Profile::neighbor},
                                           {"pair forces", &Profile::pair_forces},
                                           {"wall forces", &Profile::wall_forces},
                                           {"mesh contacts", &Profile::mesh_forces},
                                           {"force gather", &Profile::gather},
                                           {"integration", &Profile::integrate},
                                           {"kinematics", &Profile::kinematics},
                                           {"measurement", &Profile::checks}}};

Profile minus(const Profile& a, const Profile& b) {
    Profile d;
    for (const Stage& st : kStages) d.*st.field = a.*st.field - b.*st.field;
    d.total = a.total - b.total;
    return d;
}

// Peak resident memory of this process [bytes] (getrusage; Linux reports kB).
double peak_rss_bytes() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return 1024.0 * static_cast<double>(ru.ru_maxrss);
}

// CPU time of this process so far [s], all threads, user + system (getrusage): on a shared
// machine the time the timed part actually ran, whatever the load.
double process_cpu_s() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const auto sec = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    return sec(ru.ru_utime) + sec(ru.ru_stime);
}

// One timed stretch (the window, or a third of the whole test), from counters read after it.
struct Part {
    std::string name;
    double from_height = 0, to_height = 0;  // [m] tip above the floor
    std::int64_t steps = 0, builds = 0;
    double wall = 0;
    Profile profile;
    double cpu = 0;  // [s] process CPU time (all threads)
};

nlohmann::ordered_json part_json(const Part& p, int n) {
    nlohmann::ordered_json j;
    j["name"] = p.name;
    j["from_height_mm"] = 1e3 * p.from_height;
    j["to_height_mm"] = 1e3 * p.to_height;
    j["steps"] = p.steps;
    j["wall_s"] = p.wall;
    j["particle_steps_per_s"] = p.wall > 0 ? static_cast<double>(p.steps) * n / p.wall : 0.0;
    j["cpu_s"] = p.cpu;
    j["particle_steps_per_cpu_s"] = p.cpu > 0 ? static_cast<double>(p.steps) * n / p.cpu : 0.0;
    j["neighbour_builds"] = p.builds;
    j["stages_s"] = profile_json(p.profile);
    return j;
}

// The lines after the stage table, common to both modes; fills `j` with the same figures.
void tail_lines(const Model& m, const State& s, std::int64_t steps, double wall, double cpu, std::size_t mem0,
                std::size_t mem1, nlohmann::ordered_json& j, std::ostream& out) {
    out << fmt::format("pair list at the end: {} entries, {} touching; {} wall contacts\n",
                       s.nbr.start[s.n], pair_contacts(s), wall_contacts(s));
    out << fmt::format("spatial sorts: {} (neighbor.sort_interval = {})\n", s.sort.sorts, m.sort_interval);
    out << fmt::format("pair kernel: {} (run.simd = {})\n", pair_kernel_name(m), m.simd);
    j["pair_list_entries"] = s.nbr.start[s.n];
    j["pair_contacts"] = pair_contacts(s);
    j["wall_contacts"] = wall_contacts(s);
    j["spatial_sorts"] = s.sort.sorts;
    j["pair_kernel"] = pair_kernel_name(m);
    if (s.team.threads > 1 && s.team.since_made > 0) {
        // The force-to-checks part of the step, per thread, over the steps since the split
        // was last made (step/team_balance.h).
        const TeamSplit& ts = s.team;
        const double k = 1e6 / static_cast<double>(ts.since_made);
        out << fmt::format("threads (us/step over the last {} steps: own rows / other threads' rows / "
                           "waiting; rows owned):", ts.since_made);
        nlohmann::ordered_json tj = nlohmann::ordered_json::array();
        for (int t = 0; t < ts.threads; ++t) {
            const double* v = ts.busy.data() + static_cast<std::size_t>(t) * TeamSplit::kStride;
            const auto rows = ts.first[static_cast<std::size_t>(t) + 1] - ts.first[static_cast<std::size_t>(t)];
            out << fmt::format(" {}: {:.1f} / {:.1f} / {:.1f}; {}", t, k * v[TeamSplit::kOwnTotal],
                               k * v[TeamSplit::kHelpTotal], k * v[TeamSplit::kWaitTotal], rows);
            tj.push_back({{"own_us_per_step", k * v[TeamSplit::kOwnTotal]},
                          {"other_rows_us_per_step", k * v[TeamSplit::kHelpTotal]},
                          {"waiting_us_per_step", k * v[TeamSplit::kWaitTotal]},
                          {"rows", rows}});
        }
        out << "\n";
        j["threads_detail"] = {{"over_steps", ts.since_made}, {"per_thread", tj}};
    }
    const double rss = peak_rss_bytes();
    out << fmt::format("memory: {:.0f} bytes per particle at the start, {:.0f} at the end ({}); "
                       "process peak {:.1f} MB ({:.0f} bytes per particle)\n",
                       static_cast<double>(mem0) / s.n, static_cast<double>(mem1) / s.n,
                       mem1 == mem0 ? "no growth" : "GREW", 1e-6 * rss, rss / s.n);
    j["memory"] = {{"state_bytes_per_particle_start", static_cast<double>(mem0) / s.n},
                   {"state_bytes_per_particle_end", static_cast<double>(mem1) / s.n},
                   {"grew", mem1 != mem0},
                   {"peak_rss_bytes", rss},
                   {"peak_rss_bytes_per_particle", rss / s.n}};
    const std::string sum = state_checksum(s);
    j["checksum"] = sum;
    j["wall_s"] = wall;
    j["cpu_s"] = cpu;
    const double ps = wall > 0 ? static_cast<double>(steps) * s.n / wall : 0.0;
    j["particle_steps_per_s"] = ps;
    out << fmt::format("state checksum: {}\n", sum);
    out << fmt::format("cpu_s: {:.3f} (process CPU time of the timed part, all threads)\n", cpu);
    out << fmt::format("wall_s: {:.3f}\n", wall);
    out << fmt::format("particle_steps_per_s: {:.0f}\n", ps);
}

struct Prepared {
    fs::path dir, settled;
    bool ran = false;  // this process prepared something (its peak memory includes it)
};

// The timed window (the bench before issue 24).
int run_window(const BenchOptions& o, const Config& cfg, const std::vector<std::string>& blade_sets,
               Prepared& prep, nlohmann::ordered_json& j, std::ostream& out) {
    const std::int64_t steps = o.steps > 0 ? o.steps : kWindowSteps;
    const double depth = o.approach_depth >= 0 ? o.approach_depth : kWindowDepth;
    const double floor_z = cfg.vessel_floor_z, vessel_r = 0.5 * cfg.vessel_diameter;
    const TestHelix helix = first_test_helix(cfg);
    const fs::path& dir = prep.dir;
    // The approach (cached per depth and blade; the default's files keep their old names).
    const std::string key = blade_sets.empty() && depth == kWindowDepth
                                ? ""
                                : "-" + text_hash(fmt::format("{:.17g}\n", depth) + joined(blade_sets));
    const fs::path start = dir / ("start_bed" + key + ".csv"), pose = dir / ("start_pose" + key + ".json");
    const std::vector<std::string> approach_sets = concat(o.case_overrides, blade_sets);
    if (!fs::exists(start) || !fs::exists(pose)) {
        prep.ran = true;
        const CaseOnBed cb = compile_with_bed(o.case_path, prep.settled.string(), approach_sets);
        const CompiledCase& cc = cb.compiled;
        const Model& m = cc.model;
        const int b = blade_index(m, o.case_path);
        State probe = make_state(m, cc.particles);
        const double top = bed_top(probe, floor_z, vessel_r);
        constexpr double kFast = 10.0, kGap = 5e-4;
        const double v_fast = kFast * helix.tip_speed * std::tan(std::fabs(helix.angle_deg * M_PI / 180.0));
        const auto n = static_cast<std::int64_t>(std::llround((depth + kGap) / v_fast / m.dt));
        State s = make_state(m, cc.particles, drives_with(m, b, descent(m, b, top + kGap, 0.0, helix, kFast, n)));
        compute_initial_forces(m, s);
        if (!o.quiet) std::cerr << fmt::format("bench: driving the blade {:.1f} mm into the bed ({} steps)\n",
                                               depth * 1e3, n);
        const RunLoop::End end = BenchLoop(m, dir).run(s, n);
        if (say_failure(s, out)) return kExitNumerical;
        if (end == RunLoop::End::interrupted) return kExitInterrupted;
        write_bed_file(start.string(), m, s);
        const nlohmann::json pj = {{"tip_z_m", s.bodies[b].origin.z}, {"theta_rad", s.bodies[b].theta},
                                   {"bed_top_m", top}};
        write_file_atomic(pose.string(), pj.dump(2) + "\n");
    }

    nlohmann::json pj;
    std::ifstream(pose) >> pj;
    const double z0 = pj["tip_z_m"].get<double>(), th0 = pj["theta_rad"].get<double>();
    const CaseOnBed cb = compile_with_bed(o.case_path, start.string(), concat(approach_sets, o.window_overrides));
    const CompiledCase& cc = cb.compiled;
    const Model& m = cc.model;
    const int b = blade_index(m, o.case_path);
    const Motion drive = descent(m, b, z0, th0, helix, 1.0, steps);
    if (!o.liggghts_dir.empty())
        write_liggghts_inputs(o.liggghts_dir, cb.config, m, cc.particles, b, drive, steps);
    State s = make_state(m, cc.particles, drives_with(m, b, drive));
    compute_initial_forces(m, s);
    s.profile = Profile{};
    const std::int64_t builds0 = s.nbr.builds;
    const std::size_t mem0 = state_bytes(s);
    BenchLoop loop(m, dir);
    const double c0 = process_cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    const RunLoop::End end = loop.run(s, steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = process_cpu_s() - c0;
    if (say_failure(s, out)) return kExitNumerical;
    if (end == RunLoop::End::interrupted) return kExitInterrupted;
    const std::size_t mem1 = state_bytes(s);

    const Profile& p = s.profile;
    const double ns = static_cast<double>(steps);
    out << fmt::format("rheodem bench: {}, {} particles, {} thread(s), {} steps of dt {:g} s\n",
                       o.case_path, s.n, omp_get_max_threads(), steps, m.dt);
    out << fmt::format("blade: tip {:.2f} -> {:.2f} mm above the floor, {:.2f} rad turned, {} "
                       "blade contacts at the end\n", (z0 - floor_z) * 1e3,
                       (s.bodies[b].origin.z - floor_z) * 1e3, s.bodies[b].theta - th0,
                       s.bodies[b].contacts);
    out << fmt::format("{:<18}{:>12}{:>8}\n", "stage", "us/step", "share");
    for (const Stage& st : kStages) {
        const double t = p.*st.field;
        out << fmt::format("{:<18}{:>12.2f}{:>7.1f}%\n", st.name, 1e6 * t / ns, p.total > 0 ? 100 * t / p.total : 0.0);
    }
    out << fmt::format("{:<18}{:>12.2f}\n", "step total", 1e6 * p.total / ns);
    const std::int64_t builds = s.nbr.builds - builds0;
    out << fmt::format("neighbour builds: {} ({:.1f} steps per build)\n", builds,
                       builds > 0 ? ns / static_cast<double>(builds) : ns);
    Part w{"window", z0 - floor_z, s.bodies[b].origin.z - floor_z, steps, builds, wall, p, cpu};
    j["mode"] = "window";
    j["particles"] = s.n;
    j["triangles"] = m.meshes[static_cast<std::size_t>(b)].mesh.triangles.size();
    j["dt_s"] = m.dt;
    j["steps"] = steps;
    j["depth_m"] = depth;
    j["timed"] = part_json(w, s.n);
    j["blade_contacts_end"] = s.bodies[b].contacts;
    tail_lines(m, s, steps, wall, cpu, mem0, mem1, j, out);
    return mem1 == mem0 ? kExitOk : kExitNumerical;
}

// The whole downward test, timed per third.
int run_whole(const BenchOptions& o, const std::vector<std::string>& blade_sets, Prepared& prep,
              nlohmann::ordered_json& j, std::ostream& out) {
    const CaseOnBed cb = compile_with_bed(o.case_path, prep.settled.string(),
                                          concat(concat(o.case_overrides, blade_sets), o.window_overrides));
    const CompiledCase& cc = cb.compiled;
    const Model& m = cc.model;
    const int b = blade_index(m, o.case_path);
    const TestTraverse tt = first_test_traverse(cb.config, m, cc.particles, b, o.case_path);
    const std::int64_t n = tt.steps;
    // The thirds' boundaries (iterations done at each); heights at those.
    const std::array<std::int64_t, 4> at = {0, (n + 1) / 3, (2 * n + 1) / 3, n};
    const auto height = [&](std::int64_t k) { return tt.start_height - k * m.dt * tt.axial_speed; };
    if (!o.liggghts_dir.empty()) {
        const std::string extra = fmt::format(
            "variable out_every equal {}\nvariable n_top equal {}\nvariable n_middle equal {}\n"
            "variable n_bottom equal {}\n", o.liggghts_every, at[1] - at[0], at[2] - at[1], at[3] - at[2]);
        write_liggghts_inputs(o.liggghts_dir, cb.config, m, cc.particles, b, tt.drive, n, extra);
    }
    State s = make_state(m, cc.particles, drives_with(m, b, tt.drive));
    compute_initial_forces(m, s);
    s.profile = Profile{};
    const std::size_t mem0 = state_bytes(s);
    BenchLoop loop(m, prep.dir);
    const char* names[3] = {"top", "middle", "bottom"};
    std::array<Part, 3> parts;
    const auto t0 = std::chrono::steady_clock::now();
    auto tp = t0;
    double cp = process_cpu_s();
    for (int k = 0; k < 3; ++k) {
        const Profile p0 = s.profile;
        const std::int64_t b0 = s.nbr.builds;
        const RunLoop::End end = loop.run(s, at[k + 1] - at[k]);
        const auto t1 = std::chrono::steady_clock::now();
        const double c1 = process_cpu_s();
        if (say_failure(s, out)) return kExitNumerical;
        if (end == RunLoop::End::interrupted) return kExitInterrupted;
        parts[k] = {names[k], height(at[k]), height(at[k + 1]), at[k + 1] - at[k], s.nbr.builds - b0,
                    std::chrono::duration<double>(t1 - tp).count(), minus(s.profile, p0), c1 - cp};
        tp = t1;
        cp = c1;
    }
    const double wall = std::chrono::duration<double>(tp - t0).count();
    const std::size_t mem1 = state_bytes(s);
    std::int64_t builds = 0;
    double cpu = 0;
    for (const Part& p : parts) builds += p.builds, cpu += p.cpu;
    const Part whole{"whole", tt.start_height, tt.stop_height, n, builds, wall, s.profile, cpu};

    const Profile& p = s.profile;
    const double ns = static_cast<double>(n);
    const MeshBody& body = m.meshes[static_cast<std::size_t>(b)];
    out << fmt::format("rheodem bench (whole test): {}, {} particles, {} thread(s), {} steps of dt {:g} s\n",
                       o.case_path, s.n, omp_get_max_threads(), n, m.dt);
    out << fmt::format("blade: {} ({} triangles); tip {:.2f} -> {:.2f} mm above the floor (bed top {:.2f} mm), "
                       "{:.2f} rad turned, {} blade contacts at the end\n",
                       o.blade_stl.empty() ? "the case's" : o.blade_stl, body.mesh.triangles.size(),
                       1e3 * tt.start_height, 1e3 * tt.stop_height, 1e3 * tt.bed_top,
                       s.bodies[b].theta - tt.drive.theta0, s.bodies[b].contacts);
    out << fmt::format("{:<18}{:>10}{:>10}{:>8}{:>10}{:>10}{:>10}\n", "stage (s)", "whole", "us/step", "share",
                       "top", "middle", "bottom");
    const auto row = [&](const char* name, double Profile::*f) {
        const double t = f ? p.*f : p.total;
        out << fmt::format("{:<18}{:>10.3f}{:>10.2f}{:>7.1f}%{:>10.3f}{:>10.3f}{:>10.3f}\n", name, t, 1e6 * t / ns,
                           p.total > 0 ? 100 * t / p.total : 0.0, f ? parts[0].profile.*f : parts[0].profile.total,
                           f ? parts[1].profile.*f : parts[1].profile.total,
                           f ? parts[2].profile.*f : parts[2].profile.total);
    };
    for (const Stage& st : kStages) row(st.name, st.field);
    row("step total", nullptr);
    out << fmt::format("{:<18}{:>10.3f}{:>18}{:>10.3f}{:>10.3f}{:>10.3f}\n", "wall", wall, "", parts[0].wall,
                       parts[1].wall, parts[2].wall);
    out << fmt::format("{:<18}{:>10}{:>18}{:>10}{:>10}{:>10}\n", "neighbour builds", builds, "", parts[0].builds,
                       parts[1].builds, parts[2].builds);
    const auto pss = [&](const Part& q) { return q.wall > 0 ? static_cast<double>(q.steps) * s.n / q.wall : 0.0; };
    out << fmt::format("{:<18}{:>10.3g}{:>18}{:>10.3g}{:>10.3g}{:>10.3g}\n", "particle-steps/s", pss(whole), "",
                       pss(parts[0]), pss(parts[1]), pss(parts[2]));
    out << fmt::format("thirds (tip above the floor, mm): top {:.2f}-{:.2f}, middle {:.2f}-{:.2f}, bottom {:.2f}-{:.2f}\n",
                       1e3 * parts[0].from_height, 1e3 * parts[0].to_height, 1e3 * parts[1].from_height,
                       1e3 * parts[1].to_height, 1e3 * parts[2].from_height, 1e3 * parts[2].to_height);
    j["mode"] = "whole";
    j["particles"] = s.n;
    j["triangles"] = body.mesh.triangles.size();
    j["dt_s"] = m.dt;
    j["steps"] = n;
    j["bed_top_mm"] = 1e3 * tt.bed_top;
    j["start_height_mm"] = 1e3 * tt.start_height;
    j["stop_height_mm"] = 1e3 * tt.stop_height;
    j["timed"] = part_json(whole, s.n);
    j["thirds"] = nlohmann::ordered_json::array();
    for (const Part& q : parts) j["thirds"].push_back(part_json(q, s.n));
    j["blade_contacts_end"] = s.bodies[b].contacts;
    tail_lines(m, s, n, wall, cpu, mem0, mem1, j, out);
    return mem1 == mem0 ? kExitOk : kExitNumerical;
}

}  // namespace

int run_bench(const BenchOptions& o, std::ostream& out) {
    if (!o.window && o.steps > 0)
        throw InputError(fmt::format("bench: --steps {} is an option of --window (the whole test runs "
                                     "from the start height to the stop height)", o.steps));
    if (!o.window && o.approach_depth >= 0)
        throw InputError(fmt::format("bench: --depth {:g} is an option of --window", o.approach_depth));
    const std::string text = read_input_file(o.case_path, "bench case");
    const LoadedConfig lc = load_config_file(o.case_path, o.case_overrides);
    const Config& cfg = lc.config;
    std::vector<std::string> blade_sets;
    if (!o.blade_stl.empty()) {
        if (!fs::is_regular_file(o.blade_stl))
            throw InputError(fmt::format("bench: --blade {}: no such file (an STL file of the blade)", o.blade_stl));
        blade_sets = {"blade.preset=stl", "blade.stl=" + fs::absolute(o.blade_stl).string(),
                      fmt::format("blade.scale={:.17g}", o.blade_scale)};
    }
    // The timed part's overrides are checked now, before minutes of preparation.
    load_config_file(o.case_path, concat(concat(o.case_overrides, blade_sets), o.window_overrides));
    if (cfg.vessel_diameter <= 0)
        throw InputError(fmt::format("{}: a bench case needs a [vessel] preset", o.case_path));
    const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
    omp_set_num_threads(threads);
    // The cache key: the case text (alone, as before issue 24, without --case-set).
    const std::string key = o.case_overrides.empty() ? text : text + "\n--case-set\n" + joined(o.case_overrides);
    Prepared prep;
    prep.dir = fs::path(o.cache_dir) / (fs::path(o.case_path).stem().string() + "-" + text_hash(key));
    fs::create_directories(prep.dir);
    prep.settled = prep.dir / "bed_settled.csv";
    if (!fs::exists(prep.settled)) {
        prep.ran = true;
        if (!o.quiet) std::cerr << "bench: preparing the settled bed in " << prep.dir.string() << "\n";
        settle_bed(cfg, prep.dir, o.quiet);
    }
    nlohmann::ordered_json j;
    j["case"] = o.case_path;
    j["case_overrides"] = o.case_overrides;
    j["timed_overrides"] = o.window_overrides;
    j["blade_stl"] = o.blade_stl.empty() ? "" : fs::absolute(o.blade_stl).string();
    j["threads"] = threads;
    const int code = o.window ? run_window(o, cfg, blade_sets, prep, j, out) : run_whole(o, blade_sets, prep, j, out);
    if (code == kExitInterrupted || (code != kExitOk && !j.contains("memory"))) return code;
    j["prepared_here"] = prep.ran;
    j["exit_code"] = code;
    if (!o.json_path.empty()) write_file_atomic(o.json_path, j.dump(2) + "\n");
    return code;
}

}  // namespace rheo
