// run_loop.cpp: see run_loop.h.
#include "run/run_loop.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.h"
#include "core/stop_flag.h"
#include "io/atomic_file.h"
#include "io/vtk_writer.h"
#include "step/step.h"

namespace rheo {

namespace {

namespace fs = std::filesystem;

std::optional<ByteReader> records_of(const Checkpoint* c, const RunLoopSetup& setup) {
    if (!c) return std::nullopt;
    const std::string path = (fs::path(setup.dir) / "checkpoint.ckpt").string();
    if (c->kind != setup.kind)
        throw InputError(fmt::format("{}: the checkpoint is of a '{}' run, this case {}", path, c->kind,
                                     setup.kind_text));
    return ByteReader(c->driver.data(), c->driver.size(), path + " (driver records)");
}

}  // namespace

RunLoop::RunLoop(const Model& m, RunLoopSetup setup, RunKind& kind, const Checkpoint* resume)
    : m_(m), setup_(std::move(setup)), kind_(kind), records_(records_of(resume, setup_)),
      clock_(m.dt, m.output), tty_(isatty(2) && !setup_.quiet), t0_(std::chrono::steady_clock::now()) {
    setup_.row_every = std::max<std::int64_t>(1, setup_.row_every);
    if (!setup_.timed)
        series_.emplace((fs::path(setup_.dir) / "series.csv").string(), m,
                        records_ ? SeriesWriter::saved_offset(*records_) : -1);
    if (!records_) return;
    if (!series_) throw std::logic_error("RunLoop: a timed loop writes no checkpoint and resumes from none");
    ByteReader& r = *records_;
    series_->load(r);
    std::vector<std::int64_t> counts;
    r("loop.counts", counts);
    if (counts.size() != 3 || counts[0] < 0 || counts[1] < 0 || counts[2] < 0)
        r.fail("the run loop's counters are of the wrong size or negative");
    steps_ = counts[0], since_row_ = counts[1], particle_steps_ = counts[2];
    steps0_ = steps_;
}

RunLoop::End RunLoop::run(State& s, const Segment& seg) {
    seg_t0_ = std::chrono::steady_clock::now();
    seg_frac0_ = seg.fraction ? std::clamp(seg.fraction(seg.first), 0.0, 1.0) : 0.0;
    const End end = run_steps(s, seg);
    if (seg.fraction && (end == End::done || end == End::ended)) progress(s, seg, -1, true);
    if (bar_drawn_) {  // the next line (a phase, the summary on stdout) starts on a clean line
        std::cerr << "\r\033[K" << std::flush;
        bar_drawn_ = false;
    }
    return end;
}

RunLoop::End RunLoop::run_steps(State& s, const Segment& seg) {
    const Model& m = *seg.model;
    for (std::int64_t k = seg.first; seg.count < 0 || k < seg.count; ++k) {
        step(m, s);
        ++steps_;
        particle_steps_ += s.n;
        if (s.diag.failed && !kind_.take_failure(s)) {
            write_snapshot("failure", s);
            return End::failed;
        }
        const bool last = k + 1 == seg.count;
        if (series_) {
            series_->accumulate(s);
            if (++since_row_ >= setup_.row_every || (last && seg.row_after_last)) {
                series_->row(s);
                since_row_ = 0;
            }
        }
        if (seg.after_step && !seg.after_step(k + 1)) return End::ended;
        if (seg.fraction && (!setup_.quiet || setup_.on_progress) && (steps_ & 63) == 0)
            progress(s, seg, k + 1, false);
        const bool stop = g_stop_requested.load(std::memory_order_relaxed);
        if (!setup_.timed && (stop || ((!last || seg.checkpoint_after_last) && clock_.due(steps_))))
            save(s, k + 1);
        if (stop) return End::interrupted;
    }
    return End::done;
}

void RunLoop::save(const State& s, std::int64_t done) {
    ByteWriter w;
    series_->save(w);  // first: a resumed loop opens series.csv at the offset it holds
    w("loop.counts", std::vector<std::int64_t>{steps_, since_row_, particle_steps_});
    kind_.save(w, done);
    const fs::path dir(setup_.dir);
    write_checkpoint((dir / "checkpoint.ckpt").string(), setup_.case_hash, setup_.kind, s, w);
    nlohmann::ordered_json info = {{"kind", setup_.kind}, {"step", s.step}};
    kind_.describe(info, done);
    write_file_atomic((dir / "checkpoint.json").string(), info.dump(2) + "\n");
    clock_.written();
}

void RunLoop::write_snapshot(const std::string& prefix, const State& s) const {
    const fs::path dir(setup_.dir);
    write_particles_vtp((dir / (prefix + "_snapshot.vtp")).string(), s, m_.output.vtk_binary);
    write_checkpoint((dir / (prefix + "_state.ckpt")).string(), setup_.case_hash, "failure", s, ByteWriter{});
}

void RunLoop::note(const std::string& line) const {
    if (bar_drawn_) std::cerr << "\r\033[K";
    std::cerr << line << "\n";
}

double RunLoop::wall_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

// `done`: iterations of the segment so far; `end`: the segment has just ended (done = -1).
void RunLoop::progress(const State& s, const Segment& seg, std::int64_t done, bool end) {
    using sec = std::chrono::duration<double>;
    const auto now = std::chrono::steady_clock::now();
    const double line_every = tty_ ? setup_.progress_interval_s : 10.0;
    const bool line_due = !setup_.quiet && !end && sec(now - last_line_).count() >= line_every;
    const bool call_due = setup_.on_progress && (end || sec(now - last_call_).count() >= setup_.progress_interval_s);
    if (!line_due && !call_due) return;
    ProgressReport r;
    r.phase = seg.label;
    r.phase_fraction = end ? 1.0 : std::clamp(seg.fraction(done), 0.0, 1.0);
    r.time_s = s.time;
    r.elapsed_s = sec(now - t0_).count();
    r.steps = steps_;
    r.note = kind_.progress_note(s);
    r.phase_done = end;
    // The phase: the rest of its fraction at its rate since this process entered it.
    const double el_seg = sec(now - seg_t0_).count(), df = r.phase_fraction - seg_frac0_;
    double seg_steps_left = 0;
    if (end) {
        r.phase_eta_s = 0;
    } else if (df > 1e-4 && el_seg > 0) {
        r.phase_eta_s = el_seg * (1 - r.phase_fraction) / df;
        r.phase_eta_bound = seg.open_end;
        seg_steps_left = static_cast<double>(done - seg.first) * (1 - r.phase_fraction) / df;
    }
    // The run: the phases still to come at the wall time per step of this process.
    const RunKind::StepsLeft after = kind_.steps_after_segment();
    r.whole = after.plan;
    if (r.whole && r.phase_eta_s >= 0) {
        const double per_step = steps_ > steps0_ ? r.elapsed_s / static_cast<double>(steps_ - steps0_) : 0.0;
        r.run_eta_s = r.phase_eta_s + after.steps * per_step;
        r.run_eta_bound = r.phase_eta_bound || after.bound;
        const double total = static_cast<double>(steps_) + seg_steps_left + after.steps;
        r.run_fraction = total > 0 ? static_cast<double>(steps_) / total : 1.0;
    }
    if (call_due) {
        last_call_ = now;
        setup_.on_progress(r);
    }
    if (!line_due) return;
    last_line_ = now;
    if (tty_) {
        std::cerr << "\r\033[K" << progress_line(r, true) << std::flush;
        bar_drawn_ = true;
    } else {
        std::cerr << progress_line(r, false) << "\n";
    }
}

nlohmann::ordered_json profile_json(const Profile& p) {
    return {{"neighbor", p.neighbor},       {"pair_forces", p.pair_forces}, {"wall_forces", p.wall_forces},
            {"mesh_forces", p.mesh_forces}, {"kinematics", p.kinematics},   {"gather", p.gather},
            {"integrate", p.integrate},     {"checks", p.checks},           {"step_total", p.total}};
}

}  // namespace rheo
