// test_bench.cpp: `rheodem bench` times the whole downward test by default (docs/performance.md):
// on a tiny bed (300 spheres, the bench case's own settle) the JSON carries every figure, the
// three thirds of the traverse add up to the whole (steps, neighbour builds, every stage, wall
// time) and tile its heights, a coarse `--blade` STL is the timed blade, one and two threads give
// the same state checksum; `--window` still times a window; options of the window alone and a
// missing blade are refused before any preparation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "support/files.h"

namespace fs = std::filesystem;
using rheo::test::shell;
using rheo::test::slurp;

namespace {

const fs::path& dir() {
    static const fs::path d = rheo::test::temp_dir("bench");
    return d;
}

// `rheodem bench` on the tiny bed (`extra`: more options), the test at `tip_speed` (m/s; the
// window's approach runs at 10x the test's axial speed, too fast into 300 spheres above 0.1);
// returns the exit code, *log the output.
int bench(const std::string& extra, const std::string& name, std::string* log, const char* tip_speed = "0.5") {
    const std::string cmd = std::string(RHEODEM_EXE) + " bench --case " + RHEO_SOURCE_DIR +
                            "/bench/ft4-bench.toml --cache " + (dir() / "cache").string() +
                            " --case-set particles.fill.count=300 --case-set program.test_tip_speed=" + tip_speed + " -q " + extra;
    return shell(cmd, dir() / (name + ".log"), log);
}

void expect_near_rel(double a, double b, double rel, const std::string& what) {
    EXPECT_NEAR(a, b, rel * std::max(std::fabs(a), std::fabs(b)) + 1e-12) << what;
}

}  // namespace

