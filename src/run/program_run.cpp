// program_run.cpp: see program_run.h.
#include "run/program_run.h"

#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "config/program_presets.h"
#include "contact/models.h"
#include "core/error.h"
#include "core/stop_flag.h"
#include "dynamics/mesh_forces.h"
#include "ft4/helix_traverse.h"
#include "ft4/indices.h"
#include "ft4/overload.h"
#include "ft4/traverse.h"
#include "io/atomic_file.h"
#include "io/bed_file.h"
#include "io/clump_shapes_json.h"
#include "io/vtk_series.h"
#include "measure/probes.h"
#include "model/particle_sources.h"
#include "particles/psd_stats.h"
#include "run/module_steps.h"
#include "run/program_plan.h"
#include "run/settle_forecast.h"
#include "run/run_loop.h"
#include "state/state.h"
#include "step/initial_forces.h"
#include "step/step.h"

namespace rheo {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

struct Stop {};  // thrown inside the runner (never inside a step) to end the program early

// The Model the settle steps: the case's, or (fill.cohesion = false) a copy without cohesion,
// made once per run.
std::optional<Model> fill_model(const Model& full, const Config& c) {
    if (c.fill.cohesion) return std::nullopt;
    Model fill = full;
    for (auto& p : fill.pair_params) without_cohesion(p);
    return fill;
}

// The series row interval of a program: output.series_interval, else 1 ms.
std::int64_t program_row_every(const Config& c, const Model& m) {
    return std::llround((c.output.series_interval > 0 ? c.output.series_interval : 1e-3) / m.dt);
}

bool is_module_preset(const std::string& p) {
    return p == "compressibility" || p == "shear-cell" || p == "wall-friction";
}

class ProgramRunner final : public RunKind, public ModuleHost {
public:
    ProgramRunner(const Config& c, const CompiledCase& cc, const ProgramRunOptions& o)
        : cfg_(c), full_(cc.model), fill_copy_(fill_model(cc.model, c)),
          fill_(fill_copy_ ? *fill_copy_ : cc.model), opt_(o), dir_(o.out_dir),
          loop_(cc.model, {o.out_dir, o.case_hash, "program", "runs an FT4 program", o.quiet,
                           program_row_every(c, cc.model), false, o.on_progress},
                *this, o.resume) {
        for (std::size_t b = 0; b < full_.meshes.size(); ++b)
            if (full_.meshes[b].name == "blade") blade_ = static_cast<int>(b);
        floor_z_ = c.vessel_floor_z;
        vessel_r_ = 0.5 * c.vessel_diameter;
        park_z_ = floor_z_ + 0.01;
        for (double z = 0; const auto& p : cc.particles.position) park_z_ = std::max(park_z_, (z = p.z) + 0.01);
        for (const ClumpInit& cl : cc.particles.clumps)
            park_z_ = std::max(park_z_, cl.position.z + full_.clump_shapes[cl.shape].bounding_radius + 0.01);
        warnings_ = cc.warnings;  // the case's (printed by the caller); a checkpoint has them all
        if (is_module_preset(c.program.preset)) modules_.emplace(c, full_, floor_z_, park_z_);
        // ParaView snapshots every output.vtk_interval of simulated time, counted in steps of the
        // whole program (RunLoop::steps), so that the series is continuous across its phases.
        if (full_.output.vtk_interval > 0) {
            vtk_every_ = std::max<std::int64_t>(1, std::llround(full_.output.vtk_interval / full_.dt));
            vtk_.emplace(full_, o.out_dir);
            vtk_->write_walls();
        }
        if (o.resume) {
            load_checkpoint(*o.resume);
            return;
        }
        s_ = make_state(full_, cc.particles, parked_drives());
        compute_initial_forces(full_, s_);
        // The bed as loaded ([[particles.files]], --from-bed) until a settle or split prepares one.
        prepared_bed_height_ = bed_top();
        if (o.from_bed) s_.time = 0.0;
    }

