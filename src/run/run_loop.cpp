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
}

RunLoop::End RunLoop::run(State& s, const Segment& seg) {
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
        if (seg.fraction && !setup_.quiet && (steps_ & 63) == 0) progress(s, seg, k + 1);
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
    write_particles_vtp((dir / (prefix + "_snapshot.vtp")).string(), s, m_.output.vtk_binary, &m_.material_name, s.time);
    write_checkpoint((dir / (prefix + "_state.ckpt")).string(), setup_.case_hash, "failure", s, ByteWriter{});
}

void RunLoop::note(const std::string& line) const {
    if (tty_) std::cerr << "\r\033[K";
    std::cerr << line << "\n";
}

double RunLoop::wall_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void RunLoop::progress(const State& s, const Segment& seg, std::int64_t done) {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_progress_).count() < (tty_ ? 0.5 : 10.0)) return;
    last_progress_ = now;
    const double frac = std::clamp(seg.fraction(done), 0.0, 1.0);
    if (seg.label != phase_label_ || frac < phase_frac_) {  // a new segment: restart its clock
        phase_label_ = seg.label;
        phase_t0_ = now;
    }
    phase_frac_ = frac;
    const double el = std::chrono::duration<double>(now - t0_).count();
    const double el_phase = std::chrono::duration<double>(now - phase_t0_).count();
    // The ETA of the segment from its own rate (segments have known lengths).
    const std::string eta = frac > 0.01 ? fmt::format("{:.0f} s", el_phase / frac - el_phase) : "?";
    std::string note = kind_.progress_note(s);
    if (!note.empty()) note += "  ";
    if (tty_) {
        const int w = 30, fill = static_cast<int>(frac * w);
        std::cerr << fmt::format("\r\033[K  {} [{}{}] {:5.1f}%  t = {:.4f} s  {}elapsed {:.0f} s  ETA {}",
                                 seg.label, std::string(fill, '#'), std::string(w - fill, '.'), 100 * frac,
                                 s.time, note, el, eta);
    } else {
        std::cerr << fmt::format("  {} {:5.1f}%  t = {:.4f} s  {}elapsed {:.0f} s  ETA {}\n", seg.label,
                                 100 * frac, s.time, note, el, eta);
    }
}

nlohmann::ordered_json profile_json(const Profile& p) {
    return {{"neighbor", p.neighbor},       {"pair_forces", p.pair_forces}, {"wall_forces", p.wall_forces},
            {"mesh_forces", p.mesh_forces}, {"kinematics", p.kinematics},   {"gather", p.gather},
            {"integrate", p.integrate},     {"checks", p.checks},           {"step_total", p.total}};
}

}  // namespace rheo
