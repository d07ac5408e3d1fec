// test_ft4_program.cpp: the FT4 test programs end to end on a small bed (300 spheres of 2 mm in
// the 25 mm vessel), through the command line as a user runs them, plus the program presets and
// the index formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "config/program_presets.h"
#include "ft4/indices.h"
#include "support/files.h"
#include "support/ft4_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace rheo;

using rheo::test::slurp;

namespace {

const fs::path& root() {
    static const fs::path d = [] {
        fs::path p = fs::temp_directory_path() / ("rheodem_ft4_" + std::to_string(::getpid()));
        fs::remove_all(p);
        fs::create_directories(p);
        return p;
    }();
    return d;
}

using rheo::test::one_traverse;

// The small-bed case (tests/support/ft4_case.h); `program` is appended (a [program] table).
std::string small_case(const std::string& program) { return rheo::test::small_bed_case(program); }

int run(const std::string& name, const std::string& text, const std::string& extra, std::string* log = nullptr) {
    const fs::path c = root() / (name + ".toml");
    std::ofstream(c) << text;
    const fs::path out = root() / name;
    const std::string cmd = std::string(RHEODEM_EXE) + " run " + c.string() + " -o " + out.string() +
                            " " + extra + " > " + (root() / (name + ".log")).string() + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (log) *log = slurp(root() / (name + ".log"));
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Two runs side by side (one per core); returns both exit codes.
std::pair<int, int> run_pair(const std::string& a, const std::string& ta, const std::string& xa,
                             const std::string& b, const std::string& tb, const std::string& xb) {
    int ra = -1, rb = -1;
    std::thread t([&] { ra = run(a, ta, xa); });
    rb = run(b, tb, xb);
    t.join();
    return {ra, rb};
}

json summary(const std::string& name) { return json::parse(slurp(root() / name / "summary.json")); }

// The straight-through paper run: fill, settle, test down at -5 deg and back up. Prepared once.
const json& paper() {
    static const json s = [] {
        std::string log;
        const int rc = run("paper", small_case("[program]\npreset = \"paper\"\nstop_height = 0.003\n"
                                               "start_clearance = 0.001\n"), "", &log);
        EXPECT_EQ(rc, 0) << log;
        return summary("paper");
    }();
    return s;
}

std::string bed() { return "--from-bed " + (root() / "paper" / "bed_settled.csv").string(); }

}  // namespace

TEST(Ft4Program, PaperRunWritesTheFt4Outputs) {
    const json& s = paper();
    for (const char* k : {"flow_energy_mJ", "particles", "bed_mass_g", "bed_height_mm", "particles_lost",
                          "traverses", "wall_time_s", "particle_steps_per_s", "settle", "beds"})
        EXPECT_TRUE(s.contains(k)) << k;
    EXPECT_EQ(s["particles"], 300);
    EXPECT_EQ(s["particles_lost"], 0);
    EXPECT_TRUE(s["settle"]["reached"].get<bool>());
    ASSERT_EQ(s["traverses"].size(), 1u);  // the paper measures the downward traverse only
    const json& t = s["traverses"][0];
    EXPECT_EQ(t["kind"], "test");
    EXPECT_EQ(t["direction"], "down");
    EXPECT_DOUBLE_EQ(t["helix_angle_deg"].get<double>(), -5.0);
    EXPECT_DOUBLE_EQ(t["tip_speed_mm_per_s"].get<double>(), 100.0);
    EXPECT_NEAR(t["stop_height_mm"].get<double>(), 3.0, 0.01);
    EXPECT_NEAR(t["start_height_mm"].get<double>(), s["bed_height_mm"].get<double>() + 1.0, 1e-9);
    EXPECT_GT(t["energy_mJ"].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(s["flow_energy_mJ"].get<double>(), t["energy_mJ"].get<double>());
    // 300 spheres of 2 mm at 2500 kg/m^3.
    EXPECT_NEAR(s["bed_mass_g"].get<double>(), 300 * 2500 * 4.0 / 3 * M_PI * 1e-9 * 1e3, 1e-9);
    // The traverse CSV has rows from the start height down to the stop height.
    const std::string csv = slurp(root() / "paper" / "traverse_01.csv");
    EXPECT_NE(csv.find("height_mm,time_s,force_N,torque_mNm,energy_gradient_mJ_per_mm"), std::string::npos);
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 10);  // one row per 0.25 mm of travel
}

// The FT4 formula and the power integral agree within 0.5 % (they are the same integral for a
// prescribed helix; measured agreement is to round-off).
TEST(Ft4Program, TwoEnergyComputationsAgree) {
    for (const json& t : paper()["traverses"]) {
        const double e = t["energy_mJ"].get<double>(), w = t["work_mJ"].get<double>();
        EXPECT_NEAR(e, w, 0.005 * std::fabs(w)) << t["kind"];
    }
}

// Starting from the saved bed gives bit-identical results to running straight through.
TEST(Ft4Program, FromSavedBedIsBitIdentical) {
    paper();
    std::string log;
    ASSERT_EQ(run("paper_from_bed", small_case("[program]\npreset = \"paper\"\nstop_height = 0.003\n"
                                               "start_clearance = 0.001\n"), bed(), &log), 0) << log;
    EXPECT_EQ(slurp(root() / "paper" / "traverse_01.csv"), slurp(root() / "paper_from_bed" / "traverse_01.csv"));
    const json b = summary("paper_from_bed");
    EXPECT_EQ(paper()["traverses"], b["traverses"]);
}

// A bed read from [[particles.files]] by a program without settle or split: bed_height_mm is the
// bed as loaded (issue 21: it was the highest top at the end of the run, after the blade had
// stirred the bed; here the loose spheres fall during the traverse, so the end top is lower).
TEST(Ft4Program, BedHeightOfALoadedBedIsTheBedAsLoaded) {
    std::ofstream(root() / "loose_bed.csv") << "x,y,z,diameter\n"
                                               "0.004,0.0,0.006,0.002\n"
                                               "-0.004,0.003,0.004,0.002\n"
                                               "0.0,-0.006,0.0075,0.002\n";  // top 8.5 mm
    const std::string text = R"(
[run]
dt = 1.5e-5
threads = 1
[vessel]
preset = "ft4-25mm"
[[particles.files]]
path = "loose_bed.csv"
)" + one_traverse(-5);
    std::string log;
    ASSERT_EQ(run("loaded_bed", text, "", &log), 0) << log;
    const json s = summary("loaded_bed");
    EXPECT_NEAR(s["bed_height_mm"].get<double>(), 8.5, 1e-9);
    EXPECT_NEAR(s["traverses"][0]["start_height_mm"].get<double>(), 9.5, 1e-9);
}

