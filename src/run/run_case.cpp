// run_case.cpp: see run_case.h.
#include "run/run_case.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/vtk_writer.h"
#include "measure/probes.h"
#include "model/model.h"
#include "rheo_version.h"
#include "state/state.h"
#include "step/step.h"

namespace rheo {

std::atomic<bool> g_stop_requested{false};

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

struct Loaded {
    LoadedConfig config;
    CompiledCase compiled;
};

Loaded load_and_compile(const std::string& path, const std::vector<std::string>& overrides,
                        int threads_override) {
    Loaded l;
    l.config = load_config_file(path, overrides);
    if (threads_override >= 0) {
        l.config.config.run.threads = threads_override;
        l.config.resolved["run"]["threads"] = threads_override;
    }
    l.compiled = compile(l.config.config);
    return l;
}

// One row of series.csv: window-averaged wall loads, instantaneous energies and counts.
class SeriesWriter {
public:
    SeriesWriter(const std::string& path, const Model& m)
        : out_(path), walls_(m.walls.size()), bodies_(m.meshes.size()) {
        auto& os = out_.stream();
        os << "time_s,kinetic_energy_J,rotational_energy_J,pair_contacts,wall_contacts,"
              "max_overlap_ratio,bed_top_m";
        for (const Wall& w : m.walls)
            os << fmt::format(",{0}_Fx_N,{0}_Fy_N,{0}_Fz_N", w.name);
        for (const MeshBody& b : m.meshes)
            os << fmt::format(",{0}_height_m,{0}_Fx_N,{0}_Fy_N,{0}_Fz_N,{0}_Tx_Nm,{0}_Ty_Nm,"
                              "{0}_Tz_Nm,{0}_F_axial_N,{0}_T_resist_Nm,{0}_power_W,{0}_work_J,"
                              "{0}_ft4_energy_J,{0}_contacts", b.name);
        os << "\n";
        sum_.assign(walls_, Vec3{});
        body_sum_.assign(bodies_, BodySum{});
    }
    void accumulate(const State& s) {
        wall_loads(s, tmp_);
        for (std::size_t w = 0; w < walls_; ++w) sum_[w] += tmp_[w];
        for (std::size_t b = 0; b < bodies_; ++b) {
            const MeshBodyState& bs = s.bodies[b];
            BodySum& a = body_sum_[b];
            a.force += bs.force;
            a.torque += bs.torque;
            a.f_axial += bs.f_axial;
            a.t_resist += bs.t_resist;
            a.power += bs.power;
        }
        ++count_;
    }
    void row(const State& s) {
        const EnergySample e = kinetic_energy(s);
        auto& os = out_.stream();
        os << fmt::format("{:.9g},{:.9g},{:.9g},{},{},{:.6g},{:.9g}", s.time, e.translational,
                          e.rotational, pair_contacts(s), wall_contacts(s),
                          s.diag.max_overlap_ratio, bed_top(s));
        const double inv = count_ ? 1.0 / count_ : 0.0;
        for (std::size_t w = 0; w < walls_; ++w)
            os << fmt::format(",{:.9g},{:.9g},{:.9g}", sum_[w].x * inv, sum_[w].y * inv,
                              sum_[w].z * inv);
        for (std::size_t b = 0; b < bodies_; ++b) {
            const MeshBodyState& bs = s.bodies[b];
            const BodySum& a = body_sum_[b];
            os << fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
                              "{:.9g},{:.9g},{:.9g},{}", bs.origin.z, a.force.x * inv,
                              a.force.y * inv, a.force.z * inv, a.torque.x * inv, a.torque.y * inv,
                              a.torque.z * inv, a.f_axial * inv, a.t_resist * inv, a.power * inv,
                              bs.work, bs.ft4_energy, bs.contacts);
        }
        os << "\n";
        sum_.assign(walls_, Vec3{});
        body_sum_.assign(bodies_, BodySum{});
        count_ = 0;
    }
    void commit() { out_.commit(); }

private:
    struct BodySum {
        Vec3 force, torque;
        double f_axial = 0, t_resist = 0, power = 0;
    };
    AtomicOutput out_;
    std::size_t walls_, bodies_;
    std::vector<Vec3> sum_, tmp_;
    std::vector<BodySum> body_sum_;
    std::int64_t count_ = 0;
};

void write_manifest(const fs::path& dir, json& manifest) {
    write_file_atomic((dir / "manifest.json").string(), manifest.dump(2) + "\n");
}

}  // namespace