    json run() {
        json out;
        int step_no = 0;
        const auto& steps = cfg_.program.steps;
        try {
            if (vtk_ && !resuming_) write_vtk_frame();  // the bed as placed (or loaded)
            for (const ProgramStepConfig& st : steps) {
                ++step_no;
                if (resuming_ && step_no < resume_step_) continue;  // finished before the checkpoint
                program_step_ = step_no;
                if (!resuming_) memo_.clear();
                memo_pos_ = 0;
                loop_no_ = 0;
                announce(fmt::format("[{}/{}] {}", step_no, steps.size(), st.label));
                switch (st.kind) {
                    case ProgramStepKind::fill: break;  // particles were placed at compile time
                    case ProgramStepKind::settle: settle(); break;
                    case ProgramStepKind::condition: cycle(st, "conditioning"); break;
                    case ProgramStepKind::split: split(); break;
                    case ProgramStepKind::test: cycle(st, "test"); break;
                    case ProgramStepKind::traverse: single_traverse(st); break;
                    case ProgramStepKind::pause: pause(st.duration); break;
                    case ProgramStepKind::compress:
                    case ProgramStepKind::consolidate:
                    case ProgramStepKind::shear:
                    case ProgramStepKind::wall_shear:
                        if (!modules_)
                            throw InputError(fmt::format("{}: program step {} ({}) belongs to an FT4 module preset",
                                                         cfg_.source, step_no, step_kind_name(st.kind)));
                        modules_->run_step(*this, st, step_no);
                        break;
                }
            }
            status_ = "complete";
            warn_state();
        } catch (const Stop&) {
        } catch (const InputError&) {
            loop_.series().commit();  // what ran so far stays readable; the caller reports the error
            throw;
        }
        loop_.series().commit();
        out["status"] = status_;
        if (!failure_.empty()) out["failure"] = failure_;
        write_summary_entries(out);
        return out;
    }

    int exit_code() const {
        if (status_ == "complete") return kExitOk;
        if (status_ == "interrupted") return kExitInterrupted;
        return kExitNumerical;
    }

private:
    bool has_step(ProgramStepKind k) const {
        for (const auto& s : cfg_.program.steps)
            if (s.kind == k) return true;
        return false;
    }

    // ---- ModuleHost (run/module_steps.h)
    State& state() override { return s_; }
    double time_offset() const override { return time_base_; }

    // A warning: on stderr now and in summary.json `warnings`.
    void warn(const std::string& w) override {
        loop_.note("warning: " + w);
        warnings_.push_back(w);
    }

    // The warnings of the state's peaks (step/checks.cpp), before the state is replaced.
    void warn_state() {
        for (const std::string& w : state_warnings(full_, s_, time_base_)) warn(w);
    }

    void announce(const std::string& line) override {
        if (!opt_.quiet) loop_.note(line);
    }

    // ---- the run loop's hooks (run/run_loop.h)
    // A guard trip under the traversing blade is a jam: the traverse ends on this step (an
    // overload, docs/ft4.md section 10), with a snapshot of the jammed state.
    bool take_failure(State& s) override {
        if (!recording_ || !jam_of_failure(model(), s, blade_, jam_)) return false;
        jammed_ = true;
        loop_.write_snapshot("overload", s);
        return true;
    }
    void save(ByteWriter& w, std::int64_t done) const override;
    void describe(json& info, std::int64_t done) const override {
        info["steps_done"] = loop_.steps();
        info["time_s"] = time_base_ + s_.time;
        info["program_step"] = program_step_;
        info["loop"] = current_loop_;
        info["iterations_done"] = done;
        info["traverse"] = recording_ ? static_cast<int>(traverses_.size()) + 1 : 0;
    }
    std::string progress_note(const State& s) const override {
        if (modules_)
            if (std::string n = modules_->progress_note(s); !n.empty()) return n;
        return fmt::format("blade {:.2f} mm", blade_height() * 1e3);
    }
    // The loops after the current one (run/program_plan.h), their traverses from the bed as it is.
    StepsLeft steps_after_segment() const override {
        StepsLeft left;
        left.plan = true;
        const std::size_t cur = static_cast<std::size_t>(std::max(program_step_ - 1, 0));
        for (const ProgramLoop& l : program_loops(cfg_, full_.dt, start_height(), false))
            if (l.step > cur || (l.step == cur && l.loop > current_loop_)) {
                left.steps += l.steps;
                left.bound = left.bound || l.bound;
            }
        return left;
    }

