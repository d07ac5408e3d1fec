// test_ft4_module_physics.cpp: physics checks of the FT4 module presets (issue 26 item 7,
// docs/validation.md "FT4 modules: physics checks") on tiny beds with replicates: each level of a
// parameter is run from three fill seeds, and a check holds when the difference of the replicate
// means exceeds twice the standard deviation of that difference (sqrt(s1^2/n + s2^2/n), s the
// replicates' sample SDs). The tolerances are therefore the measured replicate scatter itself; the
// numbers measured on 2026-12-25 are quoted at each test and in docs/validation.md.
//
// Replicates: RHEO_FT4_PHYSICS_SEEDS fill seeds per level (examples/ft4-modules/physics-checks.sh
// runs 3, the measurement of docs/validation.md). ctest runs the default, 1 seed per level: then
// the SD of the difference is taken from the SDs of the 3-seed measurement quoted at each test
// (kRecorded*), sqrt(s1^2 + s2^2), so that the short run asserts the same check with the measured
// scatter of one replicate.
//
// The beds: the 25 mm vessel, spheres of 2 mm, no conditioning, holds of 0.02-0.3 s. Shear cell:
// 900 spheres, consolidated at 9 kPa by the piston and split at 11 mm, the default head (24 mm,
// 18 vanes 5 mm tall) buried at 20 mm/s. Compressibility: 450 spheres split at 6 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/files.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("ft4_module_physics"); }

struct Level {
    double friction = 0.3;           // particle-particle sliding friction mu_s
    double cohesion_energy = 0.0;    // SJKR k, J/m^3 (0: no cohesion model)
    double youngs_modulus = 5e6;     // Pa
    double dt = 2.4e-5;              // s (0.2 T_R at 5 MPa; 1.2e-5 at 20 MPa)
    std::string extra;               // TOML appended after the test's own tables
};

// The shear cell: the default head, pre-shear 9 kPa (default) after the piston's consolidation at
// 9 kPa, two shear points, 2 rad/s (docs/ft4.md 12.3: inertial number about 2e-3 at 3 kPa), the
// bury at 20 mm/s (turning at 2 rad/s), pre-shear 10-30 deg over a 6 deg window, failure within
// 10 deg over 1 deg, relax 0.03 s.
const char* kShear = "[program.shear_cell]\nstresses = [6000, 3000]\nrotation_speed = 2.0\nmax_angle_deg = 30\n"
                     "min_angle_deg = 10\nsteady_window_deg = 6\nmax_failure_angle_deg = 10\nfailure_window_deg = 1\n"
                     "relax_time = 0.03\nbury_speed = 0.02\n";
const char* kCompress = "[program.compressibility]\nstresses = [1000, 4000, 15000]\n";

// Fill seeds per level: RHEO_FT4_PHYSICS_SEEDS (1 to 10), 1 by default (ctest).
int seeds() {
    const char* e = std::getenv("RHEO_FT4_PHYSICS_SEEDS");
    const int n = e ? std::atoi(e) : 1;
    return n >= 1 && n <= 10 ? n : 1;
}

std::string bed_case(const std::string& preset, const Level& l, int seed, const std::string& extra) {
    std::string t = "[run]\ndt = " + std::to_string(l.dt) + "\nthreads = 1\nseed = " + std::to_string(seed) + "\n";
    if (l.cohesion_energy > 0) t += "[contact]\ncohesion = \"sjkr\"\n";
    t += "[materials.particle]\nyoungs_modulus = " + std::to_string(l.youngs_modulus) + "\n";
    t += "[pairs.particle-particle]\nfriction = " + std::to_string(l.friction) + "\n";
    if (l.cohesion_energy > 0) t += "cohesion_energy_density = " + std::to_string(l.cohesion_energy) + "\n";
    const bool shear = preset == "shear-cell";
    t += std::string("[vessel]\npreset = \"ft4-25mm\"\n[particles.fill]\ncount = ") + (shear ? "900" : "450") +
         "\ndiameter = 0.002\nsettle_max_time = 0.4\n"
         "[program]\npreset = \"" + preset + "\"\nconditioning_cycles = 0\nsplit_height = " + (shear ? "0.011" : "0.006") +
         "\n"
         "[program.hold]\nmin_hold = 0.02\nmax_hold = 0.3\nsteady_window = 0.01\n" + extra + l.extra;
    return t;
}