int validate_case(const std::string& case_path, const std::vector<std::string>& overrides) {
    try {
        Loaded l = load_and_compile(case_path, overrides, -1);
        const Model& m = l.compiled.model;
        for (const auto& w : l.compiled.warnings) std::cerr << "warning: " << w << "\n";
        std::cout << fmt::format(
            "{}: valid. {} particles, {} walls, {} materials; dt = {:.4g} s ({:.3f} T_R), {} steps; "
            "contact: hertz + {} + cohesion {} + rolling {}\n",
            case_path, l.compiled.particles.size(), m.walls.size(), m.n_materials, m.dt,
            m.dt / m.rayleigh_time, m.steps, model_name(kTangentialNames, m.models.tangential),
            model_name(kCohesionNames, m.models.cohesion), model_name(kRollingNames, m.models.rolling));
        return kExitOk;
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
    }
}

int run_case(const RunOptions& opt) {
    Loaded l;
    try {
        l = load_and_compile(opt.case_path, opt.overrides, opt.threads);
        if (l.compiled.model.steps <= 0)
            throw InputError(fmt::format("{}: nothing to run: set run.duration (s) or run.steps",
                                         opt.case_path));
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
    }
    const Model& m = l.compiled.model;
    for (const auto& w : l.compiled.warnings) std::cerr << "warning: " << w << "\n";
    const int threads = m.threads > 0 ? m.threads : omp_get_max_threads();
    omp_set_num_threads(threads);

    const fs::path dir(opt.out_dir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        std::cerr << fmt::format("error: cannot create the output directory {}: {}\n", opt.out_dir,
                                 ec.message());
        return kExitBadInput;
    }
    fs::remove(dir / "summary.json", ec);  // an old summary must never describe this run

    json manifest;
    manifest["program"] = "rheodem";
    manifest["version"] = RHEO_VERSION;
    manifest["git_revision"] = RHEO_GIT_REV;
    manifest["case_file"] = fs::absolute(opt.case_path).string();
    manifest["overrides"] = opt.overrides;
    manifest["seed"] = m.seed;
    manifest["threads"] = threads;
    manifest["dt_s"] = m.dt;
    manifest["rayleigh_time_s"] = m.rayleigh_time;
    manifest["steps"] = m.steps;
    manifest["particles"] = l.compiled.particles.size();
    manifest["start_time"] = utc_now();
    manifest["end_time"] = nullptr;
    manifest["status"] = "running";
    manifest["config"] = l.config.resolved;
    write_manifest(dir, manifest);

    const auto wall_t0 = std::chrono::steady_clock::now();
    State s = make_state(m, l.compiled.particles);

    const double duration = m.steps * m.dt;
    const double row_dt = m.output.series_interval > 0 ? m.output.series_interval : duration / 200.0;
    const std::int64_t row_every = std::max<std::int64_t>(1, std::llround(row_dt / m.dt));
    const std::int64_t vtk_every =
        m.output.vtk_interval > 0 ? std::max<std::int64_t>(1, std::llround(m.output.vtk_interval / m.dt)) : 0;
    std::vector<std::pair<double, std::string>> frames;
    std::vector<std::vector<std::pair<double, std::string>>> mesh_frames(m.meshes.size());
    if (vtk_every) fs::create_directories(dir / "vtk");
    auto write_frame = [&]() {
        const std::string name = fmt::format("particles_{:06d}.vtp", frames.size());
        write_particles_vtp((dir / "vtk" / name).string(), s, m.output.vtk_binary);
        frames.emplace_back(s.time, "vtk/" + name);
        write_pvd((dir / "particles.pvd").string(), frames);
        for (std::size_t b = 0; b < m.meshes.size(); ++b) {
            const std::string mesh_name =
                fmt::format("{}_{:06d}.vtp", m.meshes[b].name, frames.size() - 1);
            write_mesh_vtp((dir / "vtk" / mesh_name).string(), m.meshes[b], s.bodies[b],
                           m.output.vtk_binary);
            mesh_frames[b].emplace_back(s.time, "vtk/" + mesh_name);
            write_pvd((dir / (m.meshes[b].name + ".pvd")).string(), mesh_frames[b]);
        }
    };

    SeriesWriter series((dir / "series.csv").string(), m);
    series.accumulate(s);
    series.row(s);
    if (vtk_every) write_frame();

    auto last_print = wall_t0;
    bool interrupted = false;
    for (std::int64_t k = 0; k < m.steps; ++k) {
        step(m, s);
        if (s.diag.failed) break;
        series.accumulate(s);
        if (s.step % row_every == 0 || k + 1 == m.steps) series.row(s);
        if (vtk_every && s.step % vtk_every == 0) write_frame();
        if (g_stop_requested.load(std::memory_order_relaxed)) {
            interrupted = true;
            break;
        }
        if (!opt.quiet && (k & 255) == 0) {
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - last_print).count() > 5.0) {
                last_print = now;
                const double el = std::chrono::duration<double>(now - wall_t0).count();
                const double frac = static_cast<double>(k + 1) / m.steps;
                std::cerr << fmt::format("  {:5.1f}%  t = {:.4g} s  step {}/{}  elapsed {:.0f} s  "
                                         "ETA {:.0f} s\n", 100 * frac, s.time, k + 1, m.steps, el,
                                         el / frac - el);
            }
        }
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_t0).count();
    series.commit();
    manifest["end_time"] = utc_now();
    manifest["wall_time_s"] = wall_s;
    manifest["steps_done"] = s.step;

    if (s.diag.failed) {
        manifest["status"] = "failed";
        manifest["failure"] = s.diag.failure;
        write_particles_vtp((dir / "failure_snapshot.vtp").string(), s, m.output.vtk_binary);
        write_manifest(dir, manifest);
        std::cerr << "error: " << s.diag.failure << "\n"
                  << fmt::format("  diagnostic snapshot: {}\n", (dir / "failure_snapshot.vtp").string());
        return kExitNumerical;
    }
    if (interrupted) {
        manifest["status"] = "interrupted";
        write_manifest(dir, manifest);
        std::cerr << fmt::format("interrupted at step {} (t = {:.6g} s); partial series in {}\n",
                                 s.step, s.time, (dir / "series.csv").string());
        return kExitInterrupted;
    }

    const EnergySample e = kinetic_energy(s);
    json summary;
    summary["status"] = "complete";
    summary["particles"] = s.n;
    summary["steps"] = s.step;
    summary["simulated_time_s"] = s.time;
    summary["dt_s"] = m.dt;
    summary["kinetic_energy_J"] = e.translational;
    summary["rotational_energy_J"] = e.rotational;
    summary["pair_contacts"] = pair_contacts(s);
    summary["wall_contacts"] = wall_contacts(s);
    summary["bed_top_m"] = s.n ? bed_top(s) : 0.0;
    double mass = 0;
    for (int i = 0; i < s.n; ++i) mass += s.mass[i];
    summary["particle_mass_kg"] = mass;
    summary["neighbor_builds"] = s.nbr.builds;
    summary["wall_time_s"] = wall_s;
    summary["particle_steps_per_s"] = wall_s > 0 ? s.n * static_cast<double>(s.step) / wall_s : 0.0;
    for (std::size_t b = 0; b < m.meshes.size(); ++b) {
        const MeshBodyState& bs = s.bodies[b];
        summary["bodies"][m.meshes[b].name] = {{"work_J", bs.work}, {"ft4_energy_J", bs.ft4_energy},
                                                {"final_height_m", bs.origin.z},
                                                {"tip_radius_m", m.meshes[b].tip_radius}};
    }
    summary["profile_s"] = {{"neighbor", s.profile.neighbor}, {"pair_forces", s.profile.pair_forces},
                            {"wall_forces", s.profile.wall_forces},
                            {"mesh_forces", s.profile.mesh_forces},
                            {"kinematics", s.profile.kinematics}, {"gather", s.profile.gather},
                            {"integrate", s.profile.integrate}, {"checks", s.profile.checks},
                            {"step_total", s.profile.total}};
    write_file_atomic((dir / "summary.json").string(), summary.dump(2) + "\n");
    manifest["status"] = "complete";
    write_manifest(dir, manifest);
    if (!opt.quiet)
        std::cout << fmt::format(
            "done: {} particles, {} steps ({:.4g} s simulated) in {:.1f} s wall, {:.3g} "
            "particle-steps/s; kinetic energy {:.4g} J. Outputs in {}\n",
            s.n, s.step, s.time, wall_s, summary["particle_steps_per_s"].get<double>(),
            e.translational, dir.string());
    return kExitOk;
}

}  // namespace rheo
