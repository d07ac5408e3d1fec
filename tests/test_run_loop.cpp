// test_run_loop.cpp: the one run loop (run/run_loop.h) driven by a toy run kind defined here,
// as a new FT4 test would drive it: it supplies only segments and its records. The loop counts
// steps and series rows across segments, ends a segment where after_step says, stops on the
// stop request with a checkpoint that a second loop resumes from (the loop's counters and the
// kind's records), and on a failed step writes the snapshot unless the kind takes the failure.
// A timed loop (`rheodem bench`) steps the same bits and writes neither series.csv nor a
// checkpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/stop_flag.h"
#include "io/checkpoint.h"
#include "run/run_loop.h"
#include "run/simulation.h"
#include "support/files.h"
#include "support/scenarios.h"

using namespace rheo;
namespace fs = std::filesystem;

namespace {

Simulation make(const std::vector<std::string>& overrides = {}) {
    return make_simulation_from_toml(
        "[run]\ndt = 1e-5\nsteps = 100\nthreads = 1\n[output]\ncheckpoint_interval = 0\n"
        "[[particles.spheres]]\nposition = [0, 0, 0.01]\nradius = 0.001\n"
        "[[particles.spheres]]\nposition = [0.003, 0, 0.01]\nradius = 0.001\n", overrides);
}

// A run kind with one value of its own in the checkpoint.
class Toy final : public RunKind {
public:
    double value = 0;
    int failures_taken = 0;
    bool take = false;
    bool take_failure(State&) override {
        ++failures_taken;
        return take;
    }
    void save(ByteWriter& w, std::int64_t done) const override {
        w("toy.value", value);
        w("toy.done", done);
    }
    void describe(nlohmann::ordered_json& info, std::int64_t done) const override { info["toy_done"] = done; }
};

RunLoopSetup setup(const fs::path& dir) { return {dir.string(), 77, "toy", "is a toy run", true, 10}; }

// Runs `seg` on `loop` with a stop request after its `at`-th step (then withdrawn).
RunLoop::End run_stopped_at(RunLoop& loop, State& s, Segment seg, std::int64_t at) {
    seg.after_step = [at](std::int64_t done) {
        if (done == at) g_stop_requested.store(true);
        return true;
    };
    const RunLoop::End end = loop.run(s, seg);
    g_stop_requested.store(false);
    return end;
}

int lines(const fs::path& p) {
    const std::string t = rheo::test::slurp(p);
    return static_cast<int>(std::count(t.begin(), t.end(), '\n'));
}

}  // namespace

TEST(RunLoop, SegmentsShareTheRunsCountersAndSeriesRows) {
    const scenarios::OmpThreads one(1);
    const fs::path dir = rheo::test::temp_dir("run_loop_segments");
    Simulation sim = make();
    Toy toy;
    RunLoop loop(sim.model(), setup(dir), toy);
    Segment a;
    a.model = &sim.model();
    a.count = 25;
    EXPECT_EQ(loop.run(sim.state, a), RunLoop::End::done);
    Segment b = a;
    b.count = -1;  // until after_step ends it, on its 17th step
    int calls = 0;
    b.after_step = [&](std::int64_t done) { return ++calls, done < 17; };
    EXPECT_EQ(loop.run(sim.state, b), RunLoop::End::ended);
    EXPECT_EQ(calls, 17);
    EXPECT_EQ(loop.steps(), 42);
    EXPECT_EQ(loop.particle_steps(), 84);
    EXPECT_EQ(sim.state.step, 42);
    loop.series().commit();
    EXPECT_EQ(lines(dir / "series.csv"), 1 + 4);  // header, rows at steps 10, 20, 30, 40
    EXPECT_FALSE(fs::exists(dir / "checkpoint.ckpt"));  // checkpoint_interval = 0
}

