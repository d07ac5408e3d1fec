// run_case.cpp: see run_case.h.
#include "run/run_case.h"

#include <omp.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "core/error.h"
#include "core/stop_flag.h"
#include "io/atomic_file.h"
#include "io/checkpoint.h"
#include "io/run_directory.h"
#include "io/series_writer.h"
#include "io/vtk_series.h"
#include "measure/probes.h"
#include "io/clump_shapes_json.h"
#include "particles/psd_stats.h"
#include "model/model.h"
#include "rheo_version.h"
#include "run/ft4_case.h"
#include "run/memory_check.h"
#include "run/preflight.h"
#include "run/program_run.h"
#include "run/run_loop.h"
#include "state/state.h"
#include "step/initial_forces.h"
#include "step/step.h"

namespace rheo {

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
    MemoryEstimate memory;  // checked against the limit before compile and after it
    Preflight plan;         // what run checks before its first step (run/preflight.h)
};

// The case as read (no compile): its config and resolved keys, the bed and the thread count
// applied as `run` applies them, so that case_hash(resolved) is the hash its checkpoints carry.
LoadedConfig load_case_config(const std::string& path, const std::vector<std::string>& overrides,
                              int threads_override, const std::string& from_bed) {
    LoadedConfig c = load_config_file(path, overrides, !from_bed.empty());
    if (!from_bed.empty()) {
        use_bed(c.config, from_bed);  // the saved bed replaces every particle source of the case
        c.resolved["from_bed"] = fs::absolute(from_bed).string();
    }
    if (threads_override >= 0) {
        c.config.run.threads = threads_override;
        c.resolved["run"]["threads"] = threads_override;
    }
    return c;
}

// Reads, checks the memory the case's counts need, compiles (placing the particles), checks the
// memory of the compiled case (run/memory_check.h).
Loaded load_and_compile(const std::string& path, const std::vector<std::string>& overrides,
                        int threads_override, const std::string& from_bed, std::uint64_t max_memory,
                        bool resume = false) {
    Loaded l;
    l.config = load_case_config(path, overrides, threads_override, from_bed);
    const int threads = l.config.config.run.threads > 0 ? l.config.config.run.threads : omp_get_max_threads();
    check_memory(estimate_config_memory(l.config.config, threads), max_memory, path);
    l.compiled = compile(l.config.config);
    l.plan = preflight(l.config.config, l.compiled);
    l.memory = estimate_run_memory(l.config.config, l.compiled.model, l.compiled.particles, threads, resume);
    check_memory(l.memory, max_memory, path);
    return l;
}

void write_manifest(const fs::path& dir, json& manifest) {
    write_file_atomic((dir / "manifest.json").string(), manifest.dump(2) + "\n");
}

// Driver records of a plain run's checkpoint: the series, the step loop, the VTK frame lists.
using FrameList = std::vector<std::pair<double, std::string>>;
void save_frames(ByteWriter& w, const FrameList& f) {
    w("frames", static_cast<int>(f.size()));
    for (const auto& [t, name] : f) {
        w("frame.time", t);
        w("frame.file", name);
    }
}
void load_frames(ByteReader& r, FrameList& f) {
    int n = 0;
    r("frames", n);
    if (n < 0 || n > 10000000) r.fail(fmt::format("frames = {} is out of range", n));
    f.assign(n, {});
    for (auto& [t, name] : f) {
        r("frame.time", t);
        r("frame.file", name);
    }
}