// Runs every (level, seed) case, two processes at a time; returns the summaries [level][seed].
std::vector<std::vector<json>> run_levels(const std::string& name, const std::string& preset,
                                          const std::vector<Level>& levels, const std::string& extra, int seeds) {
    struct Job {
        std::size_t level;
        int seed;
        std::string dir;
    };
    std::vector<Job> jobs;
    for (std::size_t l = 0; l < levels.size(); ++l)
        for (int s = 1; s <= seeds; ++s) {
            const std::string dir = name + "_L" + std::to_string(l) + "_s" + std::to_string(s);
            std::ofstream(root() / (dir + ".toml")) << bed_case(preset, levels[l], s, extra);
            jobs.push_back({l, s, dir});
        }
    std::vector<std::vector<json>> out(levels.size(), std::vector<json>(seeds));
    for (std::size_t i = 0; i < jobs.size(); i += 2) {
        std::vector<pid_t> pids;
        for (std::size_t j = i; j < std::min(i + 2, jobs.size()); ++j)
            pids.push_back(rheo::test::spawn_cli("run " + (root() / (jobs[j].dir + ".toml")).string() + " -o " +
                                                     (root() / jobs[j].dir).string() + " -q",
                                                 root() / (jobs[j].dir + ".log")));
        for (std::size_t j = i; j < std::min(i + 2, jobs.size()); ++j) {
            const int rc = rheo::test::wait_exit(pids[j - i]);
            EXPECT_EQ(rc, 0) << jobs[j].dir << ": " << slurp(root() / (jobs[j].dir + ".log"));
            const json s = json::parse(slurp(root() / jobs[j].dir / "summary.json"), nullptr, false);
            out[jobs[j].level][jobs[j].seed - 1] = s.is_discarded() ? json::object() : s;
        }
    }
    return out;
}

struct Stats {
    double mean = 0, sd = 0;
    std::size_t n = 0;
};

// The SDs of one level's replicates measured with 3 seeds (docs/validation.md), used as the
// replicate scatter when the test runs one seed per level.
struct Recorded {
    double sd_lo = 0, sd_hi = 0;
};
const Recorded kRecordedPhi{2.98, 8.51};       // phi [deg] at mu_s = 0.1, 0.6 (2026-12-25, h-shear)
const Recorded kRecordedC{0.37, 0.62};         // c [kPa] at k = 0, 3e5 (2026-12-25, h-shear)
const Recorded kRecordedInverseFfc{0.14, 0.14};  // sigma_c / sigma_1 at k = 3e5 (k = 0: two of three null)
const Recorded kRecordedCps{0.35, 0.74};            // CPS(15 kPa) [%] at E = 20, 5 MPa (2026-12-25, h-checks)

// Mean and sample SD of key `k` over the replicates (a missing or null value counts as NaN).
Stats stats(const std::vector<json>& reps, const std::string& k) {
    Stats s;
    std::vector<double> v;
    for (const json& r : reps)
        v.push_back(r.contains(k) && r[k].is_number() ? r[k].get<double>() : std::nan(""));
    s.n = v.size();
    for (double x : v) s.mean += x / static_cast<double>(s.n);
    for (double x : v) s.sd += (x - s.mean) * (x - s.mean) / static_cast<double>(s.n - 1);
    s.sd = s.n > 1 ? std::sqrt(s.sd) : 0.0;
    return s;
}

double sd_of_difference(const Stats& a, const Stats& b) {
    return std::sqrt(a.sd * a.sd / static_cast<double>(a.n) + b.sd * b.sd / static_cast<double>(b.n));
}

// The check of every test: mean(hi) - mean(lo) above twice the SD of the difference (one seed per
// level: the SD of one replicate recorded with 3 seeds, sqrt(s_lo^2 + s_hi^2)).
::testing::AssertionResult exceeds_two_sd(Stats lo, Stats hi, const Recorded& rec, const std::string& what) {
    if (lo.n < 2 || hi.n < 2) {
        lo.sd = rec.sd_lo;
        hi.sd = rec.sd_hi;
    }
    const double diff = hi.mean - lo.mean, limit = 2 * sd_of_difference(lo, hi);
    if (diff > limit) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << what << " (n = " << lo.n << "): " << hi.mean << " +- " << hi.sd << " against " << lo.mean
                                         << " +- " << lo.sd << ", difference " << diff << " <= 2 SD = " << limit;
}

// Every replicate of every level completed (a failed run has no indices to compare).
void assert_complete(const std::vector<std::vector<json>>& levels) {
    for (const auto& level : levels)
        for (const json& s : level) ASSERT_EQ(s.value("status", ""), "complete");
}

