// test_ft4_preflight.cpp: run/preflight.h, the checks `rheodem run` makes before its first step
// (and `rheodem validate` makes the same way): what cannot be meant in a program, the blade and
// the vessel is refused with the key, the value and what is allowed; what is fine passes and is
// described. The command-line side (no run directory for a refused program) is in test_cli.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "config/load_config.h"
#include "core/error.h"
#include "model/model.h"
#include "run/preflight.h"

using namespace rheo;

namespace {

// 50 spheres of 2 mm in the 25 mm vessel (rim 85 mm above the floor); `more` is appended.
std::string vessel_case(const std::string& more) {
    return R"(
[run]
dt = 1e-5
[vessel]
preset = "ft4-25mm"
[particles.fill]
count = 50
diameter = 0.002
)" + more;
}

Preflight check(const std::string& text, const std::vector<std::string>& overrides = {},
                bool from_bed = false) {
    const LoadedConfig l = load_config_string(text, "case.toml", overrides, from_bed);
    return preflight(l.config, compile(l.config));
}

// The message of the InputError the case gets ("" if it passes).
std::string refusal(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
        check(text, overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// Every word of `words` in the refusal of `text`.
void expect_refused(const std::string& text, const std::vector<std::string>& words,
                    const std::vector<std::string>& overrides = {}) {
    const std::string msg = refusal(text, overrides);
    ASSERT_FALSE(msg.empty()) << text;
    EXPECT_EQ(msg.rfind("case.toml: ", 0), 0u) << msg;
    for (const std::string& w : words) EXPECT_NE(msg.find(w), std::string::npos) << "'" << w << "' in: " << msg;
}

const std::string kCustom = "[program]\npreset = \"custom\"\n";
std::string step(const std::string& keys) { return "[[program.step]]\n" + keys; }

}  // namespace

TEST(Ft4Preflight, PresetsPassAndAreDescribed) {
    const Preflight paper = check(vessel_case("[program]\npreset = \"paper\"\n"));
    EXPECT_EQ(paper.program, "3 program steps: 1 fill, 1 settle, 1 test");
    EXPECT_EQ(paper.traverses, 1);
    // Settling up to settle_max_time (3 s, checked every 100 steps), then a traverse of at most the
    // rim (85 mm) + start_clearance (2 mm) at 100 mm/s tan 5 deg.
    EXPECT_EQ(paper.steps, 300000 + 100 + std::llround(0.087 / (0.1 * std::tan(5 * M_PI / 180)) / 1e-5));
    const Preflight svfr = check(vessel_case("[program]\npreset = \"stability-variable-flow-rate\"\n"));
    EXPECT_EQ(svfr.program, "26 program steps: 1 fill, 1 settle, 12 condition, 1 split, 11 test");
    EXPECT_EQ(svfr.traverses, 46);
    const Preflight se = check(vessel_case("[program]\npreset = \"specific-energy\"\n"));
    EXPECT_EQ(se.traverses, 30);
    // A plain run: its steps.
    EXPECT_EQ(check("[run]\ndt = 1e-5\nduration = 0.01\n[[particles.spheres]]\nposition = [0, 0, 0.05]\n"
                    "radius = 0.001\n").steps, 1000);
}

TEST(Ft4Preflight, BladeMustFitInsideTheBore) {
    expect_refused(vessel_case("[program]\npreset = \"paper\"\n[blade]\npreset = \"ft4-48mm\"\n"),
                   {"blade.preset = \"ft4-48mm\"", "48 mm", "bore of 25 mm", "ft4-23.5mm"});
    expect_refused(vessel_case("[program]\npreset = \"paper\"\n[blade]\ndiameter = 0.025\n"),
                   {"blade.diameter = 0.025", "25 mm"});
    EXPECT_EQ(refusal(vessel_case("[program]\npreset = \"paper\"\n[blade]\ndiameter = 0.0245\n")), "");
    // The 48 mm blade fits the 50 mm vessel ("auto" picks it).
    std::string big = vessel_case("[program]\npreset = \"paper\"\n[blade]\npreset = \"ft4-48mm\"\n");
    big.replace(big.find("ft4-25mm"), 8, "ft4-50mm");
    EXPECT_EQ(refusal(big), "");
}

TEST(Ft4Preflight, ProgramNeedsABladeAndParticles) {
    expect_refused(vessel_case("[program]\npreset = \"paper\"\n[blade]\npreset = \"none\"\n"),
                   {"no blade", "blade.preset"});
    expect_refused("[run]\ndt = 1e-5\n[vessel]\npreset = \"ft4-25mm\"\n[program]\npreset = \"paper\"\n",
                   {"no particles"});
    // A program without traverses needs no blade.
    EXPECT_EQ(refusal(vessel_case(kCustom + step("kind = \"settle\"\n") + "[blade]\npreset = \"none\"\n")), "");
}

TEST(Ft4Preflight, TipSpeedsAbove1MetrePerSecondNeedAllowFastBlade) {
    const std::string mm = vessel_case("[program]\npreset = \"paper\"\ntest_tip_speed = 100\n");
    expect_refused(mm, {"program.test_tip_speed = 100 m/s", "at most 1 m/s", "mm/s", "checks.allow_fast_blade"});
    EXPECT_EQ(refusal(mm, {"checks.allow_fast_blade=true"}), "");
    expect_refused(vessel_case("[program]\npreset = \"paper\"\nconditioning_tip_speed = 60\n"),
                   {"program.conditioning_tip_speed = 60"});
    expect_refused(vessel_case("[program]\npreset = \"stability-variable-flow-rate\"\n"
                               "vfr_tip_speeds = [0.1, 0.07, 40, 0.01]\n"),
                   {"program.vfr_tip_speeds[2] = 40"});
    expect_refused(vessel_case(kCustom + step("kind = \"traverse\"\ntip_speed = 2.0\n")),
                   {"program step 1 of 1 (traverse", "tip_speed = 2 m/s"});
    // The axial speed v_tip tan|alpha| too.
    expect_refused(vessel_case("[program]\npreset = \"paper\"\ntest_tip_speed = 0.5\ntest_helix_angle_deg = -80\n"),
                   {"program.test_helix_angle_deg = -80", "along its axis"});
    // [[meshes.motion]] helices as well.
    const std::string mesh = "[run]\ndt = 1e-5\nduration = 0.01\n[[meshes]]\nname = \"b\"\npreset = \"ft4-23.5mm\"\n"
                             "[[meshes.motion]]\nkind = \"helix\"\ntip_speed = 3\ndistance = 0.001\n"
                             "[[particles.spheres]]\nposition = [0, 0, 0.05]\nradius = 0.001\n";
    expect_refused(mesh, {"meshes \"b\" motion segment 1", "tip_speed = 3 m/s"});
    EXPECT_EQ(refusal(mesh, {"checks.allow_fast_blade=true"}), "");
}

TEST(Ft4Preflight, SettleTimesInOrder) {
    // (`more` continues the [particles.fill] table.)
    expect_refused(vessel_case("settle_min_time = 2.0\nsettle_max_time = 1.0\n[program]\npreset = \"paper\"\n"),
                   {"particles.fill.settle_min_time = 2 s", "settle_max_time = 1 s"});
    EXPECT_EQ(refusal(vessel_case("settle_min_time = 1.0\nsettle_max_time = 1.0\n[program]\npreset = \"paper\"\n")),
              "");
}

TEST(Ft4Preflight, EmptyAndMeaninglessSteps) {
    expect_refused(vessel_case(kCustom), {"program.preset = \"custom\" has no [[program.step]]"});
    // Only fill and settle: nothing is left with --from-bed.
    const std::string only_fill = vessel_case(kCustom + step("kind = \"fill\"\n") + step("kind = \"settle\"\n"));
    EXPECT_EQ(refusal(only_fill), "");
    EXPECT_THROW(check(only_fill, {}, true), InputError);
    expect_refused(vessel_case(kCustom + step("kind = \"pause\"\n")), {"duration = 0 s", "a pause needs"});
    expect_refused(vessel_case(kCustom + step("kind = \"traverse\"\nduration = 1.0\n")),
                   {"only a \"pause\" step has a duration"});
    expect_refused(vessel_case(kCustom + step("kind = \"condition\"\nreturn_up = false\n")), {"return_up"});
    expect_refused(vessel_case(kCustom + step("kind = \"pause\"\nduration = 0.1\nstart_height = 0.02\n")),
                   {"start_height = 0.02 m", "only condition, test and traverse"});
}

TEST(Ft4Preflight, FixedHeightsAgainstEachOtherTheRimAndTheSplit) {
    // The issue's case: a downward traverse whose stop is above its start.
    expect_refused(vessel_case(kCustom + step("kind = \"fill\"\n") + step("kind = \"settle\"\n") +
                               step("kind = \"traverse\"\nstart_height = 0.01\nstop_height = 0.02\n")),
                   {"program step 3 of 3", "does not go down", "start_height = 0.01", "stop_height = 0.02"});
    expect_refused(vessel_case(kCustom + step("kind = \"traverse\"\ndirection = \"up\"\nstart_height = 0.02\n"
                                              "stop_height = 0.01\n")),
                   {"does not go up"});
    // A test's own start against the program's stop height.
    expect_refused(vessel_case(kCustom + step("kind = \"test\"\nstart_height = 0.003\n")),
                   {"program.stop_height = 0.004", "does not go down"});
    // Against the rim (85 mm): heights in mm taken as m.
    expect_refused(vessel_case("[program]\npreset = \"paper\"\nstop_height = 4\n"),
                   {"program.stop_height = 4 m", "rim"});
    // (start_clearance above 1 m is out of its plausible range already, config/range.h.)
    expect_refused(vessel_case("[program]\npreset = \"paper\"\nstart_clearance = 0.09\n"),
                   {"program.start_clearance = 0.09 m", "rim"});
    expect_refused(vessel_case(kCustom + step("kind = \"test\"\nstart_height = 0.09\n")),
                   {"start_height = 0.09 m is above the vessel rim"});
    expect_refused(vessel_case("[program]\npreset = \"specific-energy\"\nsplit_height = 0.09\n"),
                   {"program.split_height = 0.09", "rim"});
    // After the split the bed ends at the split height.
    expect_refused(vessel_case("[program]\npreset = \"specific-energy\"\nsplit_height = 0.004\n"),
                   {"program.stop_height = 0.004 m is not below program.split_height = 0.004 m"});
    // A split needs a split height (a custom vessel has no nominal volume).
    std::string custom_vessel = vessel_case(kCustom + step("kind = \"split\"\n"));
    custom_vessel.replace(custom_vessel.find("preset = \"ft4-25mm\""), 19,
                          "preset = \"custom\"\ndiameter = 0.025\nheight = 0.085");
    expect_refused(custom_vessel, {"program.split_height is 0"});
    // Heights that depend on the bed top are left to the run: an automatic start and a fixed stop.
    EXPECT_EQ(refusal(vessel_case(kCustom + step("kind = \"traverse\"\nstop_height = 0.05\n"))), "");
}

TEST(Ft4Preflight, StepCountsAreBounded) {
    expect_refused(vessel_case("[program]\npreset = \"paper\"\ntest_helix_angle_deg = -1e-9\n"),
                   {"program step 3 of 3 (test", "time steps", "at most 1e+12"});
    // Times are at most 1e5 s (config/range.h), so the bound is reached with a small dt.
    expect_refused(vessel_case(kCustom + step("kind = \"pause\"\nduration = 1e4\n")), {"a pause of"},
                   {"run.dt=1e-9"});
    expect_refused(vessel_case("[program]\npreset = \"paper\"\npause = 1e4\n"), {"program.pause"},
                   {"run.dt=1e-9"});
    // A plain run: nothing to run, or more steps than can finish (1e300 s used to print as a
    // negative count).
    expect_refused("[run]\ndt = 1e-5\n[[particles.spheres]]\nposition = [0, 0, 0.05]\nradius = 0.001\n",
                   {"nothing to run"});
    expect_refused("[run]\ndt = 1e-9\nduration = 1e4\n[[particles.spheres]]\nposition = [0, 0, 0.05]\n"
                   "radius = 0.001\n",
                   {"run.duration = 10000 s", "at most 1e+12"});
}