int run_program_case(const RunOptions& opt, const Loaded& l, const fs::path& dir, json& manifest,
                     std::uint64_t hash, const Checkpoint* resume) {
    ProgramRunOptions po;
    po.out_dir = dir.string();
    po.quiet = opt.quiet;
    po.from_bed = !opt.from_bed.empty();
    po.case_hash = hash;
    po.resume = resume;
    po.on_progress = opt.on_progress;
    int code = kExitOk;
    json result;
    try {
        result = run_program(l.config.config, l.compiled, po, code);
    } catch (const InputError& e) {
        if (resume) {  // a run directory that does not fit its checkpoint: leave it as it was
            std::cerr << "error: " << e.what() << "\n";
            return kExitBadInput;
        }
        manifest["status"] = "failed";
        manifest["failure"] = e.what();
        manifest["end_time"] = utc_now();
        write_manifest(dir, manifest);
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
    }
    manifest["end_time"] = utc_now();
    manifest["status"] = result["status"];
    if (result.contains("failure")) manifest["failure"] = result["failure"];
    if (code != kExitOk) {
        write_manifest(dir, manifest);
        if (code == kExitNumerical)
            std::cerr << "error: " << result["failure"].get<std::string>() << "\n"
                      << fmt::format("  diagnostic snapshot: {} and {}\n",
                                     (dir / "failure_snapshot.vtp").string(),
                                     (dir / "failure_state.ckpt").string());
        else
            std::cerr << "interrupted; partial series and traverses in " << dir.string()
                      << "; continue with: rheodem run --resume " << dir.string() << "\n";
        return code;
    }
    write_file_atomic((dir / "summary.json").string(), result.dump(2) + "\n");
    manifest["wall_time_s"] = result["wall_time_s"];
    manifest["steps"] = result["steps"];
    write_manifest(dir, manifest);
    if (!opt.quiet) {
        std::cout << fmt::format("done: FT4 program '{}', {} particles, bed {:.2f} mm, {:.1f} s wall\n",
                                 result["program_preset"].get<std::string>(), result["particles"].get<int>(),
                                 result["bed_height_mm"].get<double>(), result["wall_time_s"].get<double>());
        for (const auto& t : result["traverses"])
            if (t["kind"] == "test")
                std::cout << fmt::format("  test {:2d}: {} at {:g} mm/s, {:+g} deg, {:.2f} -> {:.2f} mm: "
                                         "flow energy {:.3f} mJ (work integral {:.3f} mJ)\n",
                                         t["test_number"].get<int>(), t["direction"].get<std::string>(),
                                         t["tip_speed_mm_per_s"].get<double>(),
                                         t["helix_angle_deg"].get<double>(),
                                         t["start_height_mm"].get<double>(),
                                         t["stop_height_mm"].get<double>(), t["energy_mJ"].get<double>(),
                                         t["work_mJ"].get<double>());
        for (const char* k : {"flow_energy_mJ", "bfe_mJ", "si", "fri", "se_mJ_per_g", "cbd_g_per_mL"})
            if (result.contains(k) && result[k].is_number())
                std::cout << fmt::format("  {} = {:.4g}\n", k, result[k].get<double>());
            else if (result.contains(k))  // null after an overload (docs/ft4.md section 10)
                std::cout << fmt::format("  {} = null: {}\n", k, result["index_notes"][k].get<std::string>());
        // The FT4 modules' headline responses (docs/ft4.md section 12).
        for (const char* k : {"compressibility_pct_at_15kPa", "cohesion_kPa", "ffc", "angle_internal_friction_deg",
                              "wall_friction_angle_deg"})
            if (result.contains(k) && result[k].is_number())
                std::cout << fmt::format("  {} = {:.4g}\n", k, result[k].get<double>());
        std::cout << "  outputs: " << dir.string() << " (summary.json, traverse_NN.csv, series.csv)\n";
    }
    return kExitOk;
}

}  // namespace

