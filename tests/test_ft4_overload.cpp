// test_ft4_overload.cpp: the instrument's limits and jams (docs/ft4.md section 10) through the
// command line. Scenes of one or two spheres of 1 mm radius on the vessel floor under the 23.5 mm
// blade, which comes down almost axially (helix -80 deg, tip speed 10 mm/s: 57 mm/s down, 0.85
// rad/s) from 3 mm to 0.1 mm: a sphere on the axis is squeezed between the hub (0.8 mm above the
// tip) and the floor until its overlap trips the guard (0.5 of its radius) at about 9.8 N of blade
// force (a jam); one 9.5 mm from the axis is pushed aside by the arm (torque, no jam). Each run
// takes well under a second.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "ft4/indices.h"
#include "support/files.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

// The scene: `spheres` are [[particles.spheres]] tables, `steps` the program steps before the
// traverse, `extra` more tables (e.g. [checks]).
std::string scene(const std::string& spheres, const std::string& vessel = "ft4-25mm",
                  const std::string& steps = "", const std::string& extra = "",
                  double start_height = 0.003) {
    return "[run]\nthreads = 1\n[vessel]\npreset = \"" + vessel + "\"\n[blade]\npreset = \"ft4-23.5mm\"\n" +
           spheres + "[program]\npreset = \"custom\"\nrow_spacing = 2e-5\n" + steps +
           "[[program.step]]\nkind = \"traverse\"\nlabel = \"test\"\ntest_number = 1\ndirection = \"down\"\n"
           "tip_speed = 0.01\nhelix_angle_deg = -80\nstart_height = " + std::to_string(start_height) +
           "\nstop_height = 0.0001\n" + extra;
}

std::string sphere(double x, double z = 0.001) {
    return "[[particles.spheres]]\nposition = [" + std::to_string(x) + ", 0, " + std::to_string(z) +
           "]\nradius = 0.001\n";
}

struct CliRun {
    int code = -1;
    fs::path dir;
    std::string log;
    json summary;
};

CliRun run(const std::string& name, const std::string& text, const std::string& extra = "") {
    static const fs::path root = rheo::test::temp_dir("ft4_overload");
    std::ofstream(root / (name + ".toml")) << text;
    CliRun r;
    r.dir = root / name;
    r.code = rheo::test::shell(std::string(RHEODEM_EXE) + " run " + (root / (name + ".toml")).string() + " -o " +
                                   r.dir.string() + " " + extra,
                               root / (name + ".log"), &r.log);
    if (fs::exists(r.dir / "summary.json")) r.summary = json::parse(slurp(r.dir / "summary.json"));
    return r;
}

// The last line of a file.
std::string last_line(const fs::path& p) {
    std::string text = slurp(p);
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text.substr(text.rfind('\n') + 1);
}

}  // namespace

