// run_loop.h: the one step loop that every run kind drives (docs/architecture.md "Run drivers").
//
// Design. A run is a sequence of segments: loops of time steps (the whole of a plain run; an FT4
// program's settle, each traverse, each pause; the phases of the FT4 tests to come). The run
// kind supplies the segments and what it records; RunLoop does everything else, once for all
// kinds:
//   - the step itself, on the segment's Model (const: the case's, or the fill's, both made once
//     at the start; what moves a mesh body is its drive in the State, State::drives);
//   - the counters of the run (steps, particle-steps) and series.csv (a row every `row_every`
//     steps of the run, counted across segments);
//   - a failed step (s.diag.failed): the diagnostic snapshot PREFIX_snapshot.vtp and
//     PREFIX_state.ckpt, unless the run kind takes the failure as its own outcome (the FT4 jam);
//   - after every step, the stop request (SIGINT/SIGTERM, core/stop_flag.h) and the checkpoint
//     schedule (simulated and wall intervals, io/checkpoint_clock.h): checkpoint.ckpt holds the
//     State (with the drives) and the driver records (the series, the loop's counters, then the
//     run kind's records), checkpoint.json says where the run is;
//   - progress lines on stderr (a redrawn bar on a terminal, a line every 10 s in a log) with the
//     ETA of the segment and of the whole run (run/progress.h), the same report to a callback,
//     and notes that clear the bar; the bar is cleared when a segment ends;
//   - the wall time and the stage profile of summary.json (profile_json).
// Per step the loop makes a few indirect calls (the segment's after_step, the run kind's
// hooks), none per particle or contact; series.csv's sums (measure/probes.h wall_loads) are its
// one per-particle pass, which a timed run turns off (RunLoopSetup::timed). Order within one
// iteration (which the outputs of a resumed run depend on): step; counters; failure; series;
// after_step (may end the segment, then no checkpoint is taken after this step); progress;
// stop request and checkpoint.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/binary_io.h"
#include "io/checkpoint.h"
#include "io/checkpoint_clock.h"
#include "io/series_writer.h"
#include "model/model.h"
#include "run/progress.h"
#include "state/state.h"

namespace rheo {

// One loop of steps.
struct Segment {
    const Model* model = nullptr;       // what is stepped
    std::int64_t first = 0;             // iterations done before (a segment entered on resume)
    std::int64_t count = -1;            // iterations in all; -1: until after_step ends it
    bool checkpoint_after_last = true;  // false: no scheduled checkpoint after the last iteration
                                        // (the run ends there); a stop request still writes one
    bool row_after_last = false;        // a series row after the last iteration
    std::string label;                  // of the progress lines
    bool open_end = false;              // may end before `fraction` reaches 1 (settling): the ETA
                                        // from the fraction is an upper bound
    // After each step that did not fail (or whose failure the run kind took): `done` iterations
    // so far; false ends the segment on this step. Null: always go on.
    std::function<bool(std::int64_t done)> after_step;
    // The fraction of the segment done, for progress lines; null: no progress lines.
    std::function<double(std::int64_t done)> fraction;
};

// What a run kind records and decides across its segments.
class RunKind {
public:
    virtual ~RunKind() = default;
    // The step just taken failed (s.diag.failed): true if that is the run kind's own outcome
    // (the FT4 jam under the blade) and the segment goes on; false: a numerical failure.
    virtual bool take_failure(State&) { return false; }
    // The run kind's records in a checkpoint taken after `done` iterations of the segment.
    virtual void save(ByteWriter& w, std::int64_t done) const = 0;
    // checkpoint.json after its "kind" and "step".
    virtual void describe(nlohmann::ordered_json& info, std::int64_t done) const = 0;
    // The run kind's part of a progress line (e.g. "blade 12.34 mm").
    virtual std::string progress_note(const State&) const { return ""; }
    // The time steps of the phases after the current segment (an estimate; `bound`: an upper
    // bound), for the ETA of the whole run; `plan` false: the run is this segment alone.
    struct StepsLeft {
        double steps = 0;
        bool bound = false;
        bool plan = false;
    };
    virtual StepsLeft steps_after_segment() const { return {}; }
};

struct RunLoopSetup {
    std::string dir;              // the run directory
    std::uint64_t case_hash = 0;  // written into checkpoints
    std::string kind;             // the checkpoint's kind: "run" (plain), "program" (FT4)
    std::string kind_text;        // "is a plain run": a resume from another kind names it
    bool quiet = false;           // no progress lines
    std::int64_t row_every = 1;   // series.csv: a row every this many steps of the run
    // A timed run (`rheodem bench`): no series.csv and no checkpoints, so that the loop adds no
    // per-particle work to the step (a stop request still ends the segment, End::interrupted,
    // without a checkpoint; a failure still writes its snapshot); series() may not be called and
    // there is nothing to resume from (a `resume` checkpoint is a std::logic_error).
    bool timed = false;
    // Called with every progress report (at most every progress_interval_s of wall time, and at
    // the end of each segment that has a `fraction`), also when `quiet`; on the loop's thread,
    // between steps. It may request a stop (core/stop_flag.h), which ends the run as SIGINT does.
    ProgressCallback on_progress;
    double progress_interval_s = 0.5;  // of the callback and of the terminal bar (log lines: 10 s)
};

class RunLoop {
public:
    enum class End { done, ended, failed, interrupted };

    // `m`: the case's Model (series columns, output options, dt). With `resume` (a checkpoint
    // of this kind; else an InputError): series.csv continues at its saved offset, the counters
    // are restored, and resume_records() reads the run kind's records.
    RunLoop(const Model& m, RunLoopSetup setup, RunKind& kind, const Checkpoint* resume = nullptr);

    // Runs the segment on `s`: done (all `count` iterations), ended (by after_step), failed (a
    // numerical failure; its snapshot is written) or interrupted (a stop request; the
    // checkpoint is written).
    End run(State& s, const Segment& seg);

    // The run kind's records of the checkpoint resumed from (after the loop's own).
    ByteReader& resume_records() { return *records_; }

    // PREFIX_snapshot.vtp and PREFIX_state.ckpt (kind "failure"): the state for ParaView and tools.
    void write_snapshot(const std::string& prefix, const State& s) const;
    // A line on stderr (a warning, a phase) that first clears a progress bar on a terminal.
    void note(const std::string& line) const;

    SeriesWriter& series() { return *series_; }
    std::int64_t steps() const { return steps_; }                  // of the run, all segments
    std::int64_t particle_steps() const { return particle_steps_; }
    double wall_seconds() const;                                   // since construction

private:
    void save(const State& s, std::int64_t done);
    End run_steps(State& s, const Segment& seg);
    void progress(const State& s, const Segment& seg, std::int64_t done, bool end);

    const Model& m_;
    RunLoopSetup setup_;
    RunKind& kind_;
    std::optional<ByteReader> records_;
    std::optional<SeriesWriter> series_;
    CheckpointClock clock_;
    std::int64_t steps_ = 0, since_row_ = 0, particle_steps_ = 0;
    bool tty_ = false;
    bool bar_drawn_ = false;  // a progress bar is on the terminal's last line
    std::int64_t steps0_ = 0; // steps_ when this process started the run (after a resume)
    std::chrono::steady_clock::time_point t0_, last_line_{}, last_call_{}, seg_t0_{};
    double seg_frac0_ = 0;    // the segment's fraction when this process entered it
};

// summary.json "profile_s": the stage times of the run [s].
nlohmann::ordered_json profile_json(const Profile& p);

}  // namespace rheo