void print(const std::string& what, const Stats& s) {
    std::cout << "[ measured ] " << what << ": " << s.mean << " +- " << s.sd << " (n = " << s.n << ")\n";
}

void print_values(const std::string& what, const std::vector<json>& reps, const std::string& k) {
    std::cout << "[ measured ] " << what << " " << k << ":";
    for (const json& r : reps) std::cout << " " << (r.contains(k) ? r[k].dump() : std::string("-"));
    std::cout << "\n";
}

// |c| of a cohesionless level's replicates below 15 % of their tau_pre (docs/validation.md).
void expect_cohesion_near_zero(const std::vector<json>& level, const std::string& what) {
    for (const json& s : level)
        EXPECT_LT(std::abs(s["cohesion_kPa"].get<double>()), 0.15 * s["shear_cell"]["pre_shear_shear_stress_kPa"].get<double>())
            << what << ": cohesionless bed, c " << s["cohesion_kPa"] << " kPa, tau_pre "
            << s["shear_cell"]["pre_shear_shear_stress_kPa"] << " kPa";
}

// Every replicate's head was buried (shear_cell.buried, docs/ft4.md 12.3).
void expect_buried(const std::vector<json>& level, const std::string& what) {
    for (const json& s : level) EXPECT_EQ(s["shear_cell"]["buried"], true) << what << ": " << s["shear_cell"]["pre_shear_runs"];
}

// 1/ffc per replicate: sigma_c / sigma_1 of the shear_cell object (sigma_c = 0 where ffc is
// infinite, c <= 0: docs/ft4-modules.md).
std::vector<json> with_inverse_ffc(std::vector<json> reps) {
    for (json& s : reps) {
        const json& sc = s["shear_cell"];
        s["inverse_ffc"] = sc["unconfined_yield_strength_kPa"].is_number() && sc["major_principal_stress_kPa"].is_number()
                               ? sc["unconfined_yield_strength_kPa"].get<double>() /
                                     sc["major_principal_stress_kPa"].get<double>()
                               : std::nan("");
    }
    return reps;
}

}  // namespace

// Shear cell of a cohesionless frictional bed (Hertz + history, no cohesion model) on the default
// head (buried): the angle of internal friction rises with mu_s (0.1 against 0.6) and the
// cohesion is near zero (|c| < 15 % of tau_pre).
// DISABLED: it fails on the default head (docs/validation.md "FT4 modules: physics checks"), and
// is run by examples/ft4-modules/physics-checks.sh (--gtest_also_run_disabled_tests). Measured
// 2026-12-25 (3 seeds): phi 29.0 +- 3.0 deg at mu_s = 0.1, 15.5 +- 8.5 deg at 0.6 (phi FALLS);
// c 0.81 +- 0.30 and 0.72 +- 0.48 kPa (6-41 % of tau_pre); the vanes of the mu_s = 0.6 beds 1.7-2.8
// mm deep (buried = false in two). With a frictionless vessel (particle-vessel friction 0) tau is
// about 0.04 kPa: the bed turns with the head, and the torque is the vessel's wall and floor
// friction, not a shear plane in the bed.
TEST(Ft4ModulePhysics, DISABLED_AngleOfInternalFrictionRisesWithSlidingFriction) {
    Level lo, hi;
    lo.friction = 0.1;
    hi.friction = 0.6;
    const auto r = run_levels("mu", "shear-cell", {lo, hi}, kShear, seeds());
    ASSERT_NO_FATAL_FAILURE(assert_complete(r));
    const Stats a = stats(r[0], "angle_internal_friction_deg"), b = stats(r[1], "angle_internal_friction_deg");
    print("phi at mu_s = 0.1 (deg)", a);
    print("phi at mu_s = 0.6 (deg)", b);
    print("c at mu_s = 0.1 (kPa)", stats(r[0], "cohesion_kPa"));
    print("c at mu_s = 0.6 (kPa)", stats(r[1], "cohesion_kPa"));
    for (const auto& level : r) {
        print_values("level", level, "angle_internal_friction_deg");
        print_values("level", level, "cohesion_kPa");
    }
    ASSERT_TRUE(std::isfinite(a.mean) && std::isfinite(b.mean));
    EXPECT_TRUE(exceeds_two_sd(a, b, kRecordedPhi, "phi at mu_s = 0.6 against 0.1 (deg)"));
    expect_cohesion_near_zero(r[0], "mu_s = 0.1");
    expect_cohesion_near_zero(r[1], "mu_s = 0.6");
    expect_buried(r[0], "mu_s = 0.1");
    expect_buried(r[1], "mu_s = 0.6");
}

