// test_ft4_module_analysis.cpp: the evaluation of the FT4 compressibility, shear cell and wall
// friction tests (src/ft4/compressibility.h, yield_locus.h, wall_friction.h and their writers;
// docs/ft4-modules.md). Closed forms: a yield locus built from a known cohesion and angle gives
// them back with sigma_c = 2c(1+sin phi)/cos phi, a major principal stress circle that passes
// through the pre-shear point and touches the locus (checked by sampling the circle), and ffc;
// c = 0 gives sigma_c = 0 and ffc = inf; the edge cases leave their notes; compressibility of
// given heights; the wall friction angle of tau = sigma tan 20 deg; tau = 3T/(2 pi R^3) against
// the integral of tau r dA; the JSON keys and CSV columns h-press writes; argument errors; the
// Python tests' synthetic run directory is what the writers write today; a study takes the
// modules' headline values as responses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support/files.h"
#include "support/ft4_module_run.h"

#include "ft4/compressibility.h"
#include "ft4/compressibility_output.h"
#include "ft4/line_fit.h"
#include "ft4/module_trace.h"
#include "ft4/shear_cell_output.h"
#include "ft4/stress_key.h"
#include "ft4/wall_friction.h"
#include "ft4/wall_friction_output.h"
#include "ft4/yield_locus.h"
#include "study/results.h"
#include "study/study_dir.h"

using namespace rheo;
using ojson = nlohmann::ordered_json;

namespace {

constexpr double kPi = std::numbers::pi;
double rad(double deg) { return deg * kPi / 180.0; }

// Failure points on tau = c + sigma tan(phi) at the normal stresses [Pa].
std::vector<ShearPoint> locus_points(double c, double phi_deg, const std::vector<double>& sigmas) {
    std::vector<ShearPoint> pts;
    for (double s : sigmas) pts.push_back({s, c + s * std::tan(rad(phi_deg))});
    return pts;
}

// The largest height of the circle (centre sm on the sigma axis, radius r) above the line
// tau = c + m sigma, sampled at 20001 points of its upper half: 0 for a tangent circle, > 0 for
// one that crosses the line, < 0 for one that stays below it without touching.
double circle_above_line(double sm, double r, double c, double m) {
    double worst = -std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 20000; ++i) {
        const double t = kPi * i / 20000.0;
        const double s = sm + r * std::cos(t), tau = r * std::sin(t);
        // signed perpendicular distance above the line
        worst = std::max(worst, (tau - (c + m * s)) / std::sqrt(1 + m * m));
    }
    return worst;
}