int validate_case(const std::string& case_path, const std::vector<std::string>& overrides,
                  const std::string& from_bed, bool print_resolved, std::uint64_t max_memory) {
    try {
        const Loaded l = load_and_compile(case_path, overrides, -1, from_bed, max_memory);
        const Model& m = l.compiled.model;
        for (const auto& w : l.compiled.warnings) std::cerr << "warning: " << w << "\n";
        if (print_resolved) {
            std::cout << l.config.resolved.dump(2) << "\n";
            return kExitOk;
        }
        const ProgramConfig& p = l.config.config.program;
        const std::string steps =
            p.preset == "none"
                ? fmt::format("{} steps", m.steps)
                : fmt::format("FT4 program '{}' ({}; {} traverse{}; at most {} time steps)", p.preset,
                              l.plan.program, l.plan.traverses, l.plan.traverses == 1 ? "" : "s", l.plan.steps);
        std::cout << fmt::format(
            "{}: valid. {} particles, {} clumps, {} walls, {} materials; dt = {:.4g} s ({:.3f} T_R), "
            "{}; contact: hertz + {} + cohesion {} + rolling {}\n",
            case_path, l.compiled.particles.size(), l.compiled.particles.clumps.size(), m.walls.size(), m.n_materials, m.dt,
            m.dt / m.rayleigh_time, steps, model_name(kTangentialNames, m.models.tangential),
            model_name(kCohesionNames, m.models.cohesion), model_name(kRollingNames, m.models.rolling));
        std::cout << "  " << describe_memory(l.memory, max_memory) << "\n";
        for (const ClumpShape& sh : m.clump_shapes)
            std::cout << fmt::format(
                "  clump shape {}: {} spheres (d0 = {:.4g} mm), d_v of the union {:.4g} mm, "
                "sphericity {:.3f} (ideal shape) / {:.3f} (union)\n",
                sh.name, sh.radii.size(), 2e3 * sh.radii[0], 1e3 * sh.d_equivalent,
                sh.sphericity_ideal, sh.sphericity_union);
        return kExitOk;
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
    }
}

json validate_report(const std::string& case_path, const std::vector<std::string>& overrides,
                     const std::string& from_bed, std::uint64_t max_memory) {
    const Loaded l = load_and_compile(case_path, overrides, -1, from_bed, max_memory);
    const Model& m = l.compiled.model;
    const ProgramConfig& p = l.config.config.program;
    json r;
    r["case_file"] = case_path;
    r["particles"] = l.compiled.particles.size();
    r["clumps"] = l.compiled.particles.clumps.size();
    r["walls"] = m.walls.size();
    r["materials"] = m.n_materials;
    r["dt_s"] = m.dt;
    r["dt_per_rayleigh_time"] = m.dt / m.rayleigh_time;
    r["program_preset"] = p.preset;
    if (p.preset == "none") {
        r["steps"] = m.steps;
    } else {
        r["steps"] = l.plan.steps;
        r["program"] = l.plan.program;
        r["traverses"] = l.plan.traverses;
    }
    r["contact"] = {{"tangential", model_name(kTangentialNames, m.models.tangential)},
                    {"cohesion", model_name(kCohesionNames, m.models.cohesion)},
                    {"rolling", model_name(kRollingNames, m.models.rolling)}};
    r["memory_bytes"] = l.memory.total();
    r["memory"] = describe_memory(l.memory, max_memory);
    r["clump_shapes"] = json::array();
    for (const ClumpShape& sh : m.clump_shapes)
        r["clump_shapes"].push_back({{"name", sh.name}, {"spheres", sh.radii.size()}, {"d0_mm", 2e3 * sh.radii[0]},
                                     {"d_v_mm", 1e3 * sh.d_equivalent}, {"sphericity_ideal", sh.sphericity_ideal},
                                     {"sphericity_union", sh.sphericity_union}});
    r["warnings"] = l.compiled.warnings;
    return r;
}