// The sphere on the axis jams between hub and floor: the guard trips, and the traverse ends there
// as an overload: exit 0, a complete run, the overload in summary.json (top level and traverse),
// the traverse's stop height the jam's, the traverse file's last line, the flow energy null with
// its reason, the jammed state as overload_snapshot.vtp / overload_state.ckpt, no failure files.
TEST(Ft4Overload, JamUnderTheHubStopsTheTraverse) {
    const CliRun r = run("jam", scene(sphere(0)));
    ASSERT_EQ(r.code, 0) << r.log;
    EXPECT_EQ(json::parse(slurp(r.dir / "manifest.json"))["status"], "complete");
    const json& o = r.summary["overload"];
    ASSERT_TRUE(o.is_object()) << r.summary.dump(1);
    EXPECT_EQ(o["kind"], "jam");
    EXPECT_EQ(o["traverse"], 1);
    EXPECT_EQ(o["test_number"], 1);
    EXPECT_GT(o["height_mm"].get<double>(), 0.15);  // above the 0.1 mm stop
    EXPECT_LT(o["height_mm"].get<double>(), 0.3);   // the hub is 0.8 mm above the tip
    EXPECT_GT(o["force_N"].get<double>(), 5.0);
    const json& jam = o["jam"];
    EXPECT_EQ(jam["particle"], 0);
    EXPECT_GT(jam["overlap_ratio"].get<double>(), 0.5);
    EXPECT_TRUE(jam["touches_blade"].get<bool>());
    EXPECT_LT(jam["speed_m_per_s"].get<double>(), 0.1);
    const json& t = r.summary["traverses"][0];
    json top = o;  // the traverse's record is the top level's without the traverse fields
    for (const char* k : {"traverse", "traverse_kind", "test_number"}) top.erase(k);
    EXPECT_EQ(t["overload"], top);
    EXPECT_EQ(t["overload"]["height_mm"], o["height_mm"]);
    EXPECT_EQ(t["stop_height_mm"], o["height_mm"]);
    EXPECT_TRUE(r.summary["flow_energy_mJ"].is_null());
    EXPECT_NE(r.summary["index_notes"]["flow_energy_mJ"].get<std::string>().find("test 1 overloaded"),
              std::string::npos);
    EXPECT_GT(t["energy_mJ"].get<double>(), 0.0);  // the energy to the stop is kept
    EXPECT_EQ(r.summary["warnings"].size(), 1u);
    // The CSV is data only (RFC 4180, no comment lines); what happened is in its sidecar.
    EXPECT_EQ(slurp(r.dir / "traverse_01.csv").find('#'), std::string::npos) << last_line(r.dir / "traverse_01.csv");
    const json side = json::parse(slurp(r.dir / "traverse_01.json"));
    EXPECT_EQ(side["overload"], t["overload"]);
    EXPECT_EQ(side["overload"]["message"].get<std::string>().rfind("the overlap guard tripped on particle 0", 0), 0u)
        << side.dump(1);
    EXPECT_TRUE(fs::exists(r.dir / "overload_snapshot.vtp"));
    EXPECT_TRUE(fs::exists(r.dir / "overload_state.ckpt"));
    EXPECT_FALSE(fs::exists(r.dir / "failure_snapshot.vtp"));
    EXPECT_NE(r.log.find("flow_energy_mJ = null: test 1 overloaded"), std::string::npos) << r.log;
}

// With program.max_force = 2 N the force limit is reached before the guard: kind "force", the row
// mean beyond the limit, higher up than the jam, and no jam snapshot.
TEST(Ft4Overload, ForceLimitStopsTheTraverseBeforeTheJam) {
    const CliRun r = run("force", scene(sphere(0)), "--set program.max_force=2");
    ASSERT_EQ(r.code, 0) << r.log;
    const json& o = r.summary["overload"];
    ASSERT_TRUE(o.is_object()) << r.summary.dump(1);
    EXPECT_EQ(o["kind"], "force");
    EXPECT_EQ(o["limit_N"], 2.0);
    EXPECT_GT(o["force_N"].get<double>(), 2.0);
    EXPECT_LT(o["force_N"].get<double>(), 2.5);  // the first row beyond it (rows of 0.02 mm)
    EXPECT_GT(o["height_mm"].get<double>(), 0.3);
    EXPECT_EQ(r.summary["traverses"][0]["max_force_N"], o["force_N"]);
    EXPECT_FALSE(fs::exists(r.dir / "overload_snapshot.vtp"));
    EXPECT_EQ(slurp(r.dir / "traverse_01.csv").find('#'), std::string::npos);
    const json side = json::parse(slurp(r.dir / "traverse_01.json"));
    EXPECT_EQ(side["overload"]["message"].get<std::string>().rfind(
                  "the mean force of the row exceeds program.max_force = 2 N", 0), 0u) << side.dump(1);
}

// The sphere 9.5 mm from the axis is pushed aside by an arm (0.034 mN m at most): with
// program.max_torque = 1e-5 N m (0.01 mN m) the torque limit stops the traverse; without it the
// traverse completes with no overload.
TEST(Ft4Overload, TorqueLimitStopsTheTraverse) {
    const CliRun free = run("aside", scene(sphere(0.0095)));
    ASSERT_EQ(free.code, 0) << free.log;
    EXPECT_FALSE(free.summary.contains("overload"));
    EXPECT_TRUE(free.summary["flow_energy_mJ"].is_number());
    EXPECT_FALSE(free.summary.contains("index_notes"));
    const CliRun r = run("torque", scene(sphere(0.0095)), "--set program.max_torque=1e-5");
    ASSERT_EQ(r.code, 0) << r.log;
    const json& o = r.summary["overload"];
    ASSERT_TRUE(o.is_object()) << r.summary.dump(1);
    EXPECT_EQ(o["kind"], "torque");
    EXPECT_DOUBLE_EQ(o["limit_mNm"].get<double>(), 0.01);
    EXPECT_GT(o["torque_mNm"].get<double>(), 0.01);
    EXPECT_LT(r.summary["traverses"][0]["energy_mJ"].get<double>(),
              free.summary["traverses"][0]["energy_mJ"].get<double>() + 1e-12);
}