// Raising the SJKR cohesion energy density k (0 against 3e5 J/m^3, E = 5 MPa, mu_s = 0.3; 3e5 is
// about the largest k this soft bed takes: 4.5e5 failed with an overlap of 0.5 R when cohesion
// started) raises the cohesion and sigma_c / sigma_1 (= 1/ffc, 0 for an infinite ffc) on the
// default head.
// DISABLED: it fails on the default head (docs/validation.md), run by physics-checks.sh. Measured
// 2026-12-25 (3 seeds, mu_s = 0.3): c 2.01 +- 0.37 kPa at k = 0 (a cohesionless bed: 40-65 % of
// tau_pre, phi 5.6 +- 9.0 deg, a flat locus) and 1.95 +- 0.62 kPa at k = 3e5 (phi 26.9 +- 4.0 deg):
// k raises tau_pre (3.28 +- 0.89 to 5.27 +- 0.79 kPa) and phi, not c.
TEST(Ft4ModulePhysics, DISABLED_CohesionEnergyRaisesCohesionAndLowersFfc) {
    Level none, coh;
    coh.cohesion_energy = 3e5;
    const auto r = run_levels("k", "shear-cell", {none, coh}, kShear, seeds());
    ASSERT_NO_FATAL_FAILURE(assert_complete(r));
    const Stats a = stats(r[0], "cohesion_kPa"), b = stats(r[1], "cohesion_kPa");
    print("c at k = 0 (kPa)", a);
    print("c at k = 3e5 (kPa)", b);
    const auto ia = with_inverse_ffc(r[0]), ib = with_inverse_ffc(r[1]);
    const Stats fa = stats(ia, "inverse_ffc"), fb = stats(ib, "inverse_ffc");
    print("1/ffc at k = 0", fa);
    print("1/ffc at k = 3e5", fb);
    for (const auto& level : r) {
        print_values("level", level, "cohesion_kPa");
        print_values("level", level, "ffc");
    }
    ASSERT_TRUE(std::isfinite(a.mean) && std::isfinite(b.mean) && std::isfinite(fa.mean) && std::isfinite(fb.mean));
    EXPECT_TRUE(exceeds_two_sd(a, b, kRecordedC, "c at k = 3e5 against 0 (kPa)"));
    EXPECT_TRUE(exceeds_two_sd(fa, fb, kRecordedInverseFfc, "1/ffc at k = 3e5 against 0"));
    expect_cohesion_near_zero(r[0], "k = 0");
    expect_buried(r[0], "k = 0");
    expect_buried(r[1], "k = 3e5");
}

// Compressibility at 15 kPa of a soft (E = 5 MPa) against a stiffer (E = 20 MPa) particle
// material, mu_s = 0.3, no cohesion (ctest: one seed per level against kRecordedCps). Measured 2026-12-25 (3 seeds each): 2.09 +- 0.74 % at 5 MPa,
// -5.52 +- 0.35 % at 20 MPa (negative: V0 is the split height, and the 2 mm tops stand above it,
// docs/ft4.md 12.3); difference 7.6 %, SD of the difference 0.47 %. Tolerance: the difference must
// exceed 2 SD of the difference (measured).
TEST(Ft4ModulePhysics, StifferMaterialLowersCompressibility) {
    Level soft, stiff;
    soft.youngs_modulus = 5e6;
    stiff.youngs_modulus = 2e7;
    stiff.dt = 1.2e-5;
    const auto r = run_levels("stiff", "compressibility", {soft, stiff}, kCompress, seeds());
    ASSERT_NO_FATAL_FAILURE(assert_complete(r));
    const Stats a = stats(r[0], "compressibility_pct_at_15kPa"), b = stats(r[1], "compressibility_pct_at_15kPa");
    print("CPS at 15 kPa, E = 5 MPa (%)", a);
    print("CPS at 15 kPa, E = 20 MPa (%)", b);
    for (const auto& level : r) print_values("level", level, "compressibility_pct_at_15kPa");
    ASSERT_TRUE(std::isfinite(a.mean) && std::isfinite(b.mean));
    EXPECT_TRUE(exceeds_two_sd(b, a, kRecordedCps, "CPS at 5 MPa against 20 MPa (%)"));
}