// A traverse that stays above the bed (its stop height above the bed top) gives 0 mJ: it is warned
// about on stderr and in summary.json `warnings`, after the case's own warnings (here run.dt above
// 0.3 of the Rayleigh time).
TEST(Ft4Program, WarnsOfATraverseAboveTheBedAndKeepsTheCaseWarnings) {
    paper();
    std::string log;
    const std::string text = small_case("[program]\npreset = \"custom\"\n[[program.step]]\nkind = \"traverse\"\n"
                                        "label = \"test\"\ntest_number = 1\nhelix_angle_deg = -30\n"
                                        "start_height = 0.04\nstop_height = 0.035\n");
    ASSERT_EQ(run("above_bed", text, bed() + " --set run.dt=1.9e-5", &log), 0) << log;
    const json s = summary("above_bed");
    ASSERT_EQ(s["warnings"].size(), 2u) << s["warnings"].dump(2);
    const std::string dt = s["warnings"][0], above = s["warnings"][1];
    EXPECT_NE(dt.find("Rayleigh time"), std::string::npos) << dt;
    EXPECT_NE(above.find("traverse 1 (test 1): the bed top "), std::string::npos) << above;
    EXPECT_NE(above.find("below the traverse's stop height 35 mm"), std::string::npos) << above;
    EXPECT_NE(log.find("warning: " + above), std::string::npos) << log;
    EXPECT_EQ(s["traverses"][0]["energy_mJ"].get<double>(), 0.0);
    // The paper run itself warns of nothing.
    EXPECT_TRUE(paper()["warnings"].empty()) << paper()["warnings"].dump(2);
}

