// test_cli.cpp: `rheodem` end to end as a user runs it: exit codes and the run directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/files.h"
#include "support/settling_case.h"

namespace fs = std::filesystem;

using rheo::test::slurp;

namespace {

fs::path temp_dir(const std::string& name) { return rheo::test::temp_dir("cli_" + name); }


// Runs the CLI; returns its exit code, stderr+stdout into `out`.
int run_cli(const std::string& args, std::string* out = nullptr) {
    const fs::path log = fs::temp_directory_path() / ("rheodem_cli_log_" + std::to_string(::getpid()));
    const std::string cmd = std::string(RHEODEM_EXE) + " " + args + " > " + log.string() + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (out) *out = slurp(log);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

const std::string kCase = std::string(rheo::test::kSettlingCase) +
                          "[output]\nseries_interval = 0.005\nvtk_interval = 0.01\n";

// 50 spheres of 2 mm to fill the 25 mm vessel (a program is appended).
const char* kFill50 = "[run]\ndt = 1e-5\n[vessel]\npreset = \"ft4-25mm\"\n[particles.fill]\ncount = 50\n"
                      "diameter = 0.002\n";

}  // namespace

TEST(Cli, RunWritesCompleteRunDirectory) {
    const fs::path d = temp_dir("ok");
    std::ofstream(d / "case.toml") << kCase;
    std::string out;
    ASSERT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string(), &out), 0) << out;
    const auto manifest = nlohmann::json::parse(slurp(d / "run" / "manifest.json"));
    EXPECT_EQ(manifest["status"], "complete");
    EXPECT_EQ(manifest["seed"], 1);
    EXPECT_TRUE(manifest.contains("git_revision"));
    EXPECT_DOUBLE_EQ(manifest["config"]["pairs"]["particle-particle"]["restitution"].get<double>(), 0.85);
    // `validate --resolved` prints the configuration the run recorded.
    ASSERT_EQ(run_cli("validate " + (d / "case.toml").string() + " --resolved", &out), 0) << out;
    EXPECT_EQ(nlohmann::json::parse(out), manifest["config"]) << out;
    const auto summary = nlohmann::json::parse(slurp(d / "run" / "summary.json"));
    EXPECT_EQ(summary["particles"], 50);
    EXPECT_EQ(summary["steps"], 2000);
    const std::string series = slurp(d / "run" / "series.csv");
    EXPECT_EQ(series.rfind("time_s,kinetic_energy_J", 0), 0u);
    EXPECT_GE(std::count(series.begin(), series.end(), '\n'), 5);
    EXPECT_TRUE(fs::exists(d / "run" / "particles.pvd"));
    EXPECT_TRUE(fs::exists(d / "run" / "vtk" / "particles_000002.vtp"));
    // No temporary files left behind.
    for (const auto& e : fs::recursive_directory_iterator(d / "run"))
        EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST(Cli, SameSeedSameBits) {
    const fs::path d = temp_dir("det");
    std::ofstream(d / "case.toml") << kCase;
    ASSERT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "a").string() + " --threads 1"), 0);
    ASSERT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "b").string() + " --threads 2"), 0);
    EXPECT_EQ(slurp(d / "a" / "series.csv"), slurp(d / "b" / "series.csv"));
}

TEST(Cli, BadInputExitsTwoAndLeavesNoRunDirectory) {
    const fs::path d = temp_dir("bad");
    std::ofstream(d / "case.toml") << std::string(kCase) + "[pairs.particle-particle]\nrestitution = 1.5\n";
    std::string out;
    EXPECT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string(), &out), 2);
    EXPECT_NE(out.find("pairs.particle-particle.restitution"), std::string::npos) << out;
    EXPECT_NE(out.find("case.toml:"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(d / "run"));
    EXPECT_EQ(run_cli("run " + (d / "missing.toml").string() + " -o " + (d / "run").string(), &out), 2);
    EXPECT_NE(out.find("cannot open"), std::string::npos) << out;
    EXPECT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string() +
                      " --set contact.normal=hooke", &out), 2);
    EXPECT_EQ(run_cli("bogus", &out), 2);
}