    // The Model stepped now: the fill's while settling, else the case's.
    const Model& model() const { return phase_fill_ ? fill_ : full_; }

    // Runs one segment of the program on the run loop; a failure or an interruption ends the
    // program (its snapshot or checkpoint is written).
    void advance(Segment seg) override {
        seg.model = &model();
        if (vtk_) {  // a snapshot on every vtk_every_-th step of the program, whatever the phase
            seg.after_step = [this, inner = std::move(seg.after_step)](std::int64_t done) {
                if (loop_.steps() % vtk_every_ == 0) write_vtk_frame();
                return inner ? inner(done) : true;
            };
        }
        switch (loop_.run(s_, seg)) {
            case RunLoop::End::failed:
                status_ = "failed";
                failure_ = s_.diag.failure;
                throw Stop{};
            case RunLoop::End::interrupted:
                status_ = "interrupted";
                throw Stop{};
            default: return;
        }
    }

    // One frame of the VTK series at the program's continuous time (series.csv time_s).
    void write_vtk_frame() { vtk_->write(s_, time_base_ + s_.time); }

    double blade_height() const {
        return blade_ >= 0 ? s_.bodies[blade_].origin.z - floor_z_ : 0.0;
    }

    // Blade held at tip height z with angle theta, from now on.
    void set_blade_still(double z, double theta) {
        if (blade_ >= 0) s_.drives[blade_] = held(z, theta);
    }
    // The drives of a new state: the case's, the blade parked above the bed.
    std::vector<Motion> parked_drives() const {
        std::vector<Motion> d = case_drives(full_);
        if (blade_ >= 0) d[blade_] = held(park_z_, 0.0);
        for (std::size_t b = 0; b < d.size(); ++b)
            if (modules_ && modules_->is_head(static_cast<int>(b))) d[b] = held(park_z_, 0.0);
        return d;
    }

    // A value the program step computes from the state before its loops (a start height, the
    // start time): recorded, and on a resumed run replayed from the checkpoint.
    double memo(double v) {
        if (memo_pos_ < memo_.size()) return memo_[memo_pos_++];
        memo_.push_back(v);
        ++memo_pos_;
        return v;
    }

    // Start of the next loop of the program step: returns the first iteration to run (0, or the
    // saved one when resuming into this loop), or -1 if the loop had finished before the
    // checkpoint. `resumed` is set when the loop continues from the checkpoint.
    std::int64_t enter_loop(bool& resumed) override {
        const int loop = loop_no_++;
        resumed = false;
        current_loop_ = loop;
        if (!resuming_) return 0;
        if (loop < resume_loop_) return -1;
        resuming_ = false;
        resumed = true;
        return resume_done_;
    }

    void load_checkpoint(const Checkpoint& c);
    void stop_on_overload(const TraverseResult& t);

    void settle() {
        const double t_start = memo(s_.time);
        bool resumed = false;
        const std::int64_t k0 = enter_loop(resumed);
        if (!resumed) {
            phase_fill_ = true;
            set_blade_still(park_z_, 0.0);
        }
        double rms = INFINITY;
        Segment seg;
        seg.first = k0;
        seg.label = "settle";
        // The progress lines' forecast of the end (run/settle_forecast.h): until the speed
        // decays, settle_max_time, an upper bound.
        SettleForecast forecast(cfg_.fill.settle_min_time, cfg_.fill.settle_max_time, cfg_.fill.settle_speed);
        seg.eta_bound = [&] { return !forecast.predicted(); };
        seg.after_step = [&](std::int64_t done) {
            if (done % 100 != 0) return true;  // the settle test every 100 steps
            const double el = s_.time - t_start;
            double sum = 0;
            for (int i = 0; i < s_.n; ++i) sum += s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i] + s_.vz[i] * s_.vz[i];
            rms = s_.n ? std::sqrt(sum / s_.n) : 0.0;
            forecast.sample(el, rms);
            if (el >= cfg_.fill.settle_min_time && rms < cfg_.fill.settle_speed) return false;
            if (el >= cfg_.fill.settle_max_time) {
                settle_reached_ = false;
                return false;
            }
            return true;
        };
        seg.fraction = [&](std::int64_t) { return (s_.time - t_start) / forecast.end(); };
        advance(seg);
        settle_time_ = s_.time - t_start;
        settle_rms_ = rms;
        settled_once_ = true;
        reload_bed("bed_settled.csv");
    }

