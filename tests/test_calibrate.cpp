// test_calibrate.cpp: `rheodem calibrate`'s method on an analytic stand-in model with the
// interface of the simulations (calibrate/analytic_model.h), 2 parameters: a in [0, 1] (linear)
// and b in [1, 100] (log scale, mapped coordinate log10(b) / 2), truth a = 0.4, b = 10:
//   y1 = 2 a + log10 b          (both parameters; alone it pins a combination)
//   y2 = a - 0.5 log10 b + a^2  (both, another combination)
//   y3 = 3 a                    (a only: b is not identifiable from it)
// plus a replicate scatter of SD 0.01 (deterministic in the parameters and the replicate).
// Checks: the known values inside the 90 % intervals, intervals shrinking when a target is added,
// a flat direction along b with y3 alone, determinism, resume after an interruption giving the
// same bits, the MCMC against a known Gaussian, the directory's and the file's input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "calibrate/analytic_model.h"
#include "calibrate/calibrate.h"
#include "calibrate/calibration_file.h"
#include "calibrate/mcmc.h"
#include "core/error.h"
#include "core/rng.h"
#include "support/files.h"
#include "support/input_error.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using namespace rheo::calibrate;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("calibrate"); }

constexpr double kTrueA = 0.4, kTrueB = 10.0;

std::map<std::string, double> responses(const std::vector<double>& p, int replicate) {
    const double a = p[0], lb = std::log10(p[1]);
    std::uint64_t bits_a = 0, bits_b = 0;
    std::memcpy(&bits_a, &p[0], 8);
    std::memcpy(&bits_b, &p[1], 8);
    rheo::Rng rng(bits_a ^ (bits_b * 31) ^ static_cast<std::uint64_t>(replicate + 1) * 0x9e3779b97f4a7c15ULL);
    return {{"y1", 2 * a + lb + 0.01 * rng.normal()},
            {"y2", a - 0.5 * lb + a * a + 0.01 * rng.normal()},
            {"y3", 3 * a + 0.01 * rng.normal()}};
}

CalibrationSpec spec_with(const std::vector<std::string>& targets, std::uint64_t seed = 7) {
    CalibrationSpec s;
    s.name = "analytic";
    s.parameters = {{"a", "a", 0.0, 1.0, false}, {"b", "b", 1.0, 100.0, true}};
    const auto truth = responses({kTrueA, kTrueB}, -1);
    for (const auto& t : targets) s.targets.push_back({t, truth.at(t), 0.05});
    s.budget = 28;
    s.initial = 8;
    s.replicates = 2;
    s.batch = 2;
    s.seed = seed;
    return s;
}

CalibrationOptions quick(const std::string& dir = "", bool resume = false) {
    CalibrationOptions o;
    o.out_dir = dir;
    o.resume = resume;
    o.mcmc.burn_in = 1000;
    o.mcmc.samples = 1500;
    return o;
}

CalibrationResult calibrate(const CalibrationSpec& s, const CalibrationOptions& o = quick()) {
    AnalyticModel m(responses, s.replicates);
    return run_calibration(s, m, o);
}

bool inside(const ParameterSummary& p, double v) { return p.q05 <= v && v <= p.q95; }

}  // namespace

TEST(Calibrate, KnownParametersLieInTheNinetyPercentIntervals) {
    const CalibrationResult r = calibrate(spec_with({"y1", "y2"}));
    ASSERT_EQ(r.posterior.parameters.size(), 2u);
    EXPECT_TRUE(inside(r.posterior.parameters[0], kTrueA))
        << r.posterior.parameters[0].q05 << " .. " << r.posterior.parameters[0].q95;
    EXPECT_TRUE(inside(r.posterior.parameters[1], kTrueB))
        << r.posterior.parameters[1].q05 << " .. " << r.posterior.parameters[1].q95;
    EXPECT_LE(r.simulations, 28);
    EXPECT_LT(r.posterior.rhat.maxCoeff(), 1.1);
    // Both targets fitted: the MAP prediction within 3 combined SDs of each measurement.
    for (const auto& f : r.fits) EXPECT_LT(std::abs(f.z), 3.0) << f.target.response;
    // The verification point was simulated and is near the targets.
    ASSERT_EQ(r.rounds.back().kind, "verify");
    for (const auto& f : r.fits) {
        EXPECT_EQ(f.simulated_n, 2);
        EXPECT_NEAR(f.simulated_mean, f.target.value, 0.25) << f.target.response;
    }
    // Two informative targets: both parameters constrained, no flat direction.
    for (const auto& p : r.posterior.parameters) EXPECT_LT(p.width_ratio, 0.5);
    for (const auto& d : r.directions) EXPECT_NE(d.kind, "flat") << d.text;
}