bool has_note(const std::vector<std::string>& notes, const std::string& part) {
    for (const auto& n : notes)
        if (n.find(part) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST(Ft4ModuleAnalysis, LineFitGivesTheLineAndRSquared) {
    const LineFit f = fit_line({1, 2, 3, 4}, {3, 5, 7, 9});
    ASSERT_TRUE(f.ok);
    EXPECT_NEAR(f.slope, 2, 1e-12);
    EXPECT_NEAR(f.intercept, 1, 1e-12);
    EXPECT_NEAR(f.r_squared, 1, 1e-12);
    const LineFit g = fit_line({0, 1, 2, 3}, {1, 0, 3, 2});
    ASSERT_TRUE(g.ok);
    EXPECT_NEAR(g.slope, 0.6, 1e-12);
    EXPECT_NEAR(g.intercept, 0.6, 1e-12);
    EXPECT_NEAR(g.r_squared, 1 - 3.2 / 5.0, 1e-12);
    EXPECT_FALSE(fit_line({1}, {2}).ok);
    EXPECT_FALSE(fit_line({2, 2}, {1, 3}).ok);
    EXPECT_DOUBLE_EQ(fit_line({1, 2, 3}, {4, 4, 4}).r_squared, 1.0);
}

TEST(Ft4ModuleAnalysis, YieldLocusFromKnownCohesionAndAngle) {
    const double c = 1200, phi = 32;
    const auto pts = locus_points(c, phi, {3000, 4000, 5000, 6000, 7000});
    const double m = std::tan(rad(phi));
    // A steady pre-shear point just below the extrapolated locus at 9 kPa.
    const ShearPoint pre{9000, 0.97 * (c + 9000 * m)};
    const YieldLocus y = yield_locus(pre, pts);
    EXPECT_NEAR(y.cohesion, c, 1e-8);
    EXPECT_NEAR(y.slope, m, 1e-12);
    EXPECT_NEAR(y.angle_internal_friction_deg, phi, 1e-9);
    EXPECT_NEAR(y.r_squared, 1, 1e-12);
    EXPECT_FALSE(y.negative_cohesion);
    EXPECT_TRUE(y.notes.empty()) << y.notes.front();
    const double s = std::sin(rad(phi)), k = std::cos(rad(phi));
    EXPECT_NEAR(y.unconfined_yield_strength, 2 * c * (1 + s) / k, 1e-8);
    // The UYS circle passes through the origin and touches the locus.
    EXPECT_NEAR(circle_above_line(y.unconfined_yield_strength / 2, y.unconfined_yield_strength / 2, c, m), 0, 1e-4);

    // The MPS circle: through the pre-shear point, tangent to the locus, the larger of the two.
    const double sm = y.mps_circle_centre, r = y.mps_circle_radius;
    EXPECT_NEAR(std::hypot(pre.normal_stress - sm, pre.shear_stress), r, 1e-7);
    EXPECT_NEAR(r, sm * s + c * k, 1e-7);                      // centre-to-line distance = radius
    EXPECT_NEAR(circle_above_line(sm, r, c, m), 0, 1e-3);      // touches, never crosses (sampled)
    EXPECT_GT(circle_above_line(sm, 1.01 * r, c, m), 1.0);     // a larger circle would cross
    EXPECT_NEAR(y.major_principal_stress, sm + r, 1e-9);
    EXPECT_GT(y.major_principal_stress, pre.normal_stress);
    // It touches the locus at or left of the pre-shear point (the measured locus ends there).
    EXPECT_LE(sm - r * s, pre.normal_stress);
    // Independently: the circle tangent to the locus at sigma_t has its centre at
    // sigma_t + tau_t tan(phi) and radius tau_t / cos(phi); bisect on sigma_t in [0, sigma_pre]
    // for the one through the pre-shear point.
    auto g = [&](double st) {
        const double tt = c + m * st;
        return std::hypot(st + tt * m - pre.normal_stress, pre.shear_stress) - tt / k;
    };
    double lo = 0, hi = pre.normal_stress;
    ASSERT_LT(g(lo) * g(hi), 0);
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (g(mid) * g(lo) > 0 ? lo : hi) = mid;
    }
    EXPECT_NEAR(sm, lo + (c + m * lo) * m, 1e-6);
    EXPECT_NEAR(r, (c + m * lo) / k, 1e-6);
    EXPECT_NEAR(y.ffc, y.major_principal_stress / y.unconfined_yield_strength, 1e-12);
    EXPECT_NEAR(y.effective_angle_deg, std::asin(r / sm) * 180 / kPi, 1e-12);
    EXPECT_GT(y.effective_angle_deg, phi);  // a cohesive locus: phi_e > phi
}

TEST(Ft4ModuleAnalysis, PreShearPointOnTheLocusGivesTheCircleTangentThere) {
    const double c = 500, phi = 25, m = std::tan(rad(phi));
    const YieldLocus y = yield_locus({9000, c + 9000 * m}, locus_points(c, phi, {3000, 5000, 7000}));
    ASSERT_TRUE(std::isfinite(y.major_principal_stress)) << y.notes.front();
    // Tangent at the pre-shear point: the radius to it is perpendicular to the locus.
    const double dx = 9000 - y.mps_circle_centre, dy = c + 9000 * m;
    EXPECT_NEAR(dx + dy * m, 0, 1e-6 * dy);
}

TEST(Ft4ModuleAnalysis, ZeroCohesionGivesZeroStrengthAndInfiniteFfc) {
    // tan(20 deg) is not exact in binary: the fitted intercept is rounding noise, taken as 0.
    const YieldLocus y = yield_locus({9000, 9000 * std::tan(rad(20)) * 0.98}, locus_points(0, 20, {3000, 4000, 5000, 6000, 7000}));
    EXPECT_EQ(y.cohesion, 0.0);
    EXPECT_FALSE(y.negative_cohesion);
    EXPECT_EQ(y.unconfined_yield_strength, 0.0);
    EXPECT_TRUE(std::isinf(y.ffc) && y.ffc > 0);
    EXPECT_TRUE(std::isfinite(y.major_principal_stress));
    // cohesionless: phi_e = phi
    EXPECT_NEAR(y.effective_angle_deg, 20, 1e-9);
    EXPECT_TRUE(has_note(y.notes, "ffc is infinite"));
    ojson j;
    to_json(j, y);
    EXPECT_TRUE(j["ffc"].is_null());
    EXPECT_EQ(j["ffc_infinite"], true);
    EXPECT_EQ(j["unconfined_yield_strength_kPa"], 0.0);
    ojson summary;
    add_shear_cell_responses(summary, y);
    EXPECT_TRUE(summary["ffc"].is_null());
    EXPECT_EQ(summary["cohesion_kPa"], 0.0);
}

TEST(Ft4ModuleAnalysis, NegativeCohesionIsKeptAndFlagged) {
    const YieldLocus y = yield_locus({9000, 9000 * 0.5}, locus_points(-300, 30, {3000, 5000, 7000}));
    EXPECT_NEAR(y.cohesion, -300, 1e-8);
    EXPECT_TRUE(y.negative_cohesion);
    EXPECT_TRUE(has_note(y.notes, "negative"));
    EXPECT_EQ(y.unconfined_yield_strength, 0.0);
    EXPECT_TRUE(std::isinf(y.ffc));
    ojson j;
    to_json(j, y);
    EXPECT_EQ(j["negative_cohesion"], true);
    EXPECT_NEAR(j["cohesion_kPa"].get<double>(), -0.3, 1e-11);
}

TEST(Ft4ModuleAnalysis, PreShearPointAboveTheLocusHasNoMajorPrincipalStress) {
    const double c = 1000, m = std::tan(rad(30));
    const YieldLocus y = yield_locus({9000, 1.2 * (c + 9000 * m)}, locus_points(c, 30, {3000, 5000, 7000}));
    EXPECT_NEAR(y.cohesion, c, 1e-8);
    EXPECT_TRUE(std::isfinite(y.unconfined_yield_strength));
    EXPECT_TRUE(std::isnan(y.major_principal_stress));
    EXPECT_TRUE(std::isnan(y.ffc));
    EXPECT_TRUE(std::isnan(y.effective_angle_deg));
    EXPECT_TRUE(has_note(y.notes, "above the yield locus"));
    ojson j;
    to_json(j, y);
    EXPECT_TRUE(j["major_principal_stress_kPa"].is_null());
    EXPECT_TRUE(j["ffc"].is_null());
    EXPECT_FALSE(j.contains("ffc_infinite"));
    EXPECT_EQ(j["notes"].size(), y.notes.size());
}

TEST(Ft4ModuleAnalysis, PreShearPointNearTheOriginGivesNoOrAPartialCircle) {
    const auto pts = locus_points(1000, 30, {3000, 5000, 7000});
    // (0.1 kPa, 0.01 kPa): the tangent circle through it has its centre at sigma < 0.
    const YieldLocus y = yield_locus({100, 10}, pts);
    EXPECT_TRUE(std::isfinite(y.unconfined_yield_strength));
    EXPECT_TRUE(std::isnan(y.major_principal_stress) && std::isnan(y.ffc) && std::isnan(y.mps_circle_centre));
    EXPECT_TRUE(has_note(y.notes, "positive centre and radius"));
    // (0.2 kPa, 0.9 kPa): centre 83 Pa, radius 908 Pa: sigma_1 and ffc, but no effective angle.
    const YieldLocus z = yield_locus({200, 900}, pts);
    EXPECT_NEAR(z.mps_circle_centre, 83.0759, 1e-3);
    EXPECT_NEAR(z.major_principal_stress, 83.0759 + 907.5634, 1e-3);
    EXPECT_TRUE(std::isfinite(z.ffc));
    EXPECT_TRUE(std::isnan(z.effective_angle_deg));
    EXPECT_TRUE(has_note(z.notes, "no effective angle"));
}

TEST(Ft4ModuleAnalysis, TooFewOrDegenerateFailurePointsGiveNoLocus) {
    for (const auto& pts : {std::vector<ShearPoint>{}, std::vector<ShearPoint>{{3000, 2000}},
                            std::vector<ShearPoint>{{3000, 2000}, {3000, 2100}}}) {
        const YieldLocus y = yield_locus({9000, 5000}, pts);
        EXPECT_TRUE(std::isnan(y.slope) && std::isnan(y.cohesion) && std::isnan(y.unconfined_yield_strength) &&
                    std::isnan(y.major_principal_stress) && std::isnan(y.ffc) && std::isnan(y.r_squared));
        ASSERT_EQ(y.notes.size(), 1u);
        EXPECT_TRUE(has_note(y.notes, "no locus"));
        EXPECT_EQ(y.points.size(), pts.size());
    }
    // A falling locus: no Mohr construction.
    const YieldLocus y = yield_locus({9000, 5000}, {{3000, 3000}, {7000, 2000}});
    EXPECT_LT(y.slope, 0);
    EXPECT_TRUE(std::isnan(y.unconfined_yield_strength) && std::isnan(y.major_principal_stress));
    EXPECT_TRUE(has_note(y.notes, "no Mohr circle"));
}

TEST(Ft4ModuleAnalysis, CompressibilityOfGivenHeights) {
    const double area = kPi * 0.0125 * 0.0125, h0 = 0.020, mass = 0.0049;  // 25 mm bore, 4.9 g
    const auto r = compressibility(h0, mass, area, {{500, 0.0199}, {1000, 0.0196}, {15000, 0.0180}});
    EXPECT_DOUBLE_EQ(r.initial_height, h0);
    EXPECT_NEAR(r.initial_bulk_density, mass / (area * h0), 1e-9);
    ASSERT_EQ(r.points.size(), 3u);
    EXPECT_NEAR(r.points[0].compressibility_pct, 0.5, 1e-9);
    EXPECT_NEAR(r.points[1].compressibility_pct, 2.0, 1e-9);
    EXPECT_NEAR(r.points[2].compressibility_pct, 10.0, 1e-9);
    EXPECT_NEAR(r.points[2].bulk_density, mass / (area * 0.018), 1e-9);
    EXPECT_DOUBLE_EQ(r.points[2].normal_stress, 15000);

    const ojson j = compressibility_json(r, {true, true, false}, {1.5, 2.0, 3.0});
    EXPECT_NEAR(j["initial_height_mm"].get<double>(), 20, 1e-12);
    EXPECT_NEAR(j["steps"][2]["normal_stress_kPa"].get<double>(), 15, 1e-12);
    EXPECT_NEAR(j["steps"][2]["height_mm"].get<double>(), 18, 1e-12);
    EXPECT_EQ(j["steps"][2]["steady"], false);
    EXPECT_EQ(j["steps"][1]["hold_time_s"], 2.0);
    for (const char* key : {"normal_stress_kPa", "height_mm", "compressibility_pct", "bulk_density_kg_per_m3",
                            "hold_time_s", "steady"})
        EXPECT_TRUE(j["steps"][0].contains(key)) << key;

    ojson summary;
    add_compressibility_responses(summary, r);
    EXPECT_NEAR(summary["compressibility_pct_at_0p5kPa"].get<double>(), 0.5, 1e-9);
    EXPECT_NEAR(summary["compressibility_pct_at_1kPa"].get<double>(), 2.0, 1e-9);
    EXPECT_NEAR(summary["compressibility_pct_at_15kPa"].get<double>(), 10.0, 1e-9);
    EXPECT_NEAR(summary["bulk_density_at_15kPa_kg_per_m3"].get<double>(), mass / (area * 0.018), 1e-9);
    EXPECT_EQ(summary.size(), 4u);  // bulk density of the last step only

    const std::string csv = compressibility_csv(r, {true, true, false}, {1.5, 2.0, 3.0});
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "normal_stress_kPa,height_mm,compressibility_pct,bulk_density_kg_per_m3,hold_time_s,steady");
    EXPECT_NE(csv.find("\n15,18,10,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",3,false\n"), std::string::npos) << csv;
    const auto dir = test::temp_dir("ft4_module_analysis");
    write_compressibility_csv((dir / "compressibility.csv").string(), r, {true, true, false}, {1.5, 2.0, 3.0});
    EXPECT_EQ(test::slurp(dir / "compressibility.csv"), csv);
}

TEST(Ft4ModuleAnalysis, WallFrictionAngleOfAStraightLocus) {
    const double t20 = std::tan(rad(20));
    std::vector<ShearPoint> steps;
    for (double s : {15000.0, 12000.0, 9000.0, 6000.0, 3000.0}) steps.push_back({s, s * t20});
    const WallFrictionResult r = wall_friction(steps);
    ASSERT_EQ(r.points.size(), 5u);
    for (const auto& p : r.points) EXPECT_NEAR(p.angle_deg, 20, 1e-10);
    EXPECT_NEAR(r.locus_angle_deg, 20, 1e-10);
    EXPECT_NEAR(r.locus_slope, t20, 1e-12);
    EXPECT_NEAR(r.adhesion, 0, 1e-8);
    EXPECT_NEAR(r.r_squared, 1, 1e-12);
    EXPECT_TRUE(r.notes.empty());

    // With adhesion: tau = 200 Pa + sigma tan 20: the per-point angle falls with stress.
    std::vector<ShearPoint> sticky;
    for (double s : {3000.0, 9000.0}) sticky.push_back({s, 200 + s * t20});
    const WallFrictionResult a = wall_friction(sticky);
    EXPECT_NEAR(a.adhesion, 200, 1e-8);
    EXPECT_NEAR(a.locus_angle_deg, 20, 1e-10);
    EXPECT_NEAR(a.points[0].angle_deg, std::atan((200 + 3000 * t20) / 3000) * 180 / kPi, 1e-10);
    EXPECT_GT(a.points[0].angle_deg, a.points[1].angle_deg);

    const ojson j = wall_friction_json(r, "steel-304-1.2um");
    EXPECT_EQ(j.begin().key(), "wall_material");
    EXPECT_EQ(j["wall_material"], "steel-304-1.2um");
    EXPECT_NEAR(j["points"][4]["normal_stress_kPa"].get<double>(), 3, 1e-12);
    EXPECT_NEAR(j["points"][4]["wall_friction_angle_deg"].get<double>(), 20, 1e-10);
    EXPECT_NEAR(j["locus_angle_deg"].get<double>(), 20, 1e-10);
    EXPECT_TRUE(j.contains("adhesion_kPa") && j.contains("r_squared"));
    ojson summary;
    add_wall_friction_responses(summary, r);
    EXPECT_NEAR(summary["wall_friction_angle_deg"].get<double>(), 20, 1e-10);
    EXPECT_NEAR(summary["wall_friction_angle_deg_at_3kPa"].get<double>(), 20, 1e-10);
    EXPECT_NEAR(summary["wall_friction_angle_deg_at_15kPa"].get<double>(), 20, 1e-10);
    const std::string csv = wall_friction_csv(r);
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "point,normal_stress_kPa,shear_stress_kPa,wall_friction_angle_deg");
    EXPECT_NE(csv.find("\n5,3,"), std::string::npos) << csv;

    // One point: its angle, no locus; a point at zero stress: no angle.
    const WallFrictionResult one = wall_friction({{3000, 1000}, {0, 0}});
    EXPECT_TRUE(std::isnan(one.points[1].angle_deg));
    EXPECT_TRUE(has_note(one.notes, "no wall friction angle"));
    const WallFrictionResult single = wall_friction({{3000, 1000}});
    EXPECT_NEAR(single.points[0].angle_deg, std::atan(1.0 / 3.0) * 180 / kPi, 1e-12);
    EXPECT_TRUE(std::isnan(single.locus_angle_deg));
    EXPECT_TRUE(has_note(single.notes, "no locus"));
    ojson s1;
    add_wall_friction_responses(s1, single);
    EXPECT_TRUE(s1["wall_friction_angle_deg"].is_null());
}

TEST(Ft4ModuleAnalysis, TorqueFormulaIsTheIntegralOfUniformStress) {
    // T = integral over the disc of tau r dA = integral_0^R tau r 2 pi r dr (midpoint rule).
    for (double radius : {0.012, 0.024}) {
        const double tau = 1234.5;
        const int n = 100000;
        double torque = 0;
        for (int i = 0; i < n; ++i) {
            const double r = (i + 0.5) * radius / n;
            torque += tau * r * 2 * kPi * r * (radius / n);
        }
        EXPECT_NEAR(shear_stress_of_torque(torque, radius), tau, 1e-6 * tau);
    }
    // ft4-modules.md: 1 mN m on the 48 mm head is 34.5 Pa, on the 24 mm head 276 Pa.
    EXPECT_NEAR(shear_stress_of_torque(1e-3, 0.024), 34.5, 0.05);
    EXPECT_NEAR(shear_stress_of_torque(1e-3, 0.012), 276.3, 0.1);
}

TEST(Ft4ModuleAnalysis, ShearCellJsonAndCsvCarryEveryPoint) {
    const double c = 800, m = std::tan(rad(30));
    const auto pts = locus_points(c, 30, {3000, 5000, 7000});
    const YieldLocus y = yield_locus({9000, 0.95 * (c + 9000 * m)}, pts);
    const std::vector<double> pre = {5700, 5750, 5650};
    const ojson j = shear_cell_json(y, pre);
    for (const char* key : {"pre_shear_normal_stress_kPa", "pre_shear_shear_stress_kPa", "points", "slope",
                            "cohesion_kPa", "unconfined_yield_strength_kPa", "major_principal_stress_kPa", "ffc",
                            "angle_internal_friction_deg", "effective_angle_deg", "r_squared", "notes"})
        EXPECT_TRUE(j.contains(key)) << key;
    ASSERT_EQ(j["points"].size(), 3u);
    EXPECT_NEAR(j["points"][1]["normal_stress_kPa"].get<double>(), 5, 1e-12);
    EXPECT_NEAR(j["points"][1]["pre_shear_shear_stress_kPa"].get<double>(), 5.75, 1e-12);
    EXPECT_NEAR(j["cohesion_kPa"].get<double>(), 0.8, 1e-10);
    EXPECT_NEAR(j["pre_shear_normal_stress_kPa"].get<double>(), 9, 1e-12);
    ojson summary;
    add_shear_cell_responses(summary, y);
    for (const char* key : {"cohesion_kPa", "ffc", "unconfined_yield_strength_kPa", "major_principal_stress_kPa",
                            "angle_internal_friction_deg"})
        EXPECT_TRUE(summary[key].is_number()) << key;
    EXPECT_NEAR(summary["ffc"].get<double>(), y.ffc, 1e-12);
    const std::string csv = shear_cell_csv(y, pre);
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "point,normal_stress_kPa,shear_stress_kPa,pre_shear_shear_stress_kPa");
    EXPECT_NE(csv.find("\n2,5,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",5.75\n"), std::string::npos) << csv;
}

TEST(Ft4ModuleAnalysis, TraceCsvAndStressKeys) {
    EXPECT_EQ(stress_key(15000), "15kPa");
    EXPECT_EQ(stress_key(500), "0p5kPa");
    EXPECT_EQ(stress_key(1250), "1p25kPa");
    EXPECT_EQ(stress_key(9000), "9kPa");
    EXPECT_EQ(module_trace_csv_header(),
              "time_s,phase,step,normal_stress_Pa,shear_stress_Pa,head_height_mm,head_angle_deg\n");
    EXPECT_EQ(module_trace_csv_row({0.25, "pre-shear", 2, 9000, 5100.5, 0.0181, kPi / 6}),
              "0.25,pre-shear,2,9000,5100.5,18.1,30\n");
    const auto dir = test::temp_dir("ft4_module_analysis_trace");
    write_module_trace_csv((dir / "shear_trace.csv").string(), {{0, "shear", 1, 3000, 2000, 0.018, 0}});
    EXPECT_EQ(test::slurp(dir / "shear_trace.csv"),
              module_trace_csv_header() + "0,shear,1,3000,2000,18,0\n");
}

TEST(Ft4ModuleAnalysis, BadArgumentsThrow) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(compressibility(0, 1e-3, 1e-4, {}), std::invalid_argument);
    EXPECT_THROW(compressibility(0.02, -1, 1e-4, {}), std::invalid_argument);
    EXPECT_THROW(compressibility(0.02, 1e-3, nan, {}), std::invalid_argument);
    EXPECT_THROW(compressibility(0.02, 1e-3, 1e-4, {{1000, 0}}), std::invalid_argument);
    EXPECT_THROW(compressibility(0.02, 1e-3, 1e-4, {{nan, 0.01}}), std::invalid_argument);
    try {
        compressibility(0.02, 1e-3, 1e-4, {{1000, 0.019}, {2000, -0.001}});
        ADD_FAILURE() << "no throw";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("step 2 bed height"), std::string::npos) << e.what();
    }
    EXPECT_THROW(shear_stress_of_torque(1e-3, 0), std::invalid_argument);
    EXPECT_THROW(shear_stress_of_torque(1e-3, -0.024), std::invalid_argument);
    EXPECT_THROW(yield_locus({nan, 1}, {{1, 1}, {2, 2}}), std::invalid_argument);
    EXPECT_THROW(yield_locus({9000, 1}, {{1, 1}, {2, nan}}), std::invalid_argument);
    EXPECT_THROW(wall_friction({{1, std::numeric_limits<double>::infinity()}}), std::invalid_argument);
    const auto r = compressibility(0.02, 1e-3, 1e-4, {{1000, 0.019}});
    EXPECT_THROW(compressibility_json(r, {}, {1.0}), std::invalid_argument);
    EXPECT_THROW(compressibility_csv(r, {true}, {}), std::invalid_argument);
    const YieldLocus y = yield_locus({9000, 4000}, {{3000, 2000}, {6000, 3500}});
    EXPECT_THROW(shear_cell_json(y, {1.0}), std::invalid_argument);
}