    // Writes the bed and continues from the file (same path as --from-bed).
    void reload_bed(const std::string& name) {
        warn_state();
        const std::string path = (dir_ / name).string();
        write_bed_file(path, full_, s_);
        ParticleSet ps;
        MaterialLookup lookup = [&](const std::string& n, const std::string& where) {
            for (int k = 0; k < full_.n_materials; ++k)
                if (full_.material_name[k] == n) return k;
            throw InputError(fmt::format("{}: unknown material '{}'", where, n));
        };
        ShapeLookup shapes = [&](const std::string& n, double d, const std::string& where) {
            for (std::size_t k = 0; k < full_.clump_shapes.size(); ++k)
                if (full_.clump_shapes[k].name == n && full_.clump_shapes[k].nominal_diameter == d)
                    return static_cast<int>(k);
            throw InputError(fmt::format("{}: unknown clump shape '{}' ({} m)", where, n, d));
        };
        read_particle_file(path, 1.0, lookup, 0, ps, shapes);
        phase_fill_ = false;
        const Profile kept = s_.profile;  // stage timings continue across the reload
        time_base_ += s_.time;
        loop_.series().set_time_offset(time_base_);
        s_ = make_state(full_, ps, parked_drives());
        compute_initial_forces(full_, s_);
        s_.profile = kept;
        s_.time = 0.0;
        prepared_bed_height_ = std::max(0.0, bed_top());
        beds_.push_back(name);
    }

    double bed_top() const override {
        double top = floor_z_;
        for (int i = 0; i < s_.n; ++i)
            if (std::hypot(s_.x[i], s_.y[i]) <= vessel_r_) top = std::max(top, s_.z[i] + s_.radius[i]);
        return top - floor_z_;
    }

    void count_lost() {
        int lost = 0;
        for (int i = 0; i < s_.n; ++i)
            if (std::hypot(s_.x[i], s_.y[i]) > vessel_r_ + 1e-9 || s_.z[i] < floor_z_ - s_.radius[i]) ++lost;
        particles_lost_ = std::max(particles_lost_, lost);
    }

    // A blade traverse between tip heights h0 -> h1 (above the floor).
    // The traverse and the program's pause after it.
    void traverse(const std::string& kind, int test_number, bool down, double tip_speed,
                  double angle_deg, double h0, double h1) {
        traverse_only(kind, test_number, down, tip_speed, angle_deg, h0, h1);
        if (cfg_.program.pause > 0) pause(cfg_.program.pause);
    }

