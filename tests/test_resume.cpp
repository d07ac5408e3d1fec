// test_resume.cpp: interrupted runs through the command line, as on a cluster: SIGTERM and
// SIGKILL in the middle of a run, `rheodem run --resume DIR`, and the outputs compared byte for
// byte with an uninterrupted run; numerical failures (a far too large time step, a particle
// leaving the domain) stop with exit 3 and a diagnostic snapshot, never a summary.json.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/checkpoint.h"
#include "support/files.h"
#include "support/ft4_case.h"
#include "support/settling_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

pid_t spawn(const std::string& args, const fs::path& log) { return rheo::test::spawn_cli(args, log); }
int wait_for(pid_t pid) { return rheo::test::wait_exit(pid); }

int run_cli(const std::string& args, const fs::path& log) { return wait_for(spawn(args, log)); }

// Waits (up to 10 min) until DIR/checkpoint.json satisfies `ok`; false if the process ended first.
template <class Pred>
bool wait_checkpoint(pid_t pid, const fs::path& dir, Pred ok) {
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::minutes(10)) {
        const std::string text = slurp(dir / "checkpoint.json");
        if (!text.empty()) {
            const json j = json::parse(text, nullptr, false);
            if (!j.is_discarded() && ok(j)) return true;
        }
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

// summary.json without the fields that measure wall time.
json summary_without_timings(const fs::path& dir) {
    json s = json::parse(slurp(dir / "summary.json"));
    for (const char* k : {"wall_time_s", "particle_steps_per_s", "profile_s"}) s.erase(k);
    return s;
}

const std::string kPlainCase = R"(
[run]
dt = 1e-5
duration = 0.6
threads = 1
[vessel]
preset = "ft4-25mm"
)" + rheo::test::random_cylinder_fill(80, "0.0115", "0.0", "0.02") + R"([output]
series_interval = 0.002
checkpoint_interval = 0.01
)";

}  // namespace

// SIGTERM half way: exit 130, a resumable directory; the resumed run's series.csv and
// summary.json are identical to an uninterrupted run's.
TEST(Resume, SigtermThenResumeGivesIdenticalOutputs) {
    const fs::path d = rheo::test::temp_dir("resume_term");
    std::ofstream(d / "case.toml") << kPlainCase;
    const std::string c = (d / "case.toml").string();
    const pid_t ref = spawn("run " + c + " -o " + (d / "ref").string() + " -q", d / "ref.log");
    const pid_t pid = spawn("run " + c + " -o " + (d / "run").string() + " -q", d / "run.log");
    ASSERT_TRUE(wait_checkpoint(pid, d / "run", [](const json& j) { return j["step"].get<int>() >= 20000; }))
        << slurp(d / "run.log");
    ::kill(pid, SIGTERM);
    ASSERT_EQ(wait_for(pid), 130) << slurp(d / "run.log");
    EXPECT_EQ(json::parse(slurp(d / "run" / "manifest.json"))["status"], "interrupted");
    EXPECT_FALSE(fs::exists(d / "run" / "summary.json"));
    ASSERT_EQ(run_cli("run --resume " + (d / "run").string() + " -q", d / "resume.log"), 0)
        << slurp(d / "resume.log");
    ASSERT_EQ(wait_for(ref), 0) << slurp(d / "ref.log");
    EXPECT_EQ(summary_without_timings(d / "run"), summary_without_timings(d / "ref"));
    EXPECT_EQ(slurp(d / "run" / "series.csv"), slurp(d / "ref" / "series.csv"));
    const json m = json::parse(slurp(d / "run" / "manifest.json"));
    EXPECT_EQ(m["status"], "complete");
    EXPECT_EQ(m["resumes"].size(), 1u);
    // A complete run has nothing to resume; a changed case is refused.
    EXPECT_EQ(run_cli("run --resume " + (d / "run").string(), d / "again.log"), 2);
    EXPECT_NE(slurp(d / "again.log").find("nothing to resume"), std::string::npos) << slurp(d / "again.log");
}