TEST(Cli, BenchRejectsABadWindowOverrideBeforePreparing) {
    // `rheodem bench --set` is checked before the (minutes long) bed preparation: exit 2, the
    // key named, nothing prepared in the cache.
    const fs::path d = temp_dir("bench_set");
    const std::string bench_case = std::string(RHEO_SOURCE_DIR) + "/bench/ft4-bench.toml";
    std::string out;
    EXPECT_EQ(run_cli("bench --case " + bench_case + " --cache " + (d / "cache").string() +
                      " --window --steps 1 --set neighbor.sort_interval=-5", &out), 2);
    EXPECT_NE(out.find("neighbor.sort_interval"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(d / "cache")) << "nothing may be prepared for a bad override";
}

TEST(Cli, ValidateAndVersion) {
    const fs::path d = temp_dir("val");
    std::ofstream(d / "case.toml") << kCase;
    std::string out;
    EXPECT_EQ(run_cli("validate " + (d / "case.toml").string(), &out), 0) << out;
    EXPECT_NE(out.find("valid"), std::string::npos);
    EXPECT_EQ(run_cli("--version", &out), 0);
    EXPECT_NE(out.find("rheodem"), std::string::npos);
    EXPECT_EQ(run_cli("run --help", &out), 0);
    EXPECT_NE(out.find("--set"), std::string::npos);
}

// `validate` refuses what `run` would refuse, through the same pre-flight check (run/preflight.h),
// and `run` refuses it before writing anything: the case, a downward traverse whose stop
// is above its start, used to validate and then fail in `run` after the fill and settle, leaving
// a "failed" run directory.
TEST(Cli, ValidateRefusesWhatRunRefusesAndRunLeavesNoDirectory) {
    const fs::path d = temp_dir("preflight");
    std::ofstream(d / "case.toml") << std::string(kFill50) + "[program]\npreset = \"custom\"\n"
                                      "[[program.step]]\nkind = \"fill\"\n[[program.step]]\nkind = \"settle\"\n"
                                      "[[program.step]]\nkind = \"traverse\"\nstart_height = 0.01\n"
                                      "stop_height = 0.02\n";
    std::string val, run;
    EXPECT_EQ(run_cli("validate " + (d / "case.toml").string(), &val), 2) << val;
    EXPECT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string(), &run), 2) << run;
    EXPECT_FALSE(fs::exists(d / "run")) << "a refused program leaves no run directory";
    for (const std::string* out : {&val, &run}) {
        EXPECT_NE(out->find("case.toml: program step 3 of 3 (traverse"), std::string::npos) << *out;
        EXPECT_NE(out->find("does not go down"), std::string::npos) << *out;
    }
    // The same message from both commands (one code path).
    EXPECT_EQ(val, run);
    // A blade tip speed in mm/s, and the key that allows a fast blade.
    std::ofstream(d / "fast.toml") << std::string(kFill50) + "[program]\npreset = \"paper\"\ntest_tip_speed = 100\n";
    EXPECT_EQ(run_cli("validate " + (d / "fast.toml").string(), &val), 2) << val;
    EXPECT_NE(val.find("program.test_tip_speed = 100 m/s"), std::string::npos) << val;
    EXPECT_EQ(run_cli("validate " + (d / "fast.toml").string() + " --set checks.allow_fast_blade=true", &val), 0)
        << val;
}

// `validate` of a program run describes the program instead of the "0 steps" of run.duration.
TEST(Cli, ValidateDescribesAProgram) {
    const fs::path d = temp_dir("val_program");
    std::ofstream(d / "case.toml") << std::string(kFill50) + "[program]\npreset = \"paper\"\n";
    std::string out;
    ASSERT_EQ(run_cli("validate " + (d / "case.toml").string(), &out), 0) << out;
    EXPECT_NE(out.find("FT4 program 'paper' (3 program steps: 1 fill, 1 settle, 1 test; 1 traverse; at most "),
              std::string::npos) << out;
    EXPECT_EQ(out.find("0 steps"), std::string::npos) << out;
}

// What is suspicious but not wrong is warned about on stderr and listed in summary.json
// `warnings`: the case's own warnings (here a sphere starting at 5e5 rad/s, |w| R = 500 m/s;
// 1e12 rad/s is out of the plausible range) and the run's: an
// overlap above half of checks.max_overlap (a sphere dropped at 1 m/s, max_overlap 0.05) and a
// spin beyond checks.max_speed / radius, each with the particle, time and place.
TEST(Cli, WarningsGoToStderrAndSummary) {
    const fs::path d = temp_dir("warnings");
    std::ofstream(d / "case.toml") << "[run]\ndt = 1e-5\nduration = 0.01\n[[walls]]\nname = \"floor\"\n"
                                      "[[particles.spheres]]\nposition = [0, 0, 0.001]\nradius = 0.001\n"
                                      "angular_velocity = [0, 0, 5e5]\n"
                                      "[[particles.spheres]]\nposition = [0.01, 0, 0.003]\nradius = 0.001\n"
                                      "velocity = [0, 0, -1.0]\n[checks]\nmax_overlap = 0.05\n";
    std::string out;
    ASSERT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string() + " -q", &out), 0) << out;
    const auto summary = nlohmann::json::parse(slurp(d / "run" / "summary.json"));
    ASSERT_TRUE(summary["warnings"].is_array()) << summary.dump(2);
    const auto w = summary["warnings"].get<std::vector<std::string>>();
    ASSERT_EQ(w.size(), 3u) << summary["warnings"].dump(2);
    EXPECT_NE(w[0].find("particle 0 starts spinning at 5e+05 rad/s"), std::string::npos) << w[0];
    EXPECT_NE(w[1].find("above half of checks.max_overlap = 0.05: particle 1 at (0.01, 0, "), std::string::npos)
        << w[1];
    EXPECT_NE(w[1].find(" at t = "), std::string::npos) << w[1];
    EXPECT_NE(w[2].find("a spin of 5e+05 rad/s"), std::string::npos) << w[2];
    EXPECT_NE(w[2].find("particle 0 at (0, 0, 0.001) m at t = 1e-05 s"), std::string::npos) << w[2];
    for (const std::string& x : w) EXPECT_NE(out.find("warning: " + x), std::string::npos) << out;
    // The tracking changes no result: the same series with the default max_overlap (0.5, whose
    // half this overlap does not reach: the spin warnings only).
    ASSERT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run2").string() +
                      " -q --set checks.max_overlap=0.5", &out), 0) << out;
    EXPECT_EQ(nlohmann::json::parse(slurp(d / "run2" / "summary.json"))["warnings"].size(), 2u);
    EXPECT_EQ(slurp(d / "run" / "series.csv"), slurp(d / "run2" / "series.csv"));
}