    void traverse_only(const std::string& kind, int test_number, bool down, double tip_speed,
                       double angle_deg, double h0, double h1) {
        if (blade_ < 0)
            throw InputError(fmt::format("{}: the program traverses the blade, but the case has no "
                                         "blade ([blade] preset)", cfg_.source));
        if ((down && !(h1 < h0)) || (!down && !(h1 > h0)))
            throw InputError(fmt::format("{}: traverse {} ({}): start height {:.4g} m and stop height "
                                         "{:.4g} m do not go {} (the bed top is at {:.4g} m, "
                                         "program.start_clearance = {} m)", cfg_.source, traverses_.size() + 1,
                                         kind, h0, h1, down ? "down" : "up", bed_top(),
                                         cfg_.program.start_clearance));
        const double t0 = memo(s_.time);
        const double theta0 = memo(s_.bodies[blade_].theta);
        bool resumed = false;
        const std::int64_t k0 = enter_loop(resumed);
        if (k0 < 0) return;  // recorded before the checkpoint
        if (!resumed && bed_top() < std::min(h0, h1))
            warn(fmt::format("traverse {} ({}{}): the bed top {:.4g} mm is below the traverse's {} height "
                             "{:.4g} mm: the blade does not reach the powder (energy 0)", traverses_.size() + 1,
                             kind, test_number ? fmt::format(" {}", test_number) : "", bed_top() * 1e3,
                             down ? "stop" : "start", std::min(h0, h1) * 1e3));
        const MeshBody& body = full_.meshes[blade_];
        const HelixTraverse helix = helix_traverse(t0, h0, h1, tip_speed, angle_deg, body.tip_radius, full_.dt);
        const double v_ax = helix.axial_speed;
        const std::int64_t n = helix.steps;
        MotionSegment seg = helix.segment;
        seg.label = kind;
        if (!resumed) {
            // Place the blade at the start height (it is clear of the bed between traverses).
            phase_fill_ = false;
            Motion& mo = s_.drives[blade_];
            mo = held(floor_z_ + h0, theta0);
            mo.segments.assign(1, seg);
            update_kinematics(full_, s_, s_.time);
        }

        TraverseResult meta;
        meta.index = static_cast<int>(traverses_.size()) + 1;
        meta.kind = kind;
        meta.test_number = test_number;
        meta.down = down;
        meta.tip_speed = tip_speed;
        meta.helix_angle_deg = angle_deg;
        meta.start_height = h0;
        meta.stop_height = h0 + (down ? -1.0 : 1.0) * n * full_.dt * v_ax;
        meta.file = fmt::format("traverse_{:02d}.csv", meta.index);
        TraverseRecorder rec((dir_ / meta.file).string(), meta, body.tip_radius, floor_z_,
                             cfg_.program.row_spacing, cfg_.program.max_force, cfg_.program.max_torque,
                             resumed ? TraverseRecorder::saved_offset(resume_recorder_) : -1);
        if (resumed)
            rec.load(resume_recorder_);
        else
            rec.begin(s_.bodies[blade_]);
        const double t_start = t0;
        recording_ = &rec;
        Segment loop;
        loop.first = k0;
        loop.count = n;
        loop.label = kind;
        loop.after_step = [&](std::int64_t) {
            rec.sample(s_.bodies[blade_], s_.time);
            if (jammed_) rec.stop_on_jam(jam_);
            return !rec.overloaded();  // the instrument stops here (no checkpoint after it)
        };
        loop.fraction = [n](std::int64_t done) { return static_cast<double>(done) / n; };
        advance(loop);
        recording_ = nullptr;
        TraverseResult res;
        rec.finish(s_.bodies[blade_], res);
        res.duration = s_.time - t_start;
        write_file_atomic((dir_ / traverse_sidecar_name(res.file)).string(),
                          traverse_sidecar_json(res, floor_z_, body.tip_radius).dump(2) + "\n");
        // Hold the blade where it stopped.
        const MeshBodyState& end = s_.bodies[blade_];
        set_blade_still(end.origin.z, end.theta);
        count_lost();
        traverses_.push_back(res);
        if (res.overloaded) stop_on_overload(res);
    }

    double start_height() const { return bed_top() + cfg_.program.start_clearance; }

    // A conditioning cycle or a test cycle: down, then back up.
    void cycle(const ProgramStepConfig& st, const std::string& what) {
        const double top = memo(st.start_height >= 0 ? st.start_height : start_height());
        const double bottom = st.stop_height >= 0 ? st.stop_height : cfg_.program.stop_height;
        if (what == "conditioning") {
            traverse("conditioning-down", 0, true, st.tip_speed, st.helix_angle_deg, top, bottom);
            const double h = memo(blade_height());
            traverse("conditioning-up", 0, false, st.tip_speed, std::fabs(st.helix_angle_deg), h, top);
        } else {
            traverse("test", st.test_number, true, st.tip_speed, st.helix_angle_deg, top, bottom);
            if (!st.return_up) return;
            const double h = memo(blade_height());
            traverse("test-up", st.test_number, false, st.tip_speed, cfg_.program.up_helix_angle_deg, h, top);
        }
    }

    void single_traverse(const ProgramStepConfig& st) {
        const double h0 = memo(st.start_height >= 0 ? st.start_height : (st.down ? start_height() : blade_height()));
        const double h1 = memo(st.stop_height >= 0 ? st.stop_height : (st.down ? cfg_.program.stop_height : start_height()));
        traverse(st.label, st.test_number, st.down, st.tip_speed, st.helix_angle_deg, h0, h1);
    }