namespace {

// --resume DIR: the options of the run in DIR (its manifest), its manifest and its checkpoint.
struct ResumeInput {
    RunOptions options;
    json manifest;
    Checkpoint checkpoint;
};

ResumeInput read_resume(const RunOptions& opt) {
    const fs::path dir(opt.resume_dir);
    const fs::path mpath = dir / "manifest.json";
    std::ifstream in(mpath);
    if (!in) throw InputError(fmt::format("{}: cannot resume: no manifest.json (not a run directory)",
                                          mpath.string()));
    ResumeInput r;
    try {
        r.manifest = json::parse(in);
        r.options = opt;
        r.options.out_dir = dir.string();
        r.options.case_path = r.manifest.at("case_file").get<std::string>();
        r.options.overrides = r.manifest.at("overrides").get<std::vector<std::string>>();
        r.options.from_bed = r.manifest.value("from_bed", std::string());
    } catch (const json::exception& e) {
        throw InputError(fmt::format("{}: cannot resume: the manifest is not valid ({})", mpath.string(),
                                     e.what()));
    }
    if (r.manifest.value("status", "") == "complete")
        throw InputError(fmt::format("{}: the run is complete; there is nothing to resume", mpath.string()));
    const fs::path ck = dir / "checkpoint.ckpt";
    if (!fs::exists(ck))
        throw InputError(fmt::format("{}: cannot resume: no checkpoint was written (the run stopped "
                                     "before its first checkpoint; start it again)", ck.string()));
    r.checkpoint = read_checkpoint(ck.string());
    return r;
}

int run_plain_case(const RunOptions& opt, const Loaded& l, const fs::path& dir, json& manifest,
                   std::uint64_t hash, const Checkpoint* resume);

// Whether the run whose manifest is `m` was started from opt's case file, --set list and bed.
// Throws json::exception on a manifest without these keys.
bool ran_this_case(const json& m, const RunOptions& opt) {
    const std::string bed = opt.from_bed.empty() ? std::string() : fs::absolute(opt.from_bed).string();
    return m.at("case_file").get<std::string>() == fs::absolute(opt.case_path).string() &&
           m.at("overrides").get<std::vector<std::string>>() == opt.overrides &&
           m.value("from_bed", std::string()) == bed;
}

}  // namespace

bool can_resume(const RunOptions& opt, std::string* why) {
    auto no = [&](const std::string& reason) {
        if (why) *why = reason;
        return false;
    };
    RunOptions probe = opt;
    probe.resume_dir = opt.out_dir;
    try {
        const ResumeInput in = read_resume(probe);
        if (!ran_this_case(in.manifest, opt))
            return no(fmt::format("{}: the run there is of another case file, --set list or bed",
                                  (fs::path(opt.out_dir) / "manifest.json").string()));
        const LoadedConfig c = load_case_config(opt.case_path, opt.overrides, -1, opt.from_bed);
        if (case_hash(c.resolved) != in.checkpoint.case_hash)
            return no(fmt::format("{}: written for another version of {} (case hash {:016x}, now {:016x})",
                                  (fs::path(opt.out_dir) / "checkpoint.ckpt").string(), opt.case_path,
                                  in.checkpoint.case_hash, case_hash(c.resolved)));
    } catch (const std::exception& e) {
        return no(e.what());
    }
    return true;
}

namespace {

// Equal in every key both hold: a key that only one side has was added to (or removed from)
// rheodem between the run and now, with a default that the older run did not know of; taken as
// equal, as scripts/adopt-runs.py does.
bool same_common_keys(const json& a, const json& b) {
    if (!a.is_object() || !b.is_object()) return a == b;
    for (auto it = a.begin(); it != a.end(); ++it)
        if (b.contains(it.key()) && !same_common_keys(it.value(), b.at(it.key()))) return false;
    return true;
}

}  // namespace

bool has_complete_run(const RunOptions& opt, double* wall_time_s) {
    const fs::path dir(opt.out_dir);
    try {
        std::ifstream in(dir / "manifest.json");
        if (!in || !fs::exists(dir / "summary.json")) return false;
        const json m = json::parse(in);
        if (m.value("status", "") != "complete") return false;
        if (!ran_this_case(m, opt)) return false;
        json ran = m.at("config");
        json now = load_case_config(opt.case_path, opt.overrides, -1, opt.from_bed).resolved;
        for (json* c : {&ran, &now})
            if (c->contains("run") && (*c)["run"].is_object()) (*c)["run"].erase("threads");
        if (!same_common_keys(ran, now)) return false;
        if (wall_time_s) *wall_time_s = m.value("wall_time_s", 0.0);
    } catch (const std::exception&) {
        return false;
    }
    return true;
}

