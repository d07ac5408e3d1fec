// test_calibrate_curve.cpp: the energy gradient curve as a calibration target
// (calibrate/curve_target.h, docs/calibration.md "Curve targets"). An analytic curve model:
// traverse rows every 0.25 mm from 0 to 40 mm with gradient g(h) = a + c h / 40 (mJ/mm), a in
// [0, 1] linear, c in [0.1, 10] log, truth a = 0.4, c = 2, plus a replicate scatter of SD 0.01
// per bin; four bins of 10 mm compared bin by bin recover both parameters. The curve target's
// file and inline forms, its errors, and the binning of a run directory's traverse files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "calibrate/analytic_model.h"
#include "calibrate/calibrate.h"
#include "calibrate/calibration_file.h"
#include "calibrate/curve_target.h"
#include "core/rng.h"
#include "support/files.h"
#include "support/input_error.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using namespace rheo::calibrate;

namespace {

const fs::path& root() { return rheo::test::test_root("calibrate_curve"); }

constexpr double kTrueA = 0.4, kTrueC = 2.0;

void rows(double a, double c, std::vector<double>& h, std::vector<double>& g) {
    h.clear();
    g.clear();
    for (int i = 160; i >= 0; --i) {  // a downward traverse
        h.push_back(0.25 * i);
        g.push_back(a + c * h.back() / 40.0);
    }
}

CalibrationSpec curve_spec() {
    CalibrationSpec s;
    s.name = "curve";
    s.parameters = {{"a", "a", 0.0, 1.0, false}, {"c", "c", 0.1, 10.0, true}};
    std::vector<double> h, g;
    rows(kTrueA, kTrueC, h, g);
    for (double centre : {5.0, 15.0, 25.0, 35.0}) {
        Target t;
        t.response = curve_bin_response(7, centre);
        t.curve_test = 7;
        t.curve_height_mm = centre;
        t.curve_half_width_mm = 5.0;
        t.value = bin_mean(h, g, {7, centre, 5.0});
        t.sd = 0.03;
        s.targets.push_back(t);
    }
    s.budget = 24;
    s.initial = 8;
    s.replicates = 2;
    s.batch = 2;
    s.seed = 11;
    return s;
}

}  // namespace

TEST(CalibrateCurve, RecoversTwoParametersFromTheGradientCurveBinByBin) {
    const CalibrationSpec s = curve_spec();
    EXPECT_EQ(s.targets[1].response, "gradient_t7_h15.00");
    EXPECT_NEAR(s.targets[1].value, 0.4 + 2.0 * 15.0 / 40.0, 1e-12);  // symmetric rows: the centre's value
    const auto model = [&](const std::vector<double>& p, int replicate) {
        std::vector<double> h, g;
        rows(p[0], p[1], h, g);
        std::uint64_t bits = 0;
        std::memcpy(&bits, &p[0], 8);
        rheo::Rng rng(bits ^ static_cast<std::uint64_t>(replicate + 1) * 0x9e3779b97f4a7c15ULL);
        std::map<std::string, double> out;
        for (const auto& t : s.targets)
            out[t.response] = bin_mean(h, g, {t.curve_test, t.curve_height_mm, t.curve_half_width_mm}) +
                              0.01 * rng.normal();
        return out;
    };
    AnalyticModel m(model, s.replicates);
    CalibrationOptions o;
    o.mcmc.burn_in = 1000;
    o.mcmc.samples = 1500;
    const CalibrationResult r = run_calibration(s, m, o);
    ASSERT_EQ(r.posterior.parameters.size(), 2u);
    EXPECT_LE(r.simulations, 24);
    const double truth[2] = {kTrueA, kTrueC};
    for (int j = 0; j < 2; ++j) {
        const ParameterSummary& p = r.posterior.parameters[static_cast<std::size_t>(j)];
        EXPECT_LE(p.q05, truth[j]) << j;
        EXPECT_GE(p.q95, truth[j]) << j;
        EXPECT_LT(p.width_ratio, 0.5) << j;
    }
    for (const auto& d : r.directions) EXPECT_NE(d.kind, "flat") << d.text;
    ASSERT_EQ(r.fits.size(), 4u);
    for (const auto& f : r.fits) EXPECT_LT(std::abs(f.z), 3.0) << f.target.response;
}