namespace {

// a and b equal, numbers to 1e-12 relative (the last digit of a libm function may differ).
void expect_json_near(const nlohmann::json& a, const nlohmann::json& b, const std::string& where) {
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>(), y = b.get<double>();
        EXPECT_NEAR(x, y, 1e-12 * std::max(std::abs(x), std::abs(y))) << where;
    } else if (a.is_object() && b.is_object()) {
        EXPECT_EQ(a.size(), b.size()) << where;
        for (auto it = a.begin(); it != a.end(); ++it) {
            if (!b.contains(it.key())) {
                ADD_FAILURE() << where << "." << it.key() << " missing";
                continue;
            }
            expect_json_near(it.value(), b[it.key()], where + "." + it.key());
        }
    } else if (a.is_array() && b.is_array()) {
        ASSERT_EQ(a.size(), b.size()) << where;
        for (std::size_t i = 0; i < a.size(); ++i) expect_json_near(a[i], b[i], where + "[" + std::to_string(i) + "]");
    } else {
        EXPECT_EQ(a, b) << where;
    }
}

}  // namespace

// tests/python/data/ft4_modules_run/ (read by the Python test ReadersTest) is the directory
// support/ft4_module_run.h writes: after a change of the writers, copy the directory this test
// names over it.
TEST(Ft4ModuleAnalysis, PythonTestRunDirectoryIsWhatTheWritersWrite) {
    const auto dir = test::temp_dir("ft4_module_analysis_fixture") / "ft4_modules_run";
    test::write_module_run(dir);
    const std::filesystem::path fixture = std::filesystem::path(RHEO_SOURCE_DIR) / "tests/python/data/ft4_modules_run";
    const std::string hint = "regenerate: cp " + (dir / "*").string() + " " + fixture.string() + "/";
    for (const char* f : {"manifest.json", "summary.json"}) {
        ASSERT_TRUE(std::filesystem::exists(fixture / f)) << (fixture / f) << " missing (" << hint << ")";
        expect_json_near(nlohmann::json::parse(test::slurp(dir / f)), nlohmann::json::parse(test::slurp(fixture / f)),
                         std::string(f) + " (" + hint + ")");
    }
    for (const char* f : {"compressibility.csv", "shear_cell.csv", "shear_trace.csv", "wall_friction.csv",
                          "wall_friction_trace.csv"})
        EXPECT_EQ(test::slurp(dir / f), test::slurp(fixture / f)) << f << " (" << hint << ")";
}