namespace {

// A failed write (exit 4): the reason on stderr and in the manifest ("failed"), the temporaries
// of single files removed; the streams' .tmp files (series, open traverse) stay when a
// checkpoint makes the run resumable, for `rheodem run --resume DIR` once there is room again.
int io_failure(const fs::path& dir, json& manifest, const IoError& e) {
    std::cerr << "error: " << e.what() << "\n";
    std::error_code ec;
    const bool resumable = fs::exists(dir / "checkpoint.ckpt", ec);
    const std::vector<std::string> entries = directory_entries(dir.string());
    for (const std::string& rel : entries) {
        const bool stream = rel.size() > 8 && rel.compare(rel.size() - 8, 8, ".csv.tmp") == 0;
        const bool temp = rel.find(".tmp") != std::string::npos && is_run_output(rel, entries);
        if (temp && !(stream && resumable)) fs::remove(dir / rel, ec);
    }
    manifest["status"] = "failed";
    manifest["failure"] = std::string("I/O error: ") + e.what();
    manifest["end_time"] = utc_now();
    try {
        write_manifest(dir, manifest);
    } catch (const IoError& again) {
        std::cerr << "  the manifest could not be marked failed either: " << again.what() << "\n";
    }
    if (resumable)
        std::cerr << "  the last checkpoint is intact: make room and continue with: rheodem run --resume "
                  << dir.string() << "\n";
    return kExitIo;
}

}  // namespace

int run_case(const RunOptions& opt_in) {
    Loaded loaded;
    RunOptions opt = opt_in;
    std::optional<ResumeInput> resume;
    std::uint64_t hash = 0;
    DirectoryLock lock;
    const bool resuming = !opt_in.resume_dir.empty();
    try {
        // An existing directory is locked before anything in it is read (a new one once created);
        // the lock file is created only in a directory this run may write into.
        const std::string target = resuming ? opt_in.resume_dir : opt_in.out_dir;
        std::error_code ec;
        const bool exists = fs::is_directory(target, ec);
        auto take_lock = [&] { lock = DirectoryLock(target, DirectoryLock::Mode::exclusive, "run directory"); };
        if (exists && fs::exists(fs::path(target) / kLockFileName, ec)) take_lock();  // a holder is named first
        if (!resuming) check_new_run_directory(opt.out_dir, opt.overwrite, {opt.case_path, opt.from_bed});
        if (exists && !lock.held() && (!resuming || fs::exists(fs::path(target) / "manifest.json", ec))) take_lock();
        if (resuming) {
            resume = read_resume(opt_in);
            opt = resume->options;
        }
        loaded = load_and_compile(opt.case_path, opt.overrides, opt.threads, opt.from_bed, opt.max_memory, resuming);
        hash = case_hash(loaded.config.resolved);
        if (resume && resume->checkpoint.case_hash != hash)
            throw InputError(fmt::format(
                "{}: cannot resume: the case ({} with its overrides) differs from the one the checkpoint "
                "was written for (case hash {:016x}, checkpoint {:016x}); restore the case file or start "
                "a new run", (fs::path(opt.out_dir) / "checkpoint.ckpt").string(), opt.case_path, hash,
                resume->checkpoint.case_hash));
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
    }
    const Loaded& l = loaded;  // from here on the case and its Model are as compiled
    const Model& m = l.compiled.model;
    for (const auto& w : l.compiled.warnings) std::cerr << "warning: " << w << "\n";
    const int threads = m.threads > 0 ? m.threads : omp_get_max_threads();
    omp_set_num_threads(threads);

    const fs::path dir(opt.out_dir);
    if (!resume) {
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) {
            std::cerr << fmt::format("error: cannot create the output directory {}: {}\n", opt.out_dir,
                                     ec.message());
            return kExitIo;
        }
        try {
            if (!lock.held()) lock = DirectoryLock(dir.string(), DirectoryLock::Mode::exclusive, "run directory");
            // Again, under the lock: another process may have written here since the first look.
            check_new_run_directory(opt.out_dir, opt.overwrite, {opt.case_path, opt.from_bed});
            if (opt.overwrite) {
                const std::vector<std::string> left = clear_run_directory(dir.string());
                if (!left.empty())
                    std::cerr << fmt::format("note: --overwrite left {} in {} (not written by rheodem)\n",
                                             name_list(left), dir.string());
            }
        } catch (const InputError& e) {
            std::cerr << "error: " << e.what() << "\n";
            return kExitBadInput;
        } catch (const IoError& e) {
            std::cerr << "error: " << e.what() << "\n";
            return kExitIo;
        }
    }
    // From here on a signal stops the run cleanly (checkpoint, manifest "interrupted").
    g_stop_cooperative.store(true);

    json manifest;
    try {
    if (resume) {
        manifest = resume->manifest;
        if (manifest.value("program", "") == "rheodem") {  // a run before session 14: the new name
            manifest.erase("program");
            manifest["software"] = "rheodem";
        }
        manifest["status"] = "running";
        manifest["end_time"] = nullptr;
        manifest.erase("failure");
        std::error_code ec;
        fs::remove(dir / "summary.json", ec);  // an old summary must never describe this run
        manifest["threads"] = threads;
        manifest["resumes"].push_back({{"time", utc_now()}, {"from_step", resume->checkpoint.state.step}});
        write_manifest(dir, manifest);
    } else {
    manifest["software"] = "rheodem";
    manifest["version"] = RHEO_VERSION;
    manifest["git_revision"] = RHEO_GIT_REV;
    manifest["case_file"] = fs::absolute(opt.case_path).string();
    manifest["overrides"] = opt.overrides;
    manifest["seed"] = m.seed;
    manifest["threads"] = threads;
    manifest["dt_s"] = m.dt;
    manifest["rayleigh_time_s"] = m.rayleigh_time;
    if (l.config.config.program.preset == "none") {
        manifest["steps"] = m.steps;
    } else {  // a program's steps are known at its end (the settle stops when the bed is still)
        manifest["steps"] = nullptr;
        manifest["steps_upper_bound"] = l.plan.steps;
    }
    manifest["particles"] = l.compiled.particles.size();
    manifest["clumps"] = l.compiled.particles.clumps.size();
    manifest["start_time"] = utc_now();
    manifest["end_time"] = nullptr;
    manifest["status"] = "running";
    manifest["config"] = l.config.resolved;
    if (!opt.from_bed.empty()) manifest["from_bed"] = fs::absolute(opt.from_bed).string();
    write_manifest(dir, manifest);
    }
    const Checkpoint* ck = resume ? &resume->checkpoint : nullptr;

    if (l.config.config.program.preset != "none") return run_program_case(opt, l, dir, manifest, hash, ck);
    try {
        return run_plain_case(opt, l, dir, manifest, hash, ck);
    } catch (const InputError& e) {  // a run directory that does not fit its checkpoint
        std::cerr << "error: " << e.what() << "\n";
        return kExitBadInput;
    }
    } catch (const IoError& e) {
        return io_failure(dir, manifest, e);
    }
}