TEST(CalibrateCurve, InlinePointsAndCsvFileGiveTheSameTargets) {
    std::ofstream(root() / "base.toml") << rheo::test::kTinyStudyBase;
    const std::string head = "[calibration]\nbase_case = \"base.toml\"\nbudget = 12\n[[parameters]]\n"
                             "key = \"pairs.particle-blade.friction\"\nlow = 0.1\nhigh = 0.6\n[[targets]]\n";
    std::ofstream(root() / "inline.toml")
        << head << "curve = \"energy_gradient\"\ntest = 1\npoints = [[5.0, 0.3, 0.05], [7.0, 0.25, 0.04], "
                   "[10.0, 0.1, 0.03]]\n";
    std::ofstream(root() / "g.csv") << "height_mm,gradient_mJ_per_mm,sd\n5.0,0.3,0.05\n7.0,0.25,0.04\r\n10,0.1,0.03\n";
    std::ofstream(root() / "file.toml") << head << "curve = \"energy_gradient\"\ntest = 1\nfile = \"g.csv\"\n"
                                        << "[[targets]]\nresponse = \"flow_energy_mJ\"\nvalue = 2\nsd = 0.1\n";
    const CalibrationSpec a = load_calibration((root() / "inline.toml").string());
    const CalibrationSpec b = load_calibration((root() / "file.toml").string());
    ASSERT_EQ(a.targets.size(), 3u);
    ASSERT_EQ(b.targets.size(), 4u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(a.targets[i].response, b.targets[i].response);
        EXPECT_EQ(a.targets[i].value, b.targets[i].value);
        EXPECT_EQ(a.targets[i].sd, b.targets[i].sd);
        EXPECT_EQ(a.targets[i].curve_test, 1);
        EXPECT_EQ(a.targets[i].curve_half_width_mm, 1.0);  // default bin: the smallest spacing, 2 mm
    }
    EXPECT_EQ(a.targets[2].response, "gradient_t1_h10.00");
    EXPECT_EQ(a.targets[2].curve_height_mm, 10.0);
    EXPECT_EQ(b.targets[3].curve_test, 0);
    std::ofstream(root() / "bin.toml") << head << "curve = \"energy_gradient\"\ntest = 2\nbin_mm = 0.5\n"
                                       << "points = [[5.0, 0.3, 0.05]]\n";
    const CalibrationSpec c = load_calibration((root() / "bin.toml").string());
    ASSERT_EQ(c.targets.size(), 1u);
    EXPECT_EQ(c.targets[0].curve_half_width_mm, 0.25);
    EXPECT_EQ(c.targets[0].response, "gradient_t2_h5.00");

    using rheo::test::expect_input_error;
    const auto bad = [&](const std::string& name, const std::string& text, std::initializer_list<const char*> what) {
        const fs::path p = root() / (name + ".toml");
        std::ofstream(p) << head << text;
        expect_input_error([&] { load_calibration(p.string()); }, what);
    };
    const std::string pts = "points = [[5.0, 0.3, 0.05]]\n";
    bad("kind", "curve = \"torque\"\ntest = 1\n" + pts, {"curve", "torque", "energy_gradient"});
    bad("response", "curve = \"energy_gradient\"\nresponse = \"bfe_mJ\"\ntest = 1\n" + pts, {"response", "not with curve"});
    bad("notest", "curve = \"energy_gradient\"\n" + pts, {"test", "required"});
    bad("test0", "curve = \"energy_gradient\"\ntest = 0\n" + pts, {"test", "0"});
    bad("neither", "curve = \"energy_gradient\"\ntest = 1\n", {"points", "file"});
    bad("both", "curve = \"energy_gradient\"\ntest = 1\nfile = \"g.csv\"\n" + pts, {"points", "not both"});
    bad("nofile", "curve = \"energy_gradient\"\ntest = 1\nfile = \"none.csv\"\n", {"none.csv", "no such file"});
    bad("order", "curve = \"energy_gradient\"\ntest = 1\npoints = [[5.0, 0.3, 0.05], [4.0, 0.3, 0.05]]\n",
        {"points", "increase"});
    bad("sd", "curve = \"energy_gradient\"\ntest = 1\npoints = [[5.0, 0.3, 0.0]]\n", {"points", "sd = 0"});
    bad("columns", "curve = \"energy_gradient\"\ntest = 1\npoints = [[5.0, 0.3]]\n", {"points"});
    bad("bin", "curve = \"energy_gradient\"\ntest = 1\nbin_mm = 0\n" + pts, {"bin_mm", "0"});
    bad("twice", "curve = \"energy_gradient\"\ntest = 1\n" + pts + "[[targets]]\ncurve = \"energy_gradient\"\n"
                 "test = 1\n" + pts, {"gradient_t1_h5.00", "twice"});
    const auto bad_csv = [&](const std::string& name, const std::string& csv, std::initializer_list<const char*> what) {
        std::ofstream(root() / (name + ".csv")) << csv;
        bad(name, "curve = \"energy_gradient\"\ntest = 1\nfile = \"" + name + ".csv\"\n", what);
    };
    bad_csv("header", "height,gradient,sd\n5,0.3,0.05\n", {"header.csv:1", "height_mm,gradient_mJ_per_mm,sd"});
    bad_csv("cell", "height_mm,gradient_mJ_per_mm,sd\n5,0.3,0.05\n6,x,0.05\n", {"cell.csv:3", "6,x,0.05"});
    bad_csv("csvsd", "height_mm,gradient_mJ_per_mm,sd\n5,0.3,-1\n", {"csvsd.csv:2", "sd = -1"});
    bad_csv("csvorder", "height_mm,gradient_mJ_per_mm,sd\n5,0.3,1\n5,0.3,1\n", {"csvorder.csv:3", "increase"});
    bad_csv("empty", "", {"empty.csv", "header"});
}

