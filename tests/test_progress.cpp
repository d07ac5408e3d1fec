// test_progress.cpp: progress reports (run/progress.h): the text of a line, and the reports a
// callback gets from a small FT4 program run (fill, settle, a traverse down and one back up): every phase
// ends with a report, the whole program's fraction grows to 1 and its ETA to 0, an ETA that
// counts a settle is marked as an upper bound, and a stop requested from the callback ends the
// run as SIGINT does (exit 130, resumable).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "core/stop_flag.h"
#include "run/progress.h"
#include "run/run_case.h"
#include "support/ft4_case.h"

namespace fs = std::filesystem;
using namespace rheo;

namespace {

fs::path dir_of(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("rheodem_progress_" + std::to_string(::getpid())) / name;
    fs::remove_all(p);
    fs::create_directories(p.parent_path());
    return p;
}

// A custom program on 300 spheres (fill, settle, a test traverse down and one back up), quiet.
RunOptions paper_run(const std::string& name) {
    const fs::path d = dir_of(name);
    const fs::path c = d.string() + ".toml";
    std::ofstream(c) << test::small_bed_case(
        std::string("[program]\npreset = \"custom\"\nstop_height = 0.003\nstart_clearance = 0.001\n") +
        test::kFillAndSettleSteps +
        "[[program.step]]\nkind = \"traverse\"\nlabel = \"test\"\ntest_number = 1\ndirection = \"down\"\n"
        "helix_angle_deg = -5\n"
        "[[program.step]]\nkind = \"traverse\"\nlabel = \"back-up\"\ndirection = \"up\"\nhelix_angle_deg = 5\n");
    RunOptions o;
    o.case_path = c.string();
    o.out_dir = d.string();
    o.quiet = true;
    return o;
}

}  // namespace

TEST(Progress, DurationsReadAsAPersonWritesThem) {
    EXPECT_EQ(format_duration(0), "0 s");
    EXPECT_EQ(format_duration(42.4), "42 s");
    EXPECT_EQ(format_duration(185), "3 min 05 s");
    EXPECT_EQ(format_duration(7620), "2 h 07 min");
    EXPECT_EQ(format_duration(-1), "?");
}

TEST(Progress, LineNamesPhaseFractionAndBothEtas) {
    ProgressReport r;
    r.phase = "settle";
    r.phase_fraction = 0.25;
    r.phase_eta_s = 30;
    r.phase_eta_bound = true;
    r.time_s = 0.05;
    r.elapsed_s = 10;
    r.note = "blade 12.00 mm";
    r.whole = true;
    r.run_fraction = 0.1;
    r.run_eta_s = 200;
    r.run_eta_bound = true;
    const std::string plain = progress_line(r, false);
    EXPECT_EQ(plain, "  settle  25.0%  t = 0.0500 s  blade 12.00 mm  elapsed 10 s  ETA <= 30 s  | program 10%  "
                     "ETA <= 3 min 20 s");
    const std::string bar = progress_line(r, true);
    EXPECT_NE(bar.find("[#######.......................]"), std::string::npos) << bar;
    r.whole = false;
    r.phase_eta_s = -1;
    EXPECT_EQ(progress_line(r, false), "  settle  25.0%  t = 0.0500 s  blade 12.00 mm  elapsed 10 s  ETA ?");
}

TEST(Progress, CallbackSeesEveryPhaseEndAndTheProgramFinish) {
    RunOptions o = paper_run("paper");
    std::vector<ProgressReport> reps;
    o.on_progress = [&](const ProgressReport& r) { reps.push_back(r); };
    ASSERT_EQ(run_case(o), 0);
    std::vector<ProgressReport> ends;
    for (const ProgressReport& r : reps)
        if (r.phase_done) ends.push_back(r);
    ASSERT_EQ(ends.size(), 3u);  // (no program.pause)
    EXPECT_EQ(ends[0].phase, "settle");
    EXPECT_EQ(ends[1].phase, "test");
    EXPECT_EQ(ends[2].phase, "back-up");
    for (std::size_t i = 0; i < ends.size(); ++i) {
        EXPECT_TRUE(ends[i].whole);
        EXPECT_DOUBLE_EQ(ends[i].phase_fraction, 1.0);
        EXPECT_EQ(ends[i].phase_eta_s, 0.0);
        EXPECT_GE(ends[i].run_fraction, 0.0);
        EXPECT_FALSE(ends[i].run_eta_bound) << "no settle is left after phase " << i;
        if (i > 0) {
            EXPECT_GT(ends[i].run_fraction, ends[i - 1].run_fraction);
            EXPECT_GT(ends[i].steps, ends[i - 1].steps);
        }
    }
    EXPECT_DOUBLE_EQ(ends.back().run_fraction, 1.0);
    EXPECT_EQ(ends.back().run_eta_s, 0.0);
    // Reports during settling, once the rate is known, say that the ETA is at most that.
    for (const ProgressReport& r : reps)
        if (r.phase == "settle" && !r.phase_done && r.phase_eta_s >= 0) {
            EXPECT_TRUE(r.phase_eta_bound);
            EXPECT_TRUE(r.run_eta_bound);
        }
}

TEST(Progress, StopFromTheCallbackLeavesAResumableRun) {
    RunOptions o = paper_run("stopped");
    o.on_progress = [](const ProgressReport& r) {
        if (r.phase_done && r.phase == "settle") g_stop_requested.store(true);
    };
    const int rc = run_case(o);
    g_stop_requested.store(false);
    ASSERT_EQ(rc, 130);
    EXPECT_TRUE(fs::exists(fs::path(o.out_dir) / "checkpoint.ckpt"));
    std::string why;
    EXPECT_TRUE(can_resume(o, &why)) << why;
}
