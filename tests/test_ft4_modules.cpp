// test_ft4_modules.cpp: the FT4 modules' programs (compressibility, shear cell, wall friction;
// docs/ft4.md section 12) end to end through the command line on a tiny bed (250 spheres of 2 mm,
// E = 2 MPa, no conditioning, short holds and rotations), a kill -9 and --resume in the middle of
// a shear step, the bad keys, and the generated head meshes.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "mesh/ft4_heads.h"
#include "mesh/triangle_mesh.h"
#include "support/files.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("ft4_modules"); }

// The tiny bed: `preset` and `extra` (more tables) appended.
std::string tiny_case(const std::string& preset, const std::string& extra) {
    return "[run]\ndt = 3e-5\nthreads = 1\n"
           "[materials.particle]\nyoungs_modulus = 2e6\n"
           "[vessel]\npreset = \"ft4-25mm\"\n"
           "[particles.fill]\ncount = 250\ndiameter = 0.002\nsettle_max_time = 0.4\n"
           "[program]\npreset = \"" + preset + "\"\nconditioning_cycles = 0\nsplit_height = 0.0035\n"
           "[program.hold]\nmin_hold = 0.01\nmax_hold = 0.08\nsteady_window = 0.01\n" + extra;
}

// The shear head with 2 mm vanes (the default, 10/48 of the head diameter = 5 mm, is deeper than
// this 3.5 mm bed), buried 1.5 mm at 20 mm/s.
const char* kShear = "[program.shear_cell]\nstresses = [6000, 3000]\nrotation_speed = 2.0\nmax_angle_deg = 10\n"
                     "min_angle_deg = 2\nsteady_window_deg = 2\nmax_failure_angle_deg = 6\nfailure_window_deg = 0.5\n"
                     "relax_time = 0.005\nbury_depth = 0.0015\nbury_speed = 0.02\n[program.heads]\nvane_height = 0.002\n";
const char* kWall = "[program.wall_friction]\nstresses = [9000, 3000]\nrotation_speed = 2.0\nslide_angle_deg = 6\n"
                    "average_from_deg = 3\n";
const char* kCompress = "[program.compressibility]\nstresses = [1000, 4000, 15000]\n";

int run(const std::string& name, const std::string& text, std::string* log = nullptr) {
    return rheo::test::run_case_cli(root(), name, text, "-q", log);
}

json summary(const std::string& name) { return json::parse(slurp(root() / name / "summary.json")); }

// Rows of a CSV file after its header.
long rows(const fs::path& p) {
    const std::string t = slurp(p);
    return static_cast<long>(std::count(t.begin(), t.end(), '\n')) - 1;
}

const json& compress_run() {
    static const json s = [] {
        std::string log;
        EXPECT_EQ(run("compress", tiny_case("compressibility", kCompress), &log), 0) << log;
        return summary("compress");
    }();
    return s;
}

const json& shear_run() {
    static const json s = [] {
        std::string log;
        EXPECT_EQ(run("shear", tiny_case("shear-cell", kShear), &log), 0) << log;
        return summary("shear");
    }();
    return s;
}

// `text` with its first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    return text.replace(text.find(from), from.size(), to);
}

// summary.json without the fields that measure wall time.
json without_timings(json s) {
    for (const char* k : {"wall_time_s", "particle_steps_per_s", "profile_s"}) s.erase(k);
    return s;
}

}  // namespace

