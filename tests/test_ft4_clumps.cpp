// test_ft4_clumps.cpp: an FT4 test with the paper's cube clumps (Table 2: 64 spheres of 0.644 mm,
// d_v = 3 mm) on a small bed, end to end through the command line: fill with clumps at random
// orientations, settle, one downward test traverse; then the same traverse from the saved bed
// (--from-bed reads the clump rows of bed_settled.csv) must give the same bits.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/files.h"
#include "support/ft4_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const fs::path& root() { return rheo::test::test_root("ft4_clumps"); }

// 30 cubes (1920 member spheres); a fast traverse (tip 0.5 m/s) keeps the test short.
const std::string kCase = rheo::test::ft4_case("dt = 1e-5\n", std::string(R"([particles.fill]
count = 30
shape = "cube"
diameter = 3e-3
settle_max_time = 0.08
settle_min_time = 0.03
[program]
preset = "custom"
stop_height = 0.002
start_clearance = 0.001
)") + rheo::test::kFillAndSettleSteps + R"([[program.step]]
kind = "traverse"
label = "test"
test_number = 1
direction = "down"
tip_speed = 0.5
)");

int run(const std::string& name, const std::string& extra) {
    return rheo::test::run_case_cli(root(), name, kCase, "-q " + extra);
}

json summary(const std::string& name) { return json::parse(rheo::test::slurp(root() / name / "summary.json")); }

}  // namespace

TEST(Ft4Clumps, CubeClumpBedRunsEndToEndAndReloadsBitIdentically) {
    ASSERT_EQ(run("full", ""), 0) << rheo::test::slurp(root() / "full.log");
    const json s = summary("full");
    EXPECT_EQ(s["clumps"], 30);
    EXPECT_EQ(s["particles"], 30 * 64);
    EXPECT_EQ(s["particles_lost"], 0);
    ASSERT_EQ(s["clump_shapes"].size(), 1u);
    EXPECT_EQ(s["clump_shapes"][0]["name"], "cube");
    EXPECT_EQ(s["clump_shapes"][0]["spheres"], 64);
    EXPECT_NEAR(s["clump_shapes"][0]["sphere_diameter_min_m"].get<double>(), 0.644e-3, 0.0005e-3);
    EXPECT_EQ(s["psd"]["count"], 30);
    const double e = s["flow_energy_mJ"].get<double>();
    std::printf("30 cube clumps: bed %.2f mm, flow energy %.4f mJ\n", s["bed_height_mm"].get<double>(), e);
    EXPECT_GT(e, 0.0);
    // The bed file holds one row per clump with its pose.
    const std::string bed = rheo::test::slurp(root() / "full" / "bed_settled.csv");
    EXPECT_NE(bed.find("shape,shape_diameter,qw,qx,qy,qz,lx,ly,lz"), std::string::npos);
    EXPECT_NE(bed.find(",cube,"), std::string::npos);

    ASSERT_EQ(run("reload", "--from-bed " + (root() / "full" / "bed_settled.csv").string()), 0)
        << rheo::test::slurp(root() / "reload.log");
    EXPECT_EQ(rheo::test::slurp(root() / "full" / "traverse_01.csv"),
              rheo::test::slurp(root() / "reload" / "traverse_01.csv"));
    EXPECT_EQ(summary("reload")["flow_energy_mJ"].get<double>(), e);
}

// The clump stages (member loads reduced to the bodies, the bodies' two half steps) run inside
// the step's parallel region with barriers around them (step/step.cpp): 1920 member spheres are
// above kParallelMinParticles, so with two threads the rows really split, and the traverse from
// the settled bed must give the same bits as with one.
TEST(Ft4Clumps, OneAndTwoThreadsGiveTheSameBits) {
    const fs::path bed = root() / "full" / "bed_settled.csv";
    if (!fs::exists(bed)) {
        ASSERT_EQ(run("full", ""), 0) << rheo::test::slurp(root() / "full.log");
    }
    ASSERT_EQ(run("t1", "--threads 1 --from-bed " + bed.string()), 0) << rheo::test::slurp(root() / "t1.log");
    ASSERT_EQ(run("t2", "--threads 2 --from-bed " + bed.string()), 0) << rheo::test::slurp(root() / "t2.log");
    EXPECT_EQ(summary("t2")["particles"], 30 * 64);
    EXPECT_EQ(rheo::test::slurp(root() / "t1" / "traverse_01.csv"), rheo::test::slurp(root() / "t2" / "traverse_01.csv"));
    EXPECT_EQ(summary("t1")["flow_energy_mJ"].get<double>(), summary("t2")["flow_energy_mJ"].get<double>());
    EXPECT_GT(summary("t2")["flow_energy_mJ"].get<double>(), 0.0);
}
