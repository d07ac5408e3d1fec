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

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "calibrate/curve_target.h"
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

namespace {

// Cases of a calibration directory that filled their bed (case_status.json from_bed empty).
int fills(const fs::path& dir, int* cases) {
    int n = 0;
    *cases = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir / "rounds"))
        if (e.path().filename() == "case_status.json") {
            ++*cases;
            if (nlohmann::json::parse(slurp(e.path())).value("from_bed", "x").empty()) ++n;
        }
    return n;
}

}  // namespace

// The blade friction does not change the bed: with replicates = 1 every case of every round
// starts from the one bed round 0 filled (1 fill for 5 cases), and gives the same bits as a
// calibration that fills every case's bed (reuse_beds = false).
TEST(CalibrateCli, BedsOfEarlierRoundsAreReusedWithTheSameBits) {
    std::ofstream(root() / "base.toml") << rheo::test::kTinyStudyBase;
    const fs::path cal = root() / "reuse.toml";
    const std::string body = "base_case = \"base.toml\"\nbudget = 5\ninitial = 3\nbatch = 1\nseed = 5\n"
                             "[[parameters]]\nkey = \"pairs.particle-blade.friction\"\nlabel = \"mu_blade\"\n"
                             "low = 0.1\nhigh = 0.6\n[[targets]]\nresponse = \"flow_energy_mJ\"\nvalue = 10.0\n"
                             "sd = 0.3\n";
    const fs::path reuse = root() / "reuse", full = root() / "full";
    std::string log;
    std::ofstream(cal) << "[calibration]\n" << body;
    ASSERT_EQ(sh(exe() + " calibrate " + cal.string() + " -o " + reuse.string() + " -q --jobs 2", &log), 0) << log;
    std::ofstream(cal) << "[calibration]\nreuse_beds = false\n" << body;
    ASSERT_EQ(sh(exe() + " calibrate " + cal.string() + " -o " + full.string() + " -q --jobs 2", &log), 0) << log;
    int cases = 0;
    EXPECT_EQ(fills(reuse, &cases), 1);
    EXPECT_EQ(cases, 5);
    EXPECT_EQ(fills(full, &cases), 5);
    EXPECT_EQ(cases, 5);
    // Round 1 and later started from round 0's bed.
    const auto st = nlohmann::json::parse(slurp(reuse / "rounds/r001/cases/p0000_r00/case_status.json"));
    EXPECT_NE(st["from_bed"].get<std::string>().find("r000"), std::string::npos) << st.dump();
    for (const char* f : {"rounds/r000.json", "rounds/r001.json", "rounds/r002.json",
                          "calibration.json", "posterior.csv", "convergence.csv", "best.toml"})
        EXPECT_EQ(slurp(reuse / f), slurp(full / f)) << f;
}

// A curve target on a real traverse: two bins of test 1's energy gradient, placed inside the bed
// from a probe run; the round files hold each case's bin means of its traverse_01.csv.
TEST(CalibrateCli, EnergyGradientCurveTargetOnARealTraverse) {
    std::ofstream(root() / "base.toml") << rheo::test::kTinyStudyBase;
    std::string log;
    const fs::path probe = root() / "probe";
    ASSERT_EQ(sh(exe() + " run " + (root() / "base.toml").string() + " -o " + probe.string() +
                     " -q --set pairs.particle-blade.friction=0.3",
                 &log),
              0)
        << log;
    std::vector<double> h, g;
    ASSERT_TRUE(rheo::calibrate::read_test_curve(probe.string(), 1, h, g));
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < h.size(); ++i) {
        lo = std::min(lo, h[i]);
        if (g[i] != 0) hi = std::max(hi, h[i]);
    }
    ASSERT_GT(hi, lo);
    const double c1 = lo + 0.25 * (hi - lo), c2 = lo + 0.75 * (hi - lo), w = 0.5 * (hi - lo);
    std::string points = "points = [";
    for (double c : {c1, c2}) {
        const double v = rheo::calibrate::bin_mean(h, g, {1, c, 0.5 * w});
        points += "[" + std::to_string(c) + ", " + std::to_string(v) + ", " + std::to_string(0.1 * v + 0.01) + "],";
    }
    points.back() = ']';
    const fs::path cal = root() / "curve.toml";
    std::ofstream(cal) << "[calibration]\nbase_case = \"base.toml\"\nbudget = 4\ninitial = 3\nseed = 2\n"
                          "[[parameters]]\nkey = \"pairs.particle-blade.friction\"\nlow = 0.1\nhigh = 0.6\n"
                          "[[targets]]\ncurve = \"energy_gradient\"\ntest = 1\nbin_mm = "
                       << std::to_string(w) << "\n" << points << "\n";
    const fs::path dir = root() / "curve";
    ASSERT_EQ(sh(exe() + " calibrate " + cal.string() + " -o " + dir.string() + " -q --jobs 2", &log), 0) << log;
    const auto j = nlohmann::json::parse(slurp(dir / "calibration.json"));
    ASSERT_EQ(j["targets"].size(), 2u);
    const std::string name = rheo::calibrate::curve_bin_response(1, std::stod(std::to_string(c1)));
    EXPECT_EQ(j["targets"][0]["response"], name);
    EXPECT_TRUE(j["targets"][0]["predicted_at_map"].is_number());
    const auto r0 = nlohmann::json::parse(slurp(dir / "rounds/r000.json"));
    ASSERT_TRUE(rheo::calibrate::read_test_curve((dir / "rounds/r000/cases/p0001_r00").string(), 1, h, g));
    EXPECT_EQ(r0["points"][1]["responses"][name][0].get<double>(),
              rheo::calibrate::bin_mean(h, g, {1, std::stod(std::to_string(c1)), 0.5 * std::stod(std::to_string(w))}));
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