TEST(RunLoop, StopRequestWritesACheckpointASecondLoopResumesFrom) {
    const scenarios::OmpThreads one(1);
    const fs::path dir = rheo::test::temp_dir("run_loop_stop");
    Simulation sim = make();
    Toy toy;
    toy.value = 2.5;
    Segment seg;
    seg.model = &sim.model();
    seg.count = 50;
    {
        RunLoop loop(sim.model(), setup(dir), toy);
        EXPECT_EQ(run_stopped_at(loop, sim.state, seg, 13), RunLoop::End::interrupted);
        EXPECT_EQ(loop.steps(), 13);
    }
    const Checkpoint c = read_checkpoint((dir / "checkpoint.ckpt").string());
    EXPECT_EQ(c.kind, "toy");
    EXPECT_EQ(c.case_hash, 77u);
    EXPECT_EQ(c.state.step, 13);
    EXPECT_NE(rheo::test::slurp(dir / "checkpoint.json").find("\"toy_done\": 13"), std::string::npos);
    Toy again;
    RunLoop resumed(sim.model(), setup(dir), again, &c);
    EXPECT_EQ(resumed.steps(), 13);
    EXPECT_EQ(resumed.particle_steps(), 26);
    double value = 0;
    std::int64_t done = 0;
    resumed.resume_records()("toy.value", value);
    resumed.resume_records()("toy.done", done);
    EXPECT_EQ(value, 2.5);
    EXPECT_EQ(done, 13);
    // A checkpoint of another kind is refused, naming both.
    RunLoopSetup other = setup(dir);
    other.kind = "run";
    other.kind_text = "is a plain run";
    try {
        RunLoop wrong(sim.model(), other, again, &c);
        FAIL() << "a checkpoint of another kind was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("of a 'toy' run, this case is a plain run"), std::string::npos)
            << e.what();
    }
}

TEST(RunLoop, FailedStepWritesTheSnapshotUnlessTheKindTakesIt) {
    const scenarios::OmpThreads one(1);
    const fs::path dir = rheo::test::temp_dir("run_loop_failure");
    for (const bool take : {false, true}) {
        Simulation sim = make();
        sim.state.vx[0] = NAN;  // the first step's checks fail
        Toy toy;
        toy.take = take;
        RunLoop loop(sim.model(), setup(dir), toy);
        Segment seg;
        seg.model = &sim.model();
        seg.count = 3;
        const RunLoop::End end = loop.run(sim.state, seg);
        EXPECT_EQ(end, take ? RunLoop::End::done : RunLoop::End::failed);
        EXPECT_EQ(toy.failures_taken, take ? 3 : 1);
        EXPECT_EQ(fs::exists(dir / "failure_snapshot.vtp"), !take);
        EXPECT_EQ(fs::exists(dir / "failure_state.ckpt"), !take);
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
}

// RunLoopSetup::timed: the same steps (bit for bit) as a recording loop, but no series.csv and
// no checkpoint, neither on the schedule (every 5 steps here) nor on a stop request.
TEST(RunLoop, TimedLoopStepsTheSameBitsAndWritesNothing) {
    const scenarios::OmpThreads one(1);
    const fs::path timed_dir = rheo::test::temp_dir("run_loop_timed");
    const fs::path ref_dir = rheo::test::temp_dir("run_loop_timed_ref");
    const std::vector<std::string> every_5 = {"output.checkpoint_interval=5e-5"};
    Simulation timed = make(every_5), ref = make(every_5);
    Toy a, b;
    RunLoopSetup ts = setup(timed_dir);
    ts.timed = true;
    RunLoop timed_loop(timed.model(), ts, a);
    RunLoop ref_loop(ref.model(), setup(ref_dir), b);
    Segment seg;
    seg.model = &timed.model();
    seg.count = 30;
    EXPECT_EQ(timed_loop.run(timed.state, seg), RunLoop::End::done);
    seg.model = &ref.model();
    EXPECT_EQ(ref_loop.run(ref.state, seg), RunLoop::End::done);
    EXPECT_EQ(timed_loop.steps(), 30);
    EXPECT_TRUE(fs::exists(ref_dir / "checkpoint.ckpt"));  // the schedule is due in this case
    EXPECT_FALSE(fs::exists(timed_dir / "checkpoint.ckpt"));
    EXPECT_FALSE(fs::exists(timed_dir / "series.csv"));
    EXPECT_FALSE(fs::exists(timed_dir / "series.csv.tmp"));
    for (int i = 0; i < timed.state.n; ++i) {
        EXPECT_EQ(timed.state.x[i], ref.state.x[i]);
        EXPECT_EQ(timed.state.vx[i], ref.state.vx[i]);
    }
    // A stop request ends the timed segment, still without a checkpoint.
    seg.model = &timed.model();
    EXPECT_EQ(run_stopped_at(timed_loop, timed.state, seg, 3), RunLoop::End::interrupted);
    EXPECT_EQ(timed_loop.steps(), 33);
    EXPECT_FALSE(fs::exists(timed_dir / "checkpoint.ckpt"));
}