TEST(Calibrate, IntervalsShrinkWhenATargetIsAdded) {
    const CalibrationResult one = calibrate(spec_with({"y1"}));
    const CalibrationResult two = calibrate(spec_with({"y1", "y2"}));
    for (std::size_t j = 0; j < 2; ++j) {
        const auto& a = one.posterior.parameters[j];
        const auto& b = two.posterior.parameters[j];
        EXPECT_LT(b.u95 - b.u05, 0.7 * (a.u95 - a.u05)) << "parameter " << j;
        EXPECT_TRUE(inside(a, j == 0 ? kTrueA : kTrueB)) << "parameter " << j << " with y1 alone";
    }
    // y1 alone pins 2 a + log10 b: a correlated (negatively) pair, and y2 is suggested (or y3).
    EXPECT_LT(one.posterior.correlation(0, 1), -0.5);
    bool named = false;
    for (const auto& d : one.directions) named = named || d.kind == "correlated" || d.kind == "flat";
    EXPECT_TRUE(named);
    ASSERT_FALSE(one.suggestions.empty());
    EXPECT_LT(one.suggestions[0].volume_ratio, 0.5);
}

TEST(Calibrate, AFlatDirectionIsReportedWhenNoTargetDependsOnAParameter) {
    const CalibrationResult r = calibrate(spec_with({"y3"}));
    EXPECT_TRUE(inside(r.posterior.parameters[0], kTrueA));
    EXPECT_LT(r.posterior.parameters[0].width_ratio, 0.3);
    EXPECT_GT(r.posterior.parameters[1].width_ratio, 0.8);  // b: about its prior
    ASSERT_EQ(r.directions.size(), 2u);
    EXPECT_EQ(r.directions[0].kind, "flat");
    EXPECT_GT(std::abs(r.directions[0].vector(1)), 0.9) << r.directions[0].text;  // along b
    EXPECT_NE(r.directions[0].text.find("b"), std::string::npos);
    // The best next measurement depends on b: y1 or y2, and it would shrink the posterior.
    ASSERT_EQ(r.suggestions.size(), 2u);
    EXPECT_LT(r.suggestions[0].volume_ratio, 0.5);
    EXPECT_LT(r.suggestions[0].sd_ratio(1), 0.5);
}

TEST(Calibrate, SameSeedSameBitsOtherSeedOtherSamples) {
    const fs::path a = root() / "det_a", b = root() / "det_b", c = root() / "det_c";
    calibrate(spec_with({"y1", "y2"}), quick(a.string()));
    calibrate(spec_with({"y1", "y2"}), quick(b.string()));
    calibrate(spec_with({"y1", "y2"}, 8), quick(c.string()));
    for (const char* f : {"posterior.csv", "calibration.json", "convergence.csv"}) {
        ASSERT_FALSE(slurp(a / f).empty()) << f;
        EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
    }
    EXPECT_NE(slurp(a / "posterior.csv"), slurp(c / "posterior.csv"));
    const auto j = nlohmann::json::parse(slurp(a / "calibration.json"));
    EXPECT_EQ(j["parameters"].size(), 2u);
    EXPECT_EQ(j["targets"].size(), 2u);
    EXPECT_TRUE(j["identifiability"].contains("directions"));
    EXPECT_TRUE(fs::exists(a / "rounds" / "r000.json"));
    EXPECT_FALSE(fs::exists(a / "best.toml"));  // no base case
}