// A downward traverse at -5 deg (compacting) takes more energy than at +5 deg (slicing). The bed
// must be clearly deeper than the blade is tall (4.75 mm): in a bed of 3 particle layers the
// order reverses (measured: 0.125 mJ at -5 deg, 0.232 mJ at +5 deg for 300 spheres, 6.6 mm),
// so this test prepares a 600-sphere bed (about 10 mm).
TEST(Ft4Program, CompactingHelixTakesMoreEnergyThanSlicing) {
    std::string log;
    std::string text = small_case("[program]\npreset = \"custom\"\n[[program.step]]\nkind = \"settle\"\n");
    text.replace(text.find("count = 300"), 11, "count = 600");
    ASSERT_EQ(run("bed600", text, "", &log), 0) << log;
    const std::string bed600 = "--from-bed " + (root() / "bed600" / "bed_settled.csv").string();
    std::string m5 = small_case(one_traverse(-5)), p5 = small_case(one_traverse(5));
    m5.replace(m5.find("count = 300"), 11, "count = 600");
    p5.replace(p5.find("count = 300"), 11, "count = 600");
    const auto [rm, rp] = run_pair("minus5", m5, bed600, "plus5", p5, bed600);
    ASSERT_EQ(rm, 0);
    ASSERT_EQ(rp, 0);
    const double em = summary("minus5")["flow_energy_mJ"].get<double>();
    const double ep = summary("plus5")["flow_energy_mJ"].get<double>();
    std::printf("flow energy: -5 deg %.4f mJ, +5 deg %.4f mJ\n", em, ep);
    EXPECT_GT(em, 1.2 * ep);
}

// 1 and 2 threads give the same settled bed and, from it, the same summary.json but for the
// wall-time fields and the same traverse CSV, bit for bit. The bed (1100 spheres) is above
// kParallelMinParticles, so every parallel stage really splits: fill and a short settle (0.1 s),
// then a downward traverse from 0.5 mm above the bed top (its highest sphere) to 3.5 mm below it.
TEST(Ft4Program, OneAndTwoThreadsGiveIdenticalSummary) {
    const auto sized = [](std::string text) {
        text.replace(text.find("count = 300"), 11,
                     "count = 1100\ninsertion_fraction = 0.34\nsettle_min_time = 0.1\nsettle_max_time = 0.1");
        return text;
    };
    const std::string settle = sized(small_case("[program]\npreset = \"custom\"\n[[program.step]]\nkind = \"settle\"\n"));
    ::setenv("OMP_WAIT_POLICY", "passive", 0);  // on a loaded machine idle threads must not spin
    std::string log;
    ASSERT_EQ(run("settle_t1", settle, "--threads 1", &log), 0) << log;
    ASSERT_EQ(run("settle_t2", settle, "--threads 2", &log), 0) << log;
    EXPECT_EQ(slurp(root() / "settle_t1" / "bed_settled.csv"), slurp(root() / "settle_t2" / "bed_settled.csv"));
    const double top = summary("settle_t1")["bed_height_mm"].get<double>() * 1e-3;
    const std::string traverse = sized(small_case(fmt::format(
        "[program]\npreset = \"custom\"\nstart_clearance = 0.0005\nstop_height = {:.6f}\n"
        "[[program.step]]\nkind = \"traverse\"\nlabel = \"test\"\ntest_number = 1\ndirection = \"down\"\n",
        top - 3.5e-3)));
    const std::string from = "--from-bed " + (root() / "settle_t1" / "bed_settled.csv").string();
    ASSERT_EQ(run("threads1", traverse, from + " --threads 1", &log), 0) << log;
    ASSERT_EQ(run("threads2", traverse, from + " --threads 2", &log), 0) << log;
    json a = summary("threads1"), b = summary("threads2");
    for (json* j : {&a, &b})
        for (const char* k : {"wall_time_s", "particle_steps_per_s", "profile_s"}) j->erase(k);
    EXPECT_GT(a["particles"].get<int>(), 1024);
    EXPECT_NE(a["traverses"][0]["work_mJ"].get<double>(), 0.0) << a["traverses"].dump();  // the blade met the bed
    EXPECT_EQ(a, b);
    EXPECT_EQ(slurp(root() / "threads1" / "traverse_01.csv"), slurp(root() / "threads2" / "traverse_01.csv"));
}