TEST(Cli, NumericalBlowUpExitsThreeWithoutSummary) {
    const fs::path d = temp_dir("blow");
    // dt far above the Rayleigh time: the bed explodes.
    std::ofstream(d / "case.toml") << std::string(kCase);
    std::string out;
    EXPECT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string() +
                      " --set run.dt=2e-3 --set run.duration=0.5", &out), 3) << out;
    EXPECT_NE(out.find("numerical failure"), std::string::npos) << out;
    EXPECT_NE(out.find("Rayleigh"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(d / "run" / "summary.json"));
    const auto manifest = nlohmann::json::parse(slurp(d / "run" / "manifest.json"));
    EXPECT_EQ(manifest["status"], "failed");
    EXPECT_TRUE(fs::exists(d / "run" / "failure_snapshot.vtp"));
}

TEST(Cli, ParticleFileInput) {
    const fs::path d = temp_dir("file");
    std::ofstream(d / "bed.csv") << "# a bed\nid,x,y,z,radius,vz\n7,0,0,0.002,0.001,0\n9,0.005,0,0.002,0.001,-0.1\n";
    std::ofstream(d / "case.toml") << "[run]\ndt = 1e-5\nsteps = 100\n[vessel]\npreset = \"ft4-25mm\"\n"
                                      "[[particles.files]]\npath = \"bed.csv\"\n";
    std::string out;
    ASSERT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string(), &out), 0) << out;
    const auto summary = nlohmann::json::parse(slurp(d / "run" / "summary.json"));
    EXPECT_EQ(summary["particles"], 2);
    std::ofstream(d / "bad.csv") << "x,y,z,radius\n0,0,abc,0.001\n";
    std::ofstream(d / "case2.toml") << "[run]\ndt = 1e-5\nsteps = 100\n[[particles.files]]\npath = \"bad.csv\"\n";
    EXPECT_EQ(run_cli("run " + (d / "case2.toml").string() + " -o " + (d / "run2").string(), &out), 2);
    EXPECT_NE(out.find("bad.csv:2"), std::string::npos) << out;
    EXPECT_NE(out.find("'z'"), std::string::npos) << out;
}

// A --set value with a line break used to lose the rest silently; a tiny radius from --set used to
// crash the neighbour build with a manifest left at "running". Both are bad input now: exit 2.
TEST(Cli, SetWithALineBreakOrATinyRadiusExits2) {
    const fs::path d = temp_dir("set_bad");
    std::ofstream(d / "case.toml") << kCase;
    std::string out;
    EXPECT_EQ(run_cli("validate " + (d / "case.toml").string() + " --set 'run.duration=0.01\nrun.dt=1'", &out), 2)
        << out;
    EXPECT_NE(out.find("error: --set 'run.duration=0.01': contains a line break"), std::string::npos) << out;
    EXPECT_EQ(run_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string() +
                      " --set particles.random.diameter=1e-120", &out), 2) << out;
    EXPECT_NE(out.find("particles.random.diameter"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(d / "run" / "summary.json"));
}

// SIGTERM (as a cluster scheduler sends): the run stops after the current step, writes the
// partial series, marks the manifest "interrupted" and exits 130; no summary.json.
TEST(Cli, SigtermGivesExit130AndInterruptedManifest) {
    const fs::path d = temp_dir("term");
    std::ofstream(d / "case.toml") << std::string(kCase);
    const fs::path log = d / "log";
    const std::string cmd = std::string(RHEODEM_EXE) + " run " + (d / "case.toml").string() + " -o " +
                            (d / "run").string() + " --set run.duration=1000 > " + log.string() +
                            " 2>&1 & pid=$!; sleep 1.5; kill -TERM $pid; wait $pid; echo rc=$? >> " +
                            log.string();
    ASSERT_EQ(std::system(("bash -c '" + cmd + "'").c_str()), 0);
    const std::string out = slurp(log);
    EXPECT_NE(out.find("rc=130"), std::string::npos) << out;
    const auto manifest = nlohmann::json::parse(slurp(d / "run" / "manifest.json"));
    EXPECT_EQ(manifest["status"], "interrupted");
    EXPECT_TRUE(fs::exists(d / "run" / "series.csv"));
    EXPECT_FALSE(fs::exists(d / "run" / "summary.json"));
}