    void pause(double duration) {
        const std::int64_t n = std::llround(duration / full_.dt);
        bool resumed = false;
        const std::int64_t k0 = enter_loop(resumed);
        if (k0 < 0) return;
        Segment seg;
        seg.first = k0;
        seg.count = n;
        seg.label = "pause";
        advance(seg);
    }

    void split() {
        const double h = cfg_.program.split_height;  // > 0 (run/preflight.cpp)
        warn_state();
        if (bed_top() < h)
            warn(fmt::format("the bed top {:.4g} m is below the split height {:.4g} m: nothing was removed "
                             "and CBD uses the split volume", bed_top(), h));
        // Remove every sphere whose centre, and every clump whose centre of mass, is above the
        // split plane.
        const ParticleSet all = particles_of(s_);
        ParticleSet keep;
        int removed = 0;
        for (std::size_t i = 0; i < all.size(); ++i) {
            if (all.position[i].z - floor_z_ > h) {
                ++removed;
                continue;
            }
            keep.add(all.position[i], all.velocity[i], all.angular_velocity[i], all.radius[i],
                     all.material[i], all.id[i]);
        }
        for (const ClumpInit& c : all.clumps) {
            if (c.position.z - floor_z_ > h) ++removed;
            else keep.clumps.push_back(c);
        }
        s_ = make_state(model(), keep, s_.drives);
        compute_initial_forces(model(), s_);
        const double mass = total_mass(s_);
        split_mass_ = mass;
        split_volume_ = M_PI * vessel_r_ * vessel_r_ * h;
        split_removed_ = removed;
        split_done_ = true;
        reload_bed("bed_split.csv");
    }

    void write_summary_entries(json& out);
    IndexPlan index_plan() const;

    const Config& cfg_;
    const Model& full_;               // the case's
    const std::optional<Model> fill_copy_;
    const Model& fill_;               // the settle's: fill_copy_, or the case's
    bool phase_fill_ = false;         // settling: the fill's Model is stepped
    ProgramRunOptions opt_;
    fs::path dir_;
    RunLoop loop_;
    // Program position (checkpoints): step (1-based), loop within it, memo values.
    int program_step_ = 0, loop_no_ = 0, current_loop_ = 0;
    std::vector<double> memo_;
    std::size_t memo_pos_ = 0;
    // Resuming: where the checkpoint was taken; the recorder records of an open traverse.
    bool resuming_ = false;
    int resume_step_ = 0, resume_loop_ = 0;
    std::int64_t resume_done_ = 0;
    ByteReader resume_recorder_{nullptr, 0, ""};
    State s_;
    int blade_ = -1;
    double floor_z_ = 0, vessel_r_ = 0, park_z_ = 0;
    std::string status_ = "running", failure_;
    std::vector<TraverseResult> traverses_;
    // The open traverse's recorder (a guard trip in it may be a jam), and a jam take_failure found.
    TraverseRecorder* recording_ = nullptr;
    bool jammed_ = false;
    TraverseOverload jam_;
    std::vector<std::string> beds_, warnings_;
    bool settled_once_ = false, settle_reached_ = true, split_done_ = false;
    double settle_time_ = 0, settle_rms_ = 0;
    double split_mass_ = 0, split_volume_ = 0;
    int split_removed_ = 0, particles_lost_ = 0;
    double prepared_bed_height_ = -1;
    double time_base_ = 0;
    // The FT4 modules' steps (a module preset only).
    std::optional<ModuleSteps> modules_;
    // ParaView output (output.vtk_interval > 0): the series and its interval in steps.
    std::optional<VtkSeries> vtk_;
    std::int64_t vtk_every_ = 0;
};

// The instrument stops the test on an overload: the program ends here, complete (exit 0).
void ProgramRunner::stop_on_overload(const TraverseResult& t) {
    const TraverseOverload& o = t.overload;
    const std::string msg = fmt::format(
        "overload ({}): traverse {} ({}{}) stopped at tip height {:.3f} mm (force {:.4g} N, torque {:.4g} "
        "mN m{}); the program ended there, as the FT4 aborts a test", o.kind, t.index, t.kind,
        t.test_number ? fmt::format(" {}", t.test_number) : "", o.height * 1e3, o.force, o.torque * 1e3,
        o.kind == "jam" ? fmt::format("; the overlap guard tripped on particle {}, {:.3g} of its radius",
                                      o.particle, o.overlap)
                        : fmt::format("; program.max_{} = {}", o.kind, o.limit));
    warnings_.push_back(msg);
    announce(msg);
    status_ = "complete";
    throw Stop{};
}