// The piston compresses the split bed at each stress: the summary's object, its responses and
// compressibility.csv; the piston height falls as the stress rises.
TEST(Ft4Modules, CompressibilityCompletesAndHeightsFall) {
    const json& s = compress_run();
    EXPECT_EQ(s["status"], "complete");
    ASSERT_TRUE(s.contains("compressibility"));
    const json& steps = s["compressibility"]["steps"];
    ASSERT_EQ(steps.size(), 3u);
    for (const char* k : {"compressibility_pct_at_1kPa", "compressibility_pct_at_4kPa",
                          "compressibility_pct_at_15kPa", "bulk_density_at_15kPa_kg_per_m3"})
        EXPECT_TRUE(s.contains(k) && s[k].is_number()) << k;
    EXPECT_DOUBLE_EQ(s["compressibility"]["initial_height_mm"].get<double>(), 3.5);  // the split height
    for (std::size_t i = 0; i < steps.size(); ++i) {
        EXPECT_GT(steps[i]["height_mm"].get<double>(), 1.0);
        EXPECT_TRUE(steps[i]["steady"].is_boolean());
        EXPECT_GT(steps[i]["hold_time_s"].get<double>(), 0.0);
        if (i > 0) {
            EXPECT_LT(steps[i]["height_mm"].get<double>(), steps[i - 1]["height_mm"].get<double>()) << i;
        }
    }
    EXPECT_GT(s["compressibility_pct_at_15kPa"].get<double>(), s["compressibility_pct_at_1kPa"].get<double>());
    EXPECT_EQ(rows(root() / "compress" / "compressibility.csv"), 3);
    // The piston's servo columns are in series.csv.
    EXPECT_NE(slurp(root() / "compress" / "series.csv").find("piston_stress_Pa,piston_target_stress_Pa"),
              std::string::npos);
}

// Consolidation with the piston, the split, the initial pre-shear and two shear points: the yield
// locus object and responses, shear_cell.csv and the tau trace.
TEST(Ft4Modules, ShearCellCompletesWithItsLocus) {
    const json& s = shear_run();
    EXPECT_EQ(s["status"], "complete");
    ASSERT_TRUE(s.contains("shear_cell"));
    const json& sc = s["shear_cell"];
    EXPECT_DOUBLE_EQ(sc["pre_shear_normal_stress_kPa"].get<double>(), 9.0);
    EXPECT_GT(sc["pre_shear_shear_stress_kPa"].get<double>(), 0.0);
    ASSERT_EQ(sc["points"].size(), 2u);
    EXPECT_DOUBLE_EQ(sc["points"][0]["normal_stress_kPa"].get<double>(), 6.0);
    EXPECT_DOUBLE_EQ(sc["points"][1]["normal_stress_kPa"].get<double>(), 3.0);
    for (const json& p : sc["points"]) EXPECT_GT(p["shear_stress_kPa"].get<double>(), 0.0);
    EXPECT_EQ(sc["pre_shear_runs"].size(), 3u);  // the initial one and one before each point
    ASSERT_EQ(s["consolidation"].size(), 1u);
    for (const char* k : {"cohesion_kPa", "ffc", "unconfined_yield_strength_kPa", "major_principal_stress_kPa",
                          "angle_internal_friction_deg"})
        EXPECT_TRUE(s.contains(k)) << k;
    EXPECT_TRUE(s["cohesion_kPa"].is_number());
    EXPECT_EQ(rows(root() / "shear" / "shear_cell.csv"), 2);
    const std::string trace = slurp(root() / "shear" / "shear_trace.csv");
    EXPECT_EQ(trace.rfind("time_s,phase,step,normal_stress_Pa,shear_stress_Pa,head_height_mm,head_angle_deg", 0), 0u);
    // The bury: the head driven into the bed before the first load, its depth recorded, and the
    // burial of every run (the vanes of 1 d warn: docs/ft4.md 12.1).
    ASSERT_TRUE(sc["bury"].is_object());
    EXPECT_GT(sc["bury"]["tip_depth_mm"].get<double>(), 0.0);
    EXPECT_LE(sc["bury"]["tip_depth_mm"].get<double>(), 1.5 + 1e-6);
    EXPECT_TRUE(sc["bury"]["ended_by"] == "depth" || sc["bury"]["ended_by"] == "stress");
    EXPECT_GT(sc["placed_bed_top_mm"].get<double>(), 2.0);
    EXPECT_TRUE(sc["buried"].is_boolean());
    for (const json& r : sc["pre_shear_runs"])
        EXPECT_NEAR(r["tip_depth_mm"].get<double>(), sc["placed_bed_top_mm"].get<double>() - r["tip_height_mm"].get<double>(),
                    1e-9);
    EXPECT_EQ(sc["failure_runs"].size(), 2u);
    bool vane_warning = false;
    for (const json& w : s["warnings"]) vane_warning |= w.get<std::string>().find("vane_height") != std::string::npos;
    EXPECT_TRUE(vane_warning) << s["warnings"];
    for (const char* phase : {",bury,0,", ",load,0,", ",pre-shear,0,", ",load,1,", ",pre-shear,1,", ",relax,1,", ",shear,1,",
                              ",shear,2,"})
        EXPECT_NE(trace.find(phase), std::string::npos) << phase;  // phase and shear point
    EXPECT_EQ(trace.find(",shear,3,"), std::string::npos);
}