TEST(Bench, WholeTestThirdsAddUpAndThreadsAgree) {
    std::string log;
    const fs::path stl = dir() / "coarse.stl";
    ASSERT_EQ(shell(std::string(RHEODEM_EXE) + " blade --diameter 23.5 --radial-segments 24 --chord-segments 3 "
                    "--circumferential-segments 24 -o " + stl.string(), dir() / "blade.log", &log), 0) << log;
    const std::string blade = " --blade " + stl.string();
    ASSERT_EQ(bench("--threads 1 --json " + (dir() / "t1.json").string() + blade, "t1", &log), 0) << log;
    EXPECT_NE(log.find("whole test"), std::string::npos) << log;
    EXPECT_TRUE(std::regex_search(log, std::regex("\nparticle_steps_per_s: [0-9]+\n$"))) << log;
    const auto j = nlohmann::json::parse(slurp(dir() / "t1.json"));
    EXPECT_EQ(j["mode"], "whole");
    EXPECT_EQ(j["particles"], 300);
    EXPECT_EQ(j["threads"], 1);
    EXPECT_EQ(j["triangles"], 1528);  // the --blade file, not the case's 7,000-triangle blade
    EXPECT_EQ(j["exit_code"], 0);
    EXPECT_GT(j["start_height_mm"].get<double>(), j["bed_top_mm"].get<double>());
    EXPECT_NEAR(j["stop_height_mm"].get<double>(), 4.0, 0.01);  // the case's program.stop_height
    EXPECT_TRUE(std::regex_match(j["checksum"].get<std::string>(), std::regex("[0-9a-f]{16}")));
    for (const char* k : {"state_bytes_per_particle_start", "state_bytes_per_particle_end", "peak_rss_bytes",
                          "peak_rss_bytes_per_particle"})
        EXPECT_GT(j["memory"][k].get<double>(), 0) << k;
    EXPECT_FALSE(j["memory"]["grew"].get<bool>());
    const auto& whole = j["timed"];
    EXPECT_EQ(whole["steps"], j["steps"]);
    EXPECT_GT(whole["particle_steps_per_s"].get<double>(), 0);
    EXPECT_GT(whole["cpu_s"].get<double>(), 0);
    EXPECT_GT(whole["particle_steps_per_cpu_s"].get<double>(), 0);
    ASSERT_EQ(j["thirds"].size(), 3u);
    const char* names[] = {"top", "middle", "bottom"};
    long long steps = 0, builds = 0;
    double wall = 0, cpu = 0, from = whole["from_height_mm"].get<double>();
    nlohmann::json stages = whole["stages_s"];
    for (auto& [k, v] : stages.items()) v = 0.0;
    for (int t = 0; t < 3; ++t) {
        const auto& p = j["thirds"][t];
        EXPECT_EQ(p["name"], names[t]);
        steps += p["steps"].get<long long>();
        builds += p["neighbour_builds"].get<long long>();
        wall += p["wall_s"].get<double>();
        cpu += p["cpu_s"].get<double>();
        EXPECT_NEAR(p["from_height_mm"].get<double>(), from, 1e-9) << names[t];
        from = p["to_height_mm"].get<double>();
        EXPECT_NEAR(p["steps"].get<double>(), whole["steps"].get<double>() / 3, 1) << names[t];
        for (auto& [k, v] : stages.items()) v = v.get<double>() + p["stages_s"][k].get<double>();
    }
    EXPECT_NEAR(from, whole["to_height_mm"].get<double>(), 1e-9);
    EXPECT_EQ(steps, whole["steps"].get<long long>());
    EXPECT_EQ(builds, whole["neighbour_builds"].get<long long>());
    expect_near_rel(wall, whole["wall_s"].get<double>(), 1e-9, "wall_s");
    expect_near_rel(cpu, whole["cpu_s"].get<double>(), 1e-9, "cpu_s");
    for (auto& [k, v] : stages.items()) expect_near_rel(v.get<double>(), whole["stages_s"][k].get<double>(), 1e-9, k);
    EXPECT_GT(whole["stages_s"]["mesh_forces"].get<double>(), 0);

    ASSERT_EQ(bench("--threads 2 --json " + (dir() / "t2.json").string() + blade, "t2", &log), 0) << log;
    const auto j2 = nlohmann::json::parse(slurp(dir() / "t2.json"));
    EXPECT_EQ(j2["threads"], 2);
    EXPECT_FALSE(j2["prepared_here"].get<bool>()) << "the settled bed is the cached one";
    EXPECT_EQ(j2["checksum"], j["checksum"]) << "one and two threads: the same bits";
}

TEST(Bench, WindowAndRefusals) {
    std::string log;
    ASSERT_EQ(bench("--window --depth 0.002 --steps 200 --json " + (dir() / "w.json").string(), "w", &log, "0.1"), 0) << log;
    const auto j = nlohmann::json::parse(slurp(dir() / "w.json"));
    EXPECT_EQ(j["mode"], "window");
    EXPECT_EQ(j["steps"], 200);
    EXPECT_EQ(j["timed"]["steps"], 200);
    EXPECT_FALSE(j.contains("thirds"));
    EXPECT_NE(log.find("200 steps of dt"), std::string::npos) << log;
    // Options of the window alone, and a missing blade: exit 2, the option named, nothing prepared.
    const fs::path c2 = dir() / "cache2";
    const std::string base = std::string(RHEODEM_EXE) + " bench --case " + RHEO_SOURCE_DIR +
                             "/bench/ft4-bench.toml --cache " + c2.string();
    EXPECT_EQ(shell(base + " --steps 5", dir() / "e1.log", &log), 2);
    EXPECT_NE(log.find("--window"), std::string::npos) << log;
    EXPECT_EQ(shell(base + " --depth 0.005", dir() / "e2.log", &log), 2);
    EXPECT_NE(log.find("--window"), std::string::npos) << log;
    EXPECT_EQ(shell(base + " --blade " + (dir() / "missing.stl").string(), dir() / "e3.log", &log), 2);
    EXPECT_NE(log.find("missing.stl"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(c2)) << "nothing may be prepared for refused options";
}