// The program's records of a checkpoint (after the run loop's): the program position, the
// runner's values, the finished traverses, the open traverse's recorder.
void ProgramRunner::save(ByteWriter& w, std::int64_t done) const {
    w("program.step", program_step_);
    w("program.loop", current_loop_);
    w("program.done", done);
    w("program.memo", memo_);
    w("runner.phase_fill", phase_fill_);
    w("runner.counts", std::vector<std::int64_t>{split_removed_, particles_lost_});
    w("runner.values", std::vector<double>{settle_time_, settle_rms_, split_mass_, split_volume_,
                                           prepared_bed_height_, time_base_});
    w("runner.flags", std::vector<char>{settled_once_, settle_reached_, split_done_});
    w("runner.beds", static_cast<int>(beds_.size()));
    for (const auto& b : beds_) w("bed", b);
    w("runner.warnings", static_cast<int>(warnings_.size()));
    for (const auto& b : warnings_) w("warning", b);
    w("runner.traverses", static_cast<int>(traverses_.size()));
    for (const TraverseResult& t : traverses_) {
        w("t.ints", std::vector<std::int64_t>{t.index, t.test_number, t.down});
        w("t.values", std::vector<double>{t.tip_speed, t.helix_angle_deg, t.start_height, t.stop_height,
                                          t.energy, t.work, t.duration, t.max_force, t.max_torque});
        w("t.kind", t.kind);
        w("t.file", t.file);
    }
    if (vtk_) vtk_->save(w);
    if (modules_) modules_->save(w);
    w("runner.recording", recording_ != nullptr);
    if (recording_) recording_->save(w);
}

void ProgramRunner::load_checkpoint(const Checkpoint& c) {
    ByteReader& r = loop_.resume_records();  // the kind was checked and the loop's records read
    r("program.step", resume_step_);
    r("program.loop", resume_loop_);
    r("program.done", resume_done_);
    r("program.memo", memo_);
    if (resume_step_ < 1 || resume_step_ > static_cast<int>(cfg_.program.steps.size()) || resume_loop_ < 0 ||
        resume_done_ < 0)
        r.fail("the program position is outside this case's program");
    r("runner.phase_fill", phase_fill_);
    std::vector<std::int64_t> counts;
    r("runner.counts", counts);
    std::vector<double> values;
    r("runner.values", values);
    std::vector<char> flags;
    r("runner.flags", flags);
    if (counts.size() != 2 || values.size() != 6 || flags.size() != 3) r.fail("runner records of the wrong size");
    split_removed_ = static_cast<int>(counts[0]), particles_lost_ = static_cast<int>(counts[1]);
    settle_time_ = values[0], settle_rms_ = values[1], split_mass_ = values[2], split_volume_ = values[3];
    prepared_bed_height_ = values[4], time_base_ = values[5];
    settled_once_ = flags[0], settle_reached_ = flags[1], split_done_ = flags[2];
    auto strings = [&](const char* count_name, const char* name, std::vector<std::string>& out) {
        int k = 0;
        r(count_name, k);
        if (k < 0 || k > 100000) r.fail(fmt::format("{} = {} is out of range", count_name, k));
        out.assign(k, "");
        for (auto& x : out) r(name, x);
    };
    strings("runner.beds", "bed", beds_);
    strings("runner.warnings", "warning", warnings_);
    int nt = 0;
    r("runner.traverses", nt);
    if (nt < 0 || nt > 100000) r.fail("runner.traverses is out of range");
    traverses_.assign(nt, TraverseResult{});
    for (TraverseResult& t : traverses_) {
        std::vector<std::int64_t> ints;
        r("t.ints", ints);
        std::vector<double> v;
        r("t.values", v);
        if (ints.size() != 3 || v.size() != 9) r.fail("a traverse record of the wrong size");
        t.index = static_cast<int>(ints[0]), t.test_number = static_cast<int>(ints[1]), t.down = ints[2];
        t.tip_speed = v[0], t.helix_angle_deg = v[1], t.start_height = v[2], t.stop_height = v[3];
        t.energy = v[4], t.work = v[5], t.duration = v[6], t.max_force = v[7], t.max_torque = v[8];
        r("t.kind", t.kind);
        r("t.file", t.file);
    }
    if (vtk_) vtk_->load(r);
    if (modules_) modules_->load(r);
    bool recording = false;
    r("runner.recording", recording);
    if (recording) resume_recorder_ = r;  // the open traverse reads its records from here
    loop_.series().set_time_offset(time_base_);
    s_ = restore_state(full_, c.state, (dir_ / "checkpoint.ckpt").string());
    resuming_ = true;
}