// The lane pair kernels (contact/pair_law_lanes.h: the default, eight lanes where the CPU has
// AVX-512, and the four-lane AVX2 one, RHEO_PAIR_KERNEL=avx2-x4) and the scalar one
// (run.simd = false) give the same traverse bit for bit: the same summary.json but for the timing
// fields and the same traverse CSV, from the same settled bed. On a CPU without AVX-512 the first
// two runs use the same kernel, without AVX2 all three the scalar one;
// tests/test_pair_law_lanes.cpp checks the lane kernels themselves.
TEST(Ft4Program, SimdAndScalarPairKernelsGiveIdenticalTraverses) {
    paper();
    std::string log;
    const std::string text = small_case(one_traverse(-5.0));
    ASSERT_EQ(run("simd_on", text, bed(), &log), 0) << log;
    ::setenv("RHEO_PAIR_KERNEL", "avx2-x4", 1);
    const int rc_x4 = run("simd_x4", text, bed(), &log);
    ::unsetenv("RHEO_PAIR_KERNEL");
    ASSERT_EQ(rc_x4, 0) << log;
    ASSERT_EQ(run("simd_off", text, bed() + " --set run.simd=false", &log), 0) << log;
    json a = summary("simd_on"), x4 = summary("simd_x4"), b = summary("simd_off");
    for (json* j : {&a, &x4, &b})
        for (const char* k : {"wall_time_s", "particle_steps_per_s", "profile_s"}) j->erase(k);
    EXPECT_NE(a["traverses"][0]["work_mJ"].get<double>(), 0.0) << a["traverses"].dump();
    EXPECT_EQ(a, b);
    EXPECT_EQ(x4, b);
    const std::string csv = slurp(root() / "simd_off" / "traverse_01.csv");
    EXPECT_EQ(slurp(root() / "simd_on" / "traverse_01.csv"), csv);
    EXPECT_EQ(slurp(root() / "simd_x4" / "traverse_01.csv"), csv);
}

// Friction mu_s = 0.5 takes clearly more energy than mu_s = 0.05 (same bed, same seed).
TEST(Ft4Program, HigherFrictionTakesMoreEnergy) {
    paper();
    const auto [ra, rb] = run_pair("mu005", small_case(one_traverse(-5)), bed(), "mu05",
                                   small_case(one_traverse(-5)),
                                   bed() + " --set pairs.particle-particle.friction=0.5");
    ASSERT_EQ(ra, 0);
    ASSERT_EQ(rb, 0);
    const double lo = summary("mu005")["flow_energy_mJ"].get<double>();
    const double hi = summary("mu05")["flow_energy_mJ"].get<double>();
    std::printf("flow energy: mu_s 0.05 %.4f mJ, mu_s 0.5 %.4f mJ\n", lo, hi);
    EXPECT_GT(hi, 1.5 * lo);
}

// Split removes exactly the particles whose centre is above the split height; CBD = m / V.
TEST(Ft4Program, SplitRemovesParticlesAboveTheSplitHeightAndGivesCbd) {
    paper();
    const double h = 0.004;
    const std::string prog = "[program]\npreset = \"custom\"\nsplit_height = 0.004\nstop_height = 0.003\n"
                             "start_clearance = 0.001\n[[program.step]]\nkind = \"split\"\n"
                             "[[program.step]]\nkind = \"traverse\"\ndirection = \"down\"\n";
    std::string log;
    ASSERT_EQ(run("split", small_case(prog), bed(), &log), 0) << log;
    // Count the bed file's particles above the split plane.
    std::istringstream in(slurp(root() / "paper" / "bed_settled.csv"));
    std::string line;
    int above = 0, total = 0;
    double kept_volume = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'i') continue;
        std::stringstream ls(line);
        std::string f[12];
        for (auto& x : f) std::getline(ls, x, ',');
        ++total;
        const double z = std::stod(f[3]), r = std::stod(f[4]);
        if (z > h) ++above;
        else kept_volume += 4.0 / 3.0 * M_PI * r * r * r;
    }
    const json s = summary("split");
    EXPECT_EQ(total, 300);
    EXPECT_EQ(s["split"]["removed"].get<int>(), above);
    EXPECT_EQ(s["particles"].get<int>(), 300 - above);
    const double mass_g = kept_volume * 2500 * 1e3;
    const double vol_ml = M_PI * 0.0125 * 0.0125 * h * 1e6;
    EXPECT_NEAR(s["split"]["mass_g"].get<double>(), mass_g, 1e-9 * mass_g);
    EXPECT_NEAR(s["cbd_g_per_mL"].get<double>(), mass_g / vol_ml, 1e-9 * mass_g / vol_ml);
    std::printf("split at 4 mm: removed %d of 300, CBD %.4f g/mL\n", above, s["cbd_g_per_mL"].get<double>());
    EXPECT_TRUE(fs::exists(root() / "split" / "bed_split.csv"));
}