TEST(Calibrate, ResumeAfterAnInterruptionGivesTheSameBits) {
    const CalibrationSpec s = spec_with({"y1", "y2"});
    const fs::path ref = root() / "resume_ref", dir = root() / "resume";
    calibrate(s, quick(ref.string()));
    {
        AnalyticModel m(responses, s.replicates);
        m.stop_at_round(3);
        EXPECT_THROW(run_calibration(s, m, quick(dir.string())), Interrupted);
        EXPECT_TRUE(fs::exists(dir / "rounds" / "r002.json"));
        EXPECT_FALSE(fs::exists(dir / "calibration.json"));
    }
    // Without --resume the directory is refused; with another plan too.
    rheo::test::expect_input_error([&] { calibrate(s, quick(dir.string())); }, {"not empty", "--resume"});
    CalibrationSpec other = s;
    other.targets[0].sd = 0.06;
    rheo::test::expect_input_error([&] { calibrate(other, quick(dir.string(), true)); }, {"another plan"});
    AnalyticModel m(responses, s.replicates);
    run_calibration(s, m, quick(dir.string(), true));
    EXPECT_GT(m.calls(), 0);
    for (const char* f : {"posterior.csv", "calibration.json", "convergence.csv", "rounds/r001.json"})
        EXPECT_EQ(slurp(ref / f), slurp(dir / f)) << f;
    // A finished calibration resumed again simulates nothing.
    AnalyticModel again(responses, s.replicates);
    run_calibration(s, again, quick(dir.string(), true));
    EXPECT_EQ(again.calls(), 0);
    EXPECT_EQ(slurp(ref / "posterior.csv"), slurp(dir / "posterior.csv"));
}

TEST(Calibrate, MetropolisSamplesACorrelatedGaussian) {
    // N(mean (0.5, 0.4), sd (0.05, 0.1), correlation 0.8) in the unit box.
    const double s1 = 0.05, s2 = 0.1, rho = 0.8;
    const auto logp = [&](const Eigen::VectorXd& u) {
        if (u.minCoeff() < 0 || u.maxCoeff() > 1) return -std::numeric_limits<double>::infinity();
        const double a = (u(0) - 0.5) / s1, b = (u(1) - 0.4) / s2;
        return -0.5 * (a * a - 2 * rho * a * b + b * b) / (1 - rho * rho);
    };
    std::vector<Eigen::VectorXd> starts;
    for (double x : {0.3, 0.5, 0.6, 0.7}) starts.push_back(Eigen::Vector2d(x, 0.4));
    McmcOptions o;
    o.burn_in = 2000;
    o.samples = 5000;
    const McmcResult r = random_walk_metropolis(logp, starts, o);
    const Eigen::VectorXd m = r.samples.colwise().mean();
    const Eigen::MatrixXd c = r.samples.rowwise() - m.transpose();
    const Eigen::MatrixXd cov = c.transpose() * c / static_cast<double>(r.samples.rows() - 1);
    EXPECT_NEAR(m(0), 0.5, 0.01);
    EXPECT_NEAR(m(1), 0.4, 0.02);
    EXPECT_NEAR(std::sqrt(cov(0, 0)), s1, 0.1 * s1);
    EXPECT_NEAR(std::sqrt(cov(1, 1)), s2, 0.1 * s2);
    EXPECT_NEAR(cov(0, 1) / std::sqrt(cov(0, 0) * cov(1, 1)), rho, 0.05);
    EXPECT_LT(r.rhat.maxCoeff(), 1.05);
    EXPECT_GT(r.acceptance, 0.1);
    EXPECT_LT(r.acceptance, 0.6);
    // Split R-hat of chains stuck apart is large.
    Eigen::MatrixXd stuck(400, 1);
    for (int i = 0; i < 400; ++i) stuck(i, 0) = (i < 200 ? 0.0 : 1.0) + 0.01 * (i % 7);
    EXPECT_GT(split_rhat(stuck, 2)(0), 2.0);
}

TEST(Calibrate, SpecErrors) {
    using rheo::test::expect_input_error;
    CalibrationSpec s = spec_with({"y1"});
    s.budget = 10;  // 8 start points + verification x 2 replicates = 18
    expect_input_error([&] { check_spec(s, "cal"); }, {"budget = 10", "18"});
    s = spec_with({"y1"});
    s.targets[0].sd = 0;
    expect_input_error([&] { check_spec(s, "cal"); }, {"y1", "sd = 0"});
    s = spec_with({"y1"});
    s.parameters[1].low = 0;
    expect_input_error([&] { check_spec(s, "cal"); }, {"\"b\"", "log"});
    s = spec_with({"y1"});
    s.targets[0].response = "nope";  // a response the model does not give
    expect_input_error([&] { calibrate(s); }, {"nope", "y1, y2, y3"});
}