// Guard trips that are not jams stay numerical failures (exit 3, failure snapshot, no summary):
// (a) an overlap trip while the blade is still (a pause before the traverse); (b) while the blade
// touches nothing (the first steps of the traverse, 2 mm above the sphere); (c) of a sphere outside
// the blade's column (20 mm from the axis in the 50 mm vessel) while the blade presses on another;
// (d) a blow-up of the squeezed sphere at a time step of one Rayleigh time (the guard trips with the
// sphere at 49 m/s, touching the blade: thrown, not held).
TEST(Ft4Overload, GuardTripsThatAreNotJamsStayNumericalFailures) {
    auto numerical = [](const CliRun& r) {
        EXPECT_EQ(r.code, 3) << r.log;
        EXPECT_NE(r.log.find("numerical failure"), std::string::npos) << r.log;
        EXPECT_TRUE(fs::exists(r.dir / "failure_snapshot.vtp"));
        EXPECT_FALSE(fs::exists(r.dir / "summary.json"));
        EXPECT_FALSE(fs::exists(r.dir / "overload_snapshot.vtp"));
    };
    const std::string tiny_guard = "[checks]\nmax_overlap = 1e-4\n";
    numerical(run("pause", scene(sphere(0), "ft4-25mm", "[[program.step]]\nkind = \"pause\"\nduration = 0.01\n",
                               tiny_guard)));
    numerical(run("untouched", scene(sphere(0), "ft4-25mm", "", tiny_guard)));
    // The outer sphere starts 0.04 of its radius into the floor (max_overlap 0.03); the blade starts
    // with its hub on the inner one.
    numerical(run("outside", scene(sphere(0) + sphere(0.020, 0.00096), "ft4-50mm", "",
                                   "[checks]\nmax_overlap = 0.03\n", 0.0012)));
    numerical(run("blowup", scene(sphere(0)), "--set run.dt=6e-5"));
}

// A run killed after its last checkpoint, taken in the traverse before the jam (the directory of
// a complete run, put back as it was at that checkpoint: status "interrupted", no summary.json):
// `rheodem run --resume` ends on the same jam, with identical summary, traverse file and series.
TEST(Ft4Overload, ResumeBeforeTheJamGivesIdenticalOutputs) {
    const CliRun ref = run("resume_ref", scene(sphere(0), "ft4-25mm", "", "[output]\ncheckpoint_interval = 0.01\n"));
    ASSERT_EQ(ref.code, 0) << ref.log;
    const fs::path d = ref.dir.parent_path() / "resume_run";
    fs::remove_all(d);
    fs::copy(ref.dir, d);
    const json at = json::parse(slurp(d / "checkpoint.json"));
    ASSERT_EQ(at["traverse"], 1) << at.dump();
    ASSERT_GT(at["iterations_done"].get<int>(), 0);
    fs::remove(d / "summary.json");
    json m = json::parse(slurp(d / "manifest.json"));
    m["status"] = "interrupted";
    std::ofstream(d / "manifest.json") << m.dump(2);
    std::string log;
    ASSERT_EQ(rheo::test::shell(std::string(RHEODEM_EXE) + " run --resume " + d.string() + " -q",
                                d.parent_path() / "resume.log", &log), 0) << log;
    json a = json::parse(slurp(d / "summary.json")), b = ref.summary;
    for (json* s : {&a, &b})
        for (const char* k : {"wall_time_s", "particle_steps_per_s", "profile_s"}) s->erase(k);
    EXPECT_EQ(a, b);
    EXPECT_EQ(a["overload"]["kind"], "jam");
    EXPECT_EQ(slurp(d / "traverse_01.csv"), slurp(ref.dir / "traverse_01.csv"));
    EXPECT_EQ(slurp(d / "series.csv"), slurp(ref.dir / "series.csv"));
}