// A study of two complete cases whose summaries are the synthetic module run (one with a
// cohesionless locus: ffc null) has the modules' headline keys as responses.
TEST(Ft4ModuleAnalysis, StudyResponsesIncludeTheModuleIndices) {
    const auto dir = test::temp_dir("ft4_module_analysis_study");
    study::Study st;
    st.name = "modules";
    test::ModuleRunInput cohesionless;
    cohesionless.cohesion = 0;
    cohesionless.scatter = {1, 1, 1, 1, 1};
    std::vector<test::ModuleRun> runs;
    for (int i = 0; i < 2; ++i) {
        study::Case c;
        c.index = c.point = i;
        c.id = fmt::format("p{:04d}_r00", i);
        st.cases.push_back(c);
        runs.push_back(test::write_module_run(study::case_dir(dir.string(), c), i ? cohesionless : test::ModuleRunInput{}));
        study::CaseStatus cs;
        cs.status = "complete";
        cs.exit_code = 0;
        study::write_case_status(dir.string(), c, cs);
    }
    const study::Results r = study::gather_results(st, dir.string());
    const std::vector<std::string> want = {"compressibility_pct_at_15kPa", "bulk_density_at_15kPa_kg_per_m3",
                                           "cohesion_kPa", "ffc", "unconfined_yield_strength_kPa",
                                           "major_principal_stress_kPa", "angle_internal_friction_deg",
                                           "wall_friction_angle_deg"};
    for (const auto& name : want)
        EXPECT_NE(std::find(r.response_names.begin(), r.response_names.end(), name), r.response_names.end()) << name;
    ASSERT_EQ(r.rows.size(), 2u);
    auto value = [&](int row, const std::string& name) {
        const auto at = std::find(r.response_names.begin(), r.response_names.end(), name) - r.response_names.begin();
        return r.rows[static_cast<std::size_t>(row)].responses[static_cast<std::size_t>(at)];
    };
    EXPECT_NEAR(value(0, "ffc"), runs[0].locus.ffc, 1e-12 * runs[0].locus.ffc);
    EXPECT_NEAR(value(0, "cohesion_kPa"), runs[0].locus.cohesion * 1e-3, 1e-12);
    EXPECT_NEAR(value(0, "compressibility_pct_at_15kPa"), 8.1, 1e-9);
    EXPECT_NEAR(value(0, "wall_friction_angle_deg"), 18, 1e-9);
    EXPECT_TRUE(std::isnan(value(1, "ffc")));  // infinite: null in summary.json, an empty cell
    EXPECT_EQ(value(1, "cohesion_kPa"), 0.0);
}