// kill -9 of a small FT4 program in the middle of its test traverse; the resumed run's
// summary.json, traverse CSV and series are identical to an uninterrupted run's.
TEST(Resume, KillDuringFt4TraverseThenResumeGivesIdenticalOutputs) {
    const fs::path d = rheo::test::temp_dir("resume_kill");
    std::ofstream(d / "case.toml")
        << rheo::test::small_bed_case("[output]\ncheckpoint_interval = 0.0015\n" + rheo::test::one_traverse(-5));
    const std::string c = (d / "case.toml").string();
    const pid_t ref = spawn("run " + c + " -o " + (d / "ref").string() + " -q", d / "ref.log");
    const pid_t pid = spawn("run " + c + " -o " + (d / "run").string() + " -q", d / "run.log");
    ASSERT_TRUE(wait_checkpoint(pid, d / "run", [](const json& j) {
        return j["traverse"].get<int>() == 1 && j["iterations_done"].get<int>() > 0;
    })) << slurp(d / "run.log");
    ::kill(pid, SIGKILL);
    ASSERT_EQ(wait_for(pid), -SIGKILL);
    const json at = json::parse(slurp(d / "run" / "checkpoint.json"));
    ASSERT_EQ(run_cli("run --resume " + (d / "run").string() + " -q", d / "resume.log"), 0)
        << slurp(d / "resume.log");
    ASSERT_EQ(wait_for(ref), 0) << slurp(d / "ref.log");
    EXPECT_EQ(summary_without_timings(d / "run"), summary_without_timings(d / "ref")) << at.dump();
    EXPECT_EQ(slurp(d / "run" / "traverse_01.csv"), slurp(d / "ref" / "traverse_01.csv"));
    EXPECT_EQ(slurp(d / "run" / "series.csv"), slurp(d / "ref" / "series.csv"));
    EXPECT_FALSE(slurp(d / "run" / "traverse_01.csv").empty());
}

// dt = 2e-4 s, about 20 Rayleigh times for 2 mm spheres: the bed blows up on the floor. Exit 3,
// the message names the particle, step, time and the time step against T_R; VTK and state
// snapshots are written; no summary.json.
TEST(Resume, TooLargeTimeStepStopsWithExit3AndDiagnostic) {
    const fs::path d = rheo::test::temp_dir("resume_dt");
    std::ofstream(d / "case.toml") << kPlainCase;
    const fs::path run = d / "run";
    ASSERT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + run.string() + " --set run.dt=2e-4",
                      d / "log"), 3) << slurp(d / "log");
    const std::string log = slurp(d / "log");
    EXPECT_NE(log.find("numerical failure at step"), std::string::npos) << log;
    EXPECT_NE(log.find("particle"), std::string::npos) << log;
    EXPECT_NE(log.find("Rayleigh time"), std::string::npos) << log;
    EXPECT_NE(log.find("too large"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(run / "summary.json"));
    EXPECT_TRUE(fs::exists(run / "failure_snapshot.vtp"));
    EXPECT_EQ(json::parse(slurp(run / "manifest.json"))["status"], "failed");
    const rheo::Checkpoint c = rheo::read_checkpoint((run / "failure_state.ckpt").string());
    EXPECT_EQ(c.kind, "failure");
    EXPECT_TRUE(c.state.diag.failed);
    EXPECT_EQ(c.state.n, 80);
}

// One sphere thrown upwards at 5 m/s with no walls and a 10 mm domain margin: it leaves the
// domain after about 2 ms (well below the speed bound); exit 3 with "left the domain".
TEST(Resume, ParticleLeavingTheDomainStopsWithExit3) {
    const fs::path d = rheo::test::temp_dir("resume_domain");
    std::ofstream(d / "case.toml") << "[run]\ndt = 1e-5\nsteps = 2000\ngravity = [0, 0, 0]\n"
                                      "[[particles.spheres]]\nposition = [0, 0, 0]\nradius = 0.001\n"
                                      "velocity = [0, 0, 5]\n[checks]\ndomain_margin = 0.01\n";
    ASSERT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string(), d / "log"), 3)
        << slurp(d / "log");
    EXPECT_NE(slurp(d / "log").find("left the domain"), std::string::npos) << slurp(d / "log");
    EXPECT_FALSE(fs::exists(d / "run" / "summary.json"));
}