// The indices after an overload: an index whose test overloaded or did not run is null with a
// reason; CBD (the split ran) is kept; without an overload nothing changes.
TEST(Ft4Overload, IndicesAfterAnOverloadAreNullWithAReason) {
    using namespace rheo;
    IndexPlan plan;
    for (int n = 1; n <= 11; ++n) plan.tests.push_back(n);
    plan.up_tests = 11;
    plan.split = true;
    std::vector<TraverseResult> t;
    for (int n = 1; n <= 8; ++n) {  // tests 1..8 ran, test 8 overloaded on the way down
        TraverseResult down;
        down.index = 2 * n - 1;
        down.kind = "test";
        down.test_number = n;
        down.energy = 1e-3 * (100 + n);
        t.push_back(down);
        if (n == 8) break;
        TraverseResult up = down;
        up.index = 2 * n;
        up.kind = "test-up";
        up.down = false;
        t.push_back(up);
    }
    const Ft4Indices clean = compute_indices(t, 0.030, 25e-6, false, plan);
    EXPECT_TRUE(clean.notes.empty());
    EXPECT_DOUBLE_EQ(*clean.bfe_mJ, 107.0);
    EXPECT_DOUBLE_EQ(*clean.flow_energy_mJ, 108.0);
    t.back().overloaded = true;
    t.back().overload.kind = "jam";
    t.back().overload.height = 0.0071;
    const Ft4Indices idx = compute_indices(t, 0.030, 25e-6, false, plan);
    EXPECT_DOUBLE_EQ(*idx.bfe_mJ, 107.0);  // test 7 is complete
    EXPECT_DOUBLE_EQ(*idx.si, 107.0 / 101.0);
    EXPECT_FALSE(idx.fri);
    EXPECT_FALSE(idx.flow_energy_mJ);  // the program's last test (11) did not run
    EXPECT_DOUBLE_EQ(*idx.cbd_g_per_mL, 30.0 / 25.0);
    nlohmann::ordered_json j;
    to_json(j, idx);
    EXPECT_TRUE(j["fri"].is_null());
    EXPECT_TRUE(j["flow_energy_mJ"].is_null());
    EXPECT_EQ(j["index_notes"]["fri"],
              "test 8 overloaded: traverse 15 (test 8) stopped on an overload (jam) at tip height 7.100 mm and "
              "the program ended there");
    EXPECT_EQ(j["index_notes"]["flow_energy_mJ"].get<std::string>().rfind("test 11 did not run: traverse 15", 0), 0u);
    EXPECT_FALSE(j["index_notes"].contains("bfe_mJ"));
    // SE needs the upward traverses of the last two tests.
    const Ft4Indices se = compute_indices(t, 0.030, 25e-6, true, plan);
    EXPECT_FALSE(se.se_mJ_per_g);
    // An overload in test 3: BFE and SI null as well.
    std::vector<TraverseResult> early(t.begin(), t.begin() + 5);
    early.back().overloaded = true;
    early.back().overload.kind = "force";
    const Ft4Indices e = compute_indices(early, 0.030, 25e-6, false, plan);
    EXPECT_FALSE(e.bfe_mJ || e.si || e.fri || e.flow_energy_mJ);
    EXPECT_EQ(e.notes.size(), 4u);
}

// The limits are case keys with positive values.
TEST(Ft4Overload, LimitKeysAreRead) {
    const std::string base = "[vessel]\npreset = \"ft4-25mm\"\n[particles.fill]\ncount = 10\ndiameter = 0.002\n"
                             "[program]\npreset = \"paper\"\n";
    const rheo::LoadedConfig d = rheo::load_config_string(base, "case.toml");
    EXPECT_EQ(d.config.program.max_force, 50.0);
    EXPECT_EQ(d.config.program.max_torque, 0.9);
    const rheo::LoadedConfig c = rheo::load_config_string(base + "max_force = 5\nmax_torque = 0.01\n", "case.toml");
    EXPECT_EQ(c.config.program.max_force, 5.0);
    EXPECT_EQ(c.config.program.max_torque, 0.01);
    for (const char* bad : {"max_force = 0\n", "max_torque = -1\n"}) {
        try {
            rheo::load_config_string(base + bad, "case.toml");
            ADD_FAILURE() << bad;
        } catch (const std::exception& e) {
            const std::string key = std::string(bad).substr(0, std::string(bad).find(' '));
            EXPECT_NE(std::string(e.what()).find("program." + key), std::string::npos) << e.what();
        }
    }
}