// The tests the program would run (for the indices after an overload).
IndexPlan ProgramRunner::index_plan() const {
    IndexPlan plan;
    for (const ProgramStepConfig& st : cfg_.program.steps) {
        const bool test = st.kind == ProgramStepKind::test ||
                          (st.kind == ProgramStepKind::traverse && st.label == "test" && st.down);
        if (test) plan.tests.push_back(st.test_number);
        if ((st.kind == ProgramStepKind::test && st.return_up) ||
            (st.kind == ProgramStepKind::traverse && st.label == "test-up"))
            ++plan.up_tests;
        if (st.kind == ProgramStepKind::split) plan.split = true;
    }
    return plan;
}

void ProgramRunner::write_summary_entries(json& out) {
    const double wall = loop_.wall_seconds();
    out["program_preset"] = cfg_.program.preset;
    Ft4Indices idx = compute_indices(traverses_, split_done_ ? split_mass_ : 0.0, split_volume_,
                                     cfg_.program.preset == "specific-energy", index_plan());
    json ij;
    to_json(ij, idx);
    for (auto it = ij.begin(); it != ij.end(); ++it) out[it.key()] = it.value();
    out["particles"] = s_.n;
    out["clumps"] = s_.clumps.nb;
    out["psd"] = to_json(psd_stats(particle_diameters(full_, s_)));
    out["clump_shapes"] = clump_shapes_json(full_);
    out["bed_mass_g"] = total_mass(s_) * 1e3;
    // The prepared bed (after settling or the split; the bed as loaded with --from-bed).
    out["bed_height_mm"] = (prepared_bed_height_ >= 0 ? prepared_bed_height_ : bed_top()) * 1e3;
    out["particles_lost"] = particles_lost_;
    if (settled_once_)
        out["settle"] = {{"time_s", settle_time_}, {"rms_speed_m_per_s", settle_rms_},
                         {"reached", settle_reached_}};
    if (split_done_)
        out["split"] = {{"height_mm", cfg_.program.split_height * 1e3}, {"mass_g", split_mass_ * 1e3},
                        {"volume_mL", split_volume_ * 1e6}, {"removed", split_removed_}};
    json tl = json::array();
    for (const auto& t : traverses_) {
        tl.push_back(traverse_json(t, floor_z_));
        if (t.overloaded) {
            out["overload"] = overload_json(t.overload, floor_z_);
            out["overload"]["traverse"] = t.index;
            out["overload"]["traverse_kind"] = t.kind;
            out["overload"]["test_number"] = t.test_number;
        }
    }
    out["traverses"] = tl;
    out["beds"] = beds_;
    out["warnings"] = warnings_;
    // The module's CSV files and summary entries of a complete program only (an interrupted run
    // continues them when resumed; summary.json is not written for it either).
    if (modules_ && status_ == "complete") modules_->write_outputs(dir_.string(), split_mass_, cfg_.program.split_height, split_done_, out);
    out["wall_time_s"] = wall;
    out["steps"] = loop_.steps();
    out["dt_s"] = full_.dt;
    out["particle_steps_per_s"] = wall > 0 ? static_cast<double>(loop_.particle_steps()) / wall : 0.0;
    out["profile_s"] = profile_json(s_.profile);
}

}  // namespace

json run_program(const Config& config, const CompiledCase& compiled, const ProgramRunOptions& options,
                 int& exit_code) {
    ProgramRunner runner(config, compiled, options);
    json out = runner.run();
    exit_code = runner.exit_code();
    return out;
}

}  // namespace rheo