namespace {

// A plain run: one segment of m.steps steps on the run loop; it records the VTK frame lists
// (io/vtk_series.h), in its checkpoint as the particles' list and each mesh body's.
class PlainRun final : public RunKind {
public:
    PlainRun(const Model& m, const fs::path& dir, const State& s) : m_(m), dir_(dir), s_(s) {
        if (m.output.vtk_interval > 0) vtk_.emplace(m, dir.string());
    }

    void save(ByteWriter& w, std::int64_t) const override {
        save_frames(w, vtk_ ? vtk_->particle_frames() : FrameList{});
        for (std::size_t b = 0; b < m_.meshes.size(); ++b) save_frames(w, vtk_ ? vtk_->mesh_frames(b) : FrameList{});
    }
    void load(ByteReader& r) {
        FrameList particles;
        std::vector<FrameList> meshes(m_.meshes.size());
        load_frames(r, particles);
        for (auto& f : meshes) load_frames(r, f);
        if (vtk_) vtk_->restore(std::move(particles), std::move(meshes), s_.clumps.nb > 0);
    }
    void describe(json& info, std::int64_t) const override { info["time_s"] = s_.time; }
    std::string progress_note(const State& s) const override { return fmt::format("step {}/{}", s.step, m_.steps); }

    // The walls (once) and the particles (clumps, mesh bodies) now, as VTK frames listed in their
    // .pvd files.
    void write_walls() { vtk_->write_walls(); }
    void write_frame() { vtk_->write(s_, s_.time); }

private:
    const Model& m_;
    const fs::path dir_;
    const State& s_;
    std::optional<VtkSeries> vtk_;
};

int run_plain_case(const RunOptions& opt, const Loaded& l, const fs::path& dir, json& manifest,
                   std::uint64_t hash, const Checkpoint* resume) {
    const Model& m = l.compiled.model;
    const std::string ck_path = (dir / "checkpoint.ckpt").string();
    const double duration = m.steps * m.dt;
    const double row_dt = m.output.series_interval > 0 ? m.output.series_interval : duration / 200.0;
    State s;
    PlainRun run(m, dir, s);
    RunLoop loop(m, {dir.string(), hash, "run", "is a plain run", opt.quiet, std::llround(row_dt / m.dt), false,
                     opt.on_progress},
                 run, resume);
    s = resume ? restore_state(m, resume->state, ck_path) : make_state(m, l.compiled.particles);
    if (!resume) compute_initial_forces(m, s);
    const std::int64_t vtk_every =
        m.output.vtk_interval > 0 ? std::max<std::int64_t>(1, std::llround(m.output.vtk_interval / m.dt)) : 0;
    if (resume) {
        run.load(loop.resume_records());
        if (loop.steps() > m.steps) loop.resume_records().fail("the step loop position is outside this case");
    } else {
        loop.series().accumulate(s);
        loop.series().row(s);
        if (vtk_every) {
            run.write_walls();
            run.write_frame();
        }
    }
    Segment seg;
    seg.model = &m;
    seg.first = loop.steps();
    seg.count = m.steps;
    seg.checkpoint_after_last = false;  // the run ends there
    seg.row_after_last = true;
    seg.label = "run";
    seg.after_step = [&](std::int64_t) {
        if (vtk_every && s.step % vtk_every == 0) run.write_frame();
        return true;
    };
    seg.fraction = [&](std::int64_t done) { return static_cast<double>(done) / m.steps; };
    const RunLoop::End end = loop.run(s, seg);
    const double wall_s = loop.wall_seconds();
    loop.series().commit();
    manifest["end_time"] = utc_now();
    manifest["wall_time_s"] = wall_s;
    manifest["steps_done"] = s.step;

    if (end == RunLoop::End::failed) {  // the loop wrote the snapshot
        manifest["status"] = "failed";
        manifest["failure"] = s.diag.failure;
        write_manifest(dir, manifest);
        std::cerr << "error: " << s.diag.failure << "\n"
                  << fmt::format("  diagnostic snapshot: {} and {}\n", (dir / "failure_snapshot.vtp").string(),
                                 (dir / "failure_state.ckpt").string());
        return kExitNumerical;
    }
    if (end == RunLoop::End::interrupted) {
        manifest["status"] = "interrupted";
        write_manifest(dir, manifest);
        std::cerr << fmt::format("interrupted at step {} (t = {:.6g} s); partial series in {}; continue "
                                 "with: rheodem run --resume {}\n", s.step, s.time,
                                 (dir / "series.csv").string(), dir.string());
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
    summary["particle_mass_kg"] = total_mass(s);
    summary["clumps"] = s.clumps.nb;
    summary["psd"] = to_json(psd_stats(particle_diameters(m, s)));
    summary["clump_shapes"] = clump_shapes_json(m);
    summary["neighbor_builds"] = s.nbr.builds;
    summary["wall_time_s"] = wall_s;
    summary["particle_steps_per_s"] = wall_s > 0 ? s.n * static_cast<double>(s.step) / wall_s : 0.0;
    for (std::size_t b = 0; b < m.meshes.size(); ++b) {
        const MeshBodyState& bs = s.bodies[b];
        summary["bodies"][m.meshes[b].name] = {{"work_J", bs.work}, {"ft4_energy_J", bs.ft4_energy},
                                                {"final_height_m", bs.origin.z},
                                                {"tip_radius_m", m.meshes[b].tip_radius}};
    }
    summary["warnings"] = l.compiled.warnings;  // the case's (printed at the start), then the run's
    for (const std::string& w : state_warnings(m, s)) {
        std::cerr << "warning: " << w << "\n";
        summary["warnings"].push_back(w);
    }
    summary["profile_s"] = profile_json(s.profile);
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

}  // namespace

}  // namespace rheo