// The wall head slides at each stress: the wall friction object, responses and files.
TEST(Ft4Modules, WallFrictionCompletesWithItsAngles) {
    std::string log;
    ASSERT_EQ(run("wall", tiny_case("wall-friction", kWall), &log), 0) << log;
    const json s = summary("wall");
    ASSERT_TRUE(s.contains("wall_friction"));
    EXPECT_EQ(s["wall_friction"]["wall_material"], "blade");
    ASSERT_EQ(s["wall_friction"]["points"].size(), 2u);
    for (const json& p : s["wall_friction"]["points"]) {
        EXPECT_GT(p["shear_stress_kPa"].get<double>(), 0.0);
        EXPECT_GT(p["wall_friction_angle_deg"].get<double>(), 0.0);
        EXPECT_LT(p["wall_friction_angle_deg"].get<double>(), 45.0);
    }
    for (const char* k : {"wall_friction_angle_deg", "wall_friction_angle_deg_at_9kPa", "wall_friction_angle_deg_at_3kPa"})
        EXPECT_TRUE(s.contains(k)) << k;
    EXPECT_EQ(rows(root() / "wall" / "wall_friction.csv"), 2);
    EXPECT_GT(rows(root() / "wall" / "wall_friction_trace.csv"), 20);
}

// kill -9 inside a shear step (its loops' samples and the results so far are in the checkpoint);
// the resumed run's summary, locus, trace and series equal the uninterrupted run's bit for bit.
TEST(Ft4Modules, ResumeAfterKillGivesTheSameBits) {
    const json& straight = shear_run();
    const fs::path d = root() / "resume";
    fs::create_directories(d);
    std::ofstream(d / "case.toml") << tiny_case("shear-cell", std::string(kShear) + "[output]\ncheckpoint_interval = 0.01\n");
    // The reference is the same case without checkpoints (they do not change the results).
    const pid_t pid = rheo::test::spawn_cli("run " + (d / "case.toml").string() + " -o " + (d / "run").string() + " -q",
                                            d / "run.log");
    bool killed = false;
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::minutes(5)) {
        const json j = json::parse(slurp(d / "run" / "checkpoint.json"), nullptr, false);
        if (!j.is_discarded() && j.contains("program_step") && j["program_step"].get<int>() >= 6) {
            ::kill(pid, SIGKILL);
            killed = true;
            break;
        }
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(killed) << "the run ended before a checkpoint in step 6: " << slurp(d / "run.log");
    rheo::test::wait_exit(pid);
    ASSERT_FALSE(fs::exists(d / "run" / "summary.json"));
    std::string log;
    ASSERT_EQ(rheo::test::shell(std::string(RHEODEM_EXE) + " run --resume " + (d / "run").string() + " -q",
                                d / "resume.log", &log), 0) << log;
    json a = without_timings(summary("resume/run")), b = without_timings(straight);
    EXPECT_EQ(a["shear_cell"], b["shear_cell"]);
    EXPECT_EQ(a["cohesion_kPa"], b["cohesion_kPa"]);
    EXPECT_EQ(a["warnings"], b["warnings"]);
    EXPECT_EQ(slurp(d / "run" / "shear_trace.csv"), slurp(root() / "shear" / "shear_trace.csv"));
    EXPECT_EQ(slurp(d / "run" / "shear_cell.csv"), slurp(root() / "shear" / "shear_cell.csv"));
    EXPECT_EQ(slurp(d / "run" / "series.csv"), slurp(root() / "shear" / "series.csv"));
}