TEST(CalibrateCurve, BinsTheTestRowsOfARunDirectorysTraverses) {
    const fs::path run = root() / "run";
    fs::create_directories(run);
    const std::string head =
        "height_mm,time_s,force_N,torque_mNm,energy_gradient_mJ_per_mm,power_mW,energy_mJ,work_mJ,contacts,kind,test\n";
    std::ofstream(run / "traverse_01.csv") << head << "10,0,0,0,9,0,0,0,0,conditioning-down,0\n"
                                                      "6,0,0,0,9,0,0,0,0,conditioning-down,0\n";
    std::ofstream(run / "traverse_02.csv") << head << "10,0,0,0,1,0,0,0,0,test,7\n9,0,0,0,2,0,0,0,0,test,7\n"
                                                      "8,0,0,0,4,0,0,0,0,test,7\n7,0,0,0,8,0,0,0,0,test,7\n";
    std::ofstream(run / "traverse_03.csv") << head << "9,0,0,0,5,0,0,0,0,test-up,7\n9,0,0,0,6,0,0,0,0,test,8\n";
    std::vector<double> h, g;
    ASSERT_TRUE(read_test_curve(run.string(), 7, h, g));
    ASSERT_EQ(h.size(), 4u);  // kind "test" of test 7 only
    EXPECT_EQ(bin_mean(h, g, {7, 9.0, 1.0}), (1.0 + 2.0 + 4.0) / 3.0);
    EXPECT_EQ(bin_mean(h, g, {7, 7.25, 0.5}), 8.0);
    EXPECT_TRUE(std::isnan(bin_mean(h, g, {7, 3.0, 0.5})));  // no row in the bin
    ASSERT_TRUE(read_test_curve(run.string(), 8, h, g));
    EXPECT_EQ(g, std::vector<double>{6.0});
    EXPECT_FALSE(read_test_curve(run.string(), 9, h, g));
    EXPECT_FALSE(read_test_curve((root() / "none").string(), 7, h, g));
}