TEST(Calibrate, FileErrorsNameTheFileKeyAndValue) {
    using rheo::test::expect_input_error;
    std::ofstream(root() / "base.toml") << rheo::test::kTinyStudyBase;
    const auto write = [&](const std::string& name, const std::string& text) {
        const fs::path p = root() / (name + ".toml");
        std::ofstream(p) << "[calibration]\nbase_case = \"base.toml\"\nbudget = 12\n" << text;
        return p.string();
    };
    const std::string par = "[[parameters]]\nkey = \"pairs.particle-blade.friction\"\nlabel = \"mu_b\"\nlow = 0.1\nhigh = 0.6\n";
    const std::string tgt = "[[targets]]\nresponse = \"flow_energy_mJ\"\nvalue = 1.5\nsd = 0.1\n";
    const CalibrationSpec ok = load_calibration(write("ok", par + tgt));
    EXPECT_EQ(ok.initial, 4);  // 2 d + 2
    EXPECT_EQ(ok.parameters[0].label, "mu_b");
    EXPECT_EQ(ok.targets[0].sd, 0.1);
    EXPECT_TRUE(ok.replicate_variance);
    EXPECT_FALSE(load_calibration(write("norep", "replicate_variance = false\n" + par + tgt)).replicate_variance);
    const auto bad = [&](const std::string& name, const std::string& text, std::initializer_list<const char*> what) {
        const std::string p = write(name, text);
        expect_input_error([&] { load_calibration(p); }, what);
        expect_input_error([&] { load_calibration(p); }, {p.c_str()});
    };
    bad("nokey", "[[parameters]]\nkey = \"pairs.particle-blade.frictionn\"\nlow = 0\nhigh = 1\n" + tgt,
        {"frictionn", "not a key"});
    bad("range", "[[parameters]]\nkey = \"pairs.particle-blade.friction\"\nlow = -0.5\nhigh = 0.6\n" + tgt,
        {"low", "-0.5"});
    bad("order", "[[parameters]]\nkey = \"pairs.particle-blade.friction\"\nlow = 0.6\nhigh = 0.1\n" + tgt,
        {"high", "0.1"});
    bad("scale", "[[parameters]]\nkey = \"pairs.particle-blade.friction\"\nlow = 0.1\nhigh = 0.6\nscale = \"cubic\"\n" + tgt,
        {"scale", "cubic", "log"});
    bad("sd", par + "[[targets]]\nresponse = \"bfe_mJ\"\nvalue = 1\nsd = -1\n", {"sd", "-1"});
    bad("unknown", par + tgt + "[[targets]]\nresponse = \"si\"\nvalue = 1\nsd = 1\nsdd = 2\n", {"sdd"});
    bad("notargets", par, {"targets"});
    bad("budget", "initial = 20\n" + par + tgt, {"budget = 12", "initial"});
    bad("integer", "[[parameters]]\nkey = \"particles.fill.count\"\nlow = 50\nhigh = 200\n" + tgt,
        {"particles.fill.count", "real number"});
}

TEST(Calibrate, SobolStartAndChosenCandidates) {
    CalibrationSpec s = spec_with({"y3"});
    s.design = "sobol";
    s.candidates = {"y2"};
    s.verify = false;
    const CalibrationResult r = calibrate(s);
    ASSERT_EQ(r.rounds[0].u.rows(), 8);
    EXPECT_EQ(r.rounds[0].u.row(0).norm(), 0.0);  // the Sobol sequence starts at the origin
    EXPECT_EQ(r.rounds[0].u(1, 0), 0.5);
    ASSERT_EQ(r.suggestions.size(), 1u);
    EXPECT_EQ(r.suggestions[0].response, "y2");
    EXPECT_NE(r.rounds.back().kind, "verify");
    for (const auto& f : r.fits) EXPECT_EQ(f.simulated_n, 0);
}