// Bad keys: exit 2 naming the key (and nothing run).
TEST(Ft4Modules, BadKeysExit2) {
    const struct {
        const char* name;
        std::string text;
        const char* key;
    } cases[] = {
        {"zero_stress", tiny_case("compressibility", "[program.compressibility]\nstresses = [0, 1000]\n"),
         "program.compressibility.stresses"},
        {"no_stress", tiny_case("compressibility", "[program.compressibility]\nstresses = []\n"),
         "program.compressibility.stresses"},
        {"shear_above_pre", tiny_case("shear-cell", "[program.shear_cell]\npre_shear_stress = 5000\nstresses = [4000, 5000]\n"),
         "program.shear_cell.stresses"},
        {"unknown_wall", tiny_case("wall-friction", "[program.heads]\nwall_material = \"teflon\"\n"),
         "program.heads.wall_material"},
        {"head_too_big", tiny_case("shear-cell", "[program.heads]\nshear_head_diameter = 0.025\n"),
         "program.heads.shear_head_diameter"},
        {"piston_too_big", tiny_case("compressibility", "[program.heads]\npiston_diameter = 0.03\n"),
         "program.heads.piston_diameter"},
        {"holds", replaced(tiny_case("compressibility", ""), "min_hold = 0.01", "min_hold = 0.5"),
         "program.hold.min_hold"},
        {"other_module_table", tiny_case("compressibility", kWall), "program.wall_friction"},
        {"vanes", tiny_case("shear-cell", "[program.heads]\nvanes = 200\nvane_thickness = 0.001\n"), "program.heads.vanes"},
        {"bury_speed", tiny_case("shear-cell", "[program.shear_cell]\nbury_speed = 0\n"), "program.shear_cell.bury_speed"},
        {"bury_depth", tiny_case("shear-cell", "[program.shear_cell]\nbury_depth = -0.001\n"),
         "program.shear_cell.bury_depth"},
    };
    for (const auto& c : cases) {
        std::string log;
        EXPECT_EQ(run(std::string("bad_") + c.name, c.text, &log), 2) << c.name << ": " << log;
        EXPECT_NE(log.find(c.key), std::string::npos) << c.name << ": " << log;
        EXPECT_FALSE(fs::exists(root() / (std::string("bad_") + c.name) / "summary.json")) << c.name;
    }
}

// The generated heads: closed outward shells, lowest point at z = 0, radius about the axis R.
TEST(Ft4Modules, HeadMeshes) {
    auto check = [](const rheo::TriangleMesh& m, double r, double z_top, const char* what) {
        const rheo::MeshAabb b = rheo::bounding_box(m);
        EXPECT_NEAR(b.lo.z, 0.0, 1e-15) << what;
        EXPECT_NEAR(b.hi.z, z_top, 1e-12) << what;
        double rmax = 0;
        for (const rheo::Vec3& v : m.vertices) rmax = std::max(rmax, std::hypot(v.x, v.y));
        EXPECT_NEAR(rmax, r, 1e-12) << what;
        EXPECT_GT(rheo::mesh_signed_volume(m), 0.0) << what;  // outward
    };
    const rheo::TriangleMesh disc = rheo::generate_disc_head(0.0245, 0.002);
    check(disc, 0.01225, 0.002, "disc");
    // The polygon's volume: (n / 2) R^2 sin(2 pi / n) t for n = 64 sides.
    EXPECT_NEAR(rheo::mesh_signed_volume(disc), 32 * 0.01225 * 0.01225 * std::sin(2 * M_PI / 64) * 0.002, 1e-15);
    // Every triangle's normal of the disc faces away from its centre.
    for (std::size_t t = 0; t < disc.triangles.size(); ++t) {
        const auto& tri = disc.triangles[t];
        const rheo::Vec3 c = (1.0 / 3) * (disc.vertices[tri[0]] + disc.vertices[tri[1]] + disc.vertices[tri[2]]);
        EXPECT_GT(rheo::dot(rheo::triangle_normal(disc, static_cast<int>(t)), c - rheo::Vec3{0, 0, 0.001}), 0.0) << t;
    }
    rheo::ShearHeadParams p;
    const rheo::TriangleMesh head = rheo::generate_shear_head(p);
    check(head, 0.012, p.vane_height + p.disc_thickness, "shear head");
    // Disc + 18 vanes: 4 * 64 + 18 * 12 triangles.
    EXPECT_EQ(head.triangles.size(), 4u * 64 + 18u * 12);
    p.vanes = 400;
    EXPECT_THROW(rheo::validate_shear_head(p), std::exception);
}
