// test_calibrate_cli.cpp: `rheodem calibrate` end to end on the tiny FT4 case of the study tests
// (100 spheres, one fast downward test, well under a second per case): the blade friction
// calibrated to a flow energy, 7 simulations with --jobs 2 (shared beds within a round); the
// outputs; SIGKILL of the whole process group during round 1, then --resume: the same
// posterior.csv, calibration.json, convergence.csv and best.toml bytes as an uninterrupted run;
// a fresh run into the used directory refused; a bad file exit 2.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "support/files.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("calibrate_cli"); }

std::string exe() { return RHEODEM_EXE; }

fs::path write_files() {
    std::ofstream(root() / "base.toml") << rheo::test::kTinyStudyBase;
    const fs::path p = root() / "cal.toml";
    std::ofstream(p) << "[calibration]\nbase_case = \"base.toml\"\nbudget = 7\ninitial = 4\nbatch = 1\nseed = 3\n"
                        "[[parameters]]\nkey = \"pairs.particle-blade.friction\"\nlabel = \"mu_blade\"\nlow = 0.1\n"
                        "high = 0.6\n[[targets]]\nresponse = \"flow_energy_mJ\"\nvalue = 10.0\nsd = 0.3\n";
    return p;
}

int sh(const std::string& cmd, std::string* log = nullptr) {
    return rheo::test::shell(cmd, root() / "last.log", log);
}

}  // namespace

TEST(CalibrateCli, RunsEndToEndAndResumesAfterAKillWithTheSameBits) {
    const fs::path cal = write_files();
    const fs::path ref = root() / "ref", dir = root() / "killed";
    std::string log;
    ASSERT_EQ(sh(exe() + " calibrate " + cal.string() + " -o " + ref.string() + " --jobs 2", &log), 0) << log;
    for (const char* f : {"calibration.json", "posterior.csv", "convergence.csv", "best.toml", "plan.json",
                          "rounds/r000.json", "rounds/r000/results.csv"})
        EXPECT_TRUE(fs::exists(ref / f)) << f;
    const auto j = nlohmann::json::parse(slurp(ref / "calibration.json"));
    EXPECT_EQ(j["simulations"], 7);
    EXPECT_EQ(j["parameters"][0]["label"], "mu_blade");
    const double q05 = j["parameters"][0]["q05"], q95 = j["parameters"][0]["q95"];
    EXPECT_LT(0.1, q05);
    EXPECT_LT(q05, q95);
    EXPECT_LT(q95, 0.6);
    ASSERT_FALSE(j["targets"][0]["simulated_mean"].is_null());  // the verification run
    // best.toml is a valid case with the MAP friction.
    const rheo::LoadedConfig best = rheo::load_config_file((ref / "best.toml").string(), {});
    EXPECT_DOUBLE_EQ(best.resolved["pairs"]["particle-blade"]["friction"].get<double>(),
                     j["parameters"][0]["map"].get<double>());

    // Killed (the whole process group, as a lost node) once round 1's study exists, then resumed.
    const pid_t pid = rheo::test::spawn_group(exe() + " calibrate " + cal.string() + " -o " + dir.string() + " -q --jobs 2 > " +
                                  dir.string() + ".log 2>&1");
    ASSERT_GT(pid, 0);
    const auto t0 = std::chrono::steady_clock::now();
    while (!fs::exists(dir / "rounds" / "r001" / "study.json") &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ::kill(-pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_FALSE(fs::exists(dir / "calibration.json"));
    // A fresh run into it is refused (exit 2, nothing overwritten).
    EXPECT_EQ(sh(exe() + " calibrate " + cal.string() + " -o " + dir.string(), &log), 2) << log;
    EXPECT_NE(log.find("--resume"), std::string::npos) << log;
    ASSERT_EQ(sh(exe() + " calibrate " + cal.string() + " -o " + dir.string() + " --resume --jobs 2", &log), 0)
        << log;
    for (const char* f : {"calibration.json", "posterior.csv", "convergence.csv", "rounds/r001.json",
                          "rounds/r003.json"})
        EXPECT_EQ(slurp(ref / f), slurp(dir / f)) << f;
    // best.toml names its calibration file and base case, the same for both.
    EXPECT_EQ(slurp(ref / "best.toml"), slurp(dir / "best.toml"));
}

TEST(CalibrateCli, BadFileIsExitTwo) {
    write_files();
    const fs::path p = root() / "bad.toml";
    std::ofstream(p) << "[calibration]\nbase_case = \"base.toml\"\n[[parameters]]\nkey = \"pairs.particle-blade.friction\"\n"
                        "low = 0.1\nhigh = 0.6\nscale = \"log\"\n[[targets]]\nresponse = \"bfe_mJ\"\nvalue = 1\nsd = 0\n";
    std::string log;
    EXPECT_EQ(sh(exe() + " calibrate " + p.string() + " -o " + (root() / "bad").string(), &log), 2) << log;
    EXPECT_NE(log.find("sd"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(root() / "bad"));
}