TEST(Ft4Program, StabilityVariableFlowRatePreset) {
    ProgramConfig p;
    p.preset = "stability-variable-flow-rate";
    expand_program(p, true);
    int tests = 0, conditioning = 0, splits = 0;
    std::vector<double> speeds;
    for (const auto& s : p.steps) {
        if (s.kind == ProgramStepKind::test) {
            ++tests;
            EXPECT_EQ(s.test_number, tests);
            EXPECT_DOUBLE_EQ(s.helix_angle_deg, -5.0);
            speeds.push_back(s.tip_speed);
        }
        if (s.kind == ProgramStepKind::condition) {
            ++conditioning;
            EXPECT_DOUBLE_EQ(s.helix_angle_deg, 5.0);
            EXPECT_DOUBLE_EQ(s.tip_speed, 0.06);
        }
        if (s.kind == ProgramStepKind::split) {
            ++splits;
            EXPECT_EQ(tests, 0);  // the split comes after the first conditioning, before any test
            EXPECT_EQ(conditioning, 1);
        }
    }
    EXPECT_EQ(tests, 11);
    EXPECT_EQ(conditioning, 12);
    EXPECT_EQ(splits, 1);
    const std::vector<double> expect{0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.07, 0.04, 0.01};
    EXPECT_EQ(speeds, expect);
    EXPECT_EQ(p.steps.front().kind, ProgramStepKind::fill);
    ProgramConfig paper_p;
    paper_p.preset = "paper";
    expand_program(paper_p, false);  // from a saved bed: no fill/settle
    ASSERT_EQ(paper_p.steps.size(), 1u);
    EXPECT_EQ(paper_p.steps[0].kind, ProgramStepKind::test);
}

TEST(Ft4Program, IndexFormulas) {
    std::vector<TraverseResult> t;
    for (int n = 1; n <= 11; ++n) {
        TraverseResult down;
        down.kind = "test";
        down.test_number = n;
        down.energy = 1e-3 * (100 + n);  // J
        t.push_back(down);
        TraverseResult up = down;
        up.kind = "test-up";
        up.down = false;
        up.energy = 1e-3 * (10 + n);
        t.push_back(up);
    }
    const Ft4Indices idx = compute_indices(t, 0.030, 25e-6, true);
    EXPECT_DOUBLE_EQ(*idx.bfe_mJ, 107.0);
    EXPECT_DOUBLE_EQ(*idx.si, 107.0 / 101.0);
    EXPECT_DOUBLE_EQ(*idx.fri, 111.0 / 108.0);
    EXPECT_DOUBLE_EQ(*idx.flow_energy_mJ, 111.0);
    EXPECT_DOUBLE_EQ(*idx.cbd_g_per_mL, 30.0 / 25.0);
    EXPECT_DOUBLE_EQ(*idx.se_mJ_per_g, 0.5 * (21.0 + 20.0) / 30.0);
    const Ft4Indices none = compute_indices({}, 0, 0, false);
    EXPECT_FALSE(none.bfe_mJ || none.si || none.fri || none.cbd_g_per_mL || none.se_mJ_per_g);
}

TEST(Ft4Program, BadProgramInput) {
    auto msg = [](const std::string& text) {
        try {
            load_config_string(text, "case.toml");
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(msg(small_case("[program]\npreset = \"bfe\"\n")).find("program.preset"), std::string::npos);
    EXPECT_NE(msg(small_case("[program]\npreset = \"paper\"\ntest_helix_angle_deg = 0.0\n")).find("must not be 0"),
              std::string::npos);
    EXPECT_NE(msg("[program]\npreset = \"paper\"\n").find("needs a [vessel]"), std::string::npos);
    EXPECT_NE(msg(small_case("[program]\npreset = \"paper\"\n[[program.step]]\nkind = \"test\"\n"))
                  .find("custom"), std::string::npos);
}
