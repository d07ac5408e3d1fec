// test_contact_toy_run.cpp: the test tree's toy rolling model (tests/support/toy_rolling.h,
// M_r = c (w_i - w_j), c = toy_rolling_viscosity) runs whole simulations: selected by a case
// (rolling = "toy", tangential = "none"), compiled, and stepped by the force stages through the
// batches registered for it (dynamics/register_contact_law.h), for particle pairs, analytic walls
// and mesh walls, stepped directly and through `run` (run_case: the run loop and its files).
// Nothing under src/ names the toy.
//
// Set-up (tests/support/ball_plate.h): spheres of R = 5 mm, m = 1.309e-3 kg, I = (2/5) m R^2 =
// 1.309e-8 kg m^2, on the plane z = 0 under gravity, each at its Hertz equilibrium overlap so that
// no contact opens; the spins are about z, the contact normals' direction, so with tangential
// "none" nothing but the toy's torque acts on them.
//
// Closed forms: a sphere spinning on a wall with c: I dw/dt = -c w, so w = w0 exp(-k t) with
// k = c / I; two equal spheres in contact: I dw_i/dt = -c (w_i - w_j) = -I dw_j/dt, so the relative
// spin decays as exp(-k t) with k = 2 c / I and the sum w_i + w_j is conserved.
// Tolerance: velocity Verlet kicks w by dt/2 with the torque of the previous half-kicked spin,
// then by dt/2 with that of the new one (the initial torque is that of w0), so
// w_n = w0 (1 - k dt/2)^2 (1 - k dt)^(n-1) exactly, instead of w0 exp(-k n dt): a relative
// difference of about n (k dt)^2 / 2 = 1e-3 for k dt = 1e-3, n = 2000 (t = 0.04 s,
// w / w0 = 0.135). The tests allow 2e-3 against the closed form, and 1e-9 against the discrete one.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/stl.h"
#include "mesh/triangle_mesh.h"
#include "run/run_case.h"
#include "support/ball_plate.h"
#include "support/files.h"
#include "support/toy_rolling.h"

namespace rheo {
namespace {

using namespace rheo::test::ball_plate;
using rheo::test::toy::kToy;

constexpr int kSteps = 2000;
constexpr double kW0 = 20.0;  // rad/s

double inertia() { return 0.4 * sphere_mass(kRadius) * kRadius * kRadius; }

// Hertz overlap that carries the load f on a sphere of effective radius r_eff.
double hertz_overlap(double f, double r_eff) {
    return std::pow(f / ((4.0 / 3.0) * kYStar * std::sqrt(r_eff)), 2.0 / 3.0);
}

// The toy case: c_pair between the balls, c_wall between a ball and the plate.
Case toy_case(double c_pair, double c_wall) {
    Case c;
    c.tangential = "none";
    c.cohesion = "none";
    c.rolling = "toy";
    c.pair_keys["ball-ball"]["toy_rolling_viscosity"] = c_pair;
    c.pair_keys["ball-plate"]["toy_rolling_viscosity"] = c_wall;
    return c;
}

// Sphere 0 on the plane spinning at kW0 about z, sphere 1 at rest on top of it.
Case stacked(double c_pair) {
    Case c = toy_case(c_pair, 0.0);
    const double m = sphere_mass(kRadius);
    const double z0 = kRadius - hertz_overlap(2.0 * m * kG, kRadius);
    const double z1 = z0 + 2.0 * kRadius - hertz_overlap(m * kG, 0.5 * kRadius);
    c.spheres.push_back(Sphere{{0.0, 0.0, z0}, {}, {0.0, 0.0, kW0}, kRadius});
    c.spheres.push_back(Sphere{{0.0, 0.0, z1}, {}, {}, kRadius});
    return c;
}

// Steps the case kSteps times; the spins about z after each, and the contacts stay closed.
struct Spins {
    std::vector<double> w0, w1;
};
Spins run(const std::string& toml) {
    Simulation sim = make_sim(toml);
    EXPECT_EQ(sim.model().models.rolling, kToy);
    Spins out;
    for (int k = 0; k < kSteps; ++k) {
        step_once(sim);
        const State& s = sim.state;
        EXPECT_FALSE(s.diag.failed) << s.diag.failure;
        out.w0.push_back(s.wz[0]);
        if (s.n > 1) out.w1.push_back(s.wz[1]);
    }
    return out;
}

void expect_decay(const std::vector<double>& w, double w0, double k, const char* what) {
    const double t = kSteps * kDt;
    const double exact = w0 * std::exp(-k * t);
    const double discrete = w0 * std::pow(1.0 - 0.5 * k * kDt, 2) * std::pow(1.0 - k * kDt, kSteps - 1);
    report(std::string("toy rolling: ") + what + " after 0.04 s [rad/s]", exact, w.back(), "0.2 %");
    EXPECT_LT(rel(w.back(), exact), 2e-3) << what;
    EXPECT_LT(rel(w.back(), discrete), 1e-9) << what;
    EXPECT_LT(rel(w[kSteps / 2 - 1], w0 * std::exp(-0.5 * k * t)), 1e-3) << what << " at half time";
}

// Two spheres in contact: the relative spin decays as exp(-2 c t / I), the sum stays; with c = 0
// nothing changes (so the decay is the toy kernel's, reached through the registered batches).
TEST(ContactTableToyRun, RelativeSpinOfTwoSpheresDecaysAsTheClosedForm) {
    const double k = 50.0;  // 1/s: k dt = 1e-3
    const double c = 0.5 * k * inertia();
    const Spins spins = run(stacked(c).toml());
    std::vector<double> rel_spin;
    for (int i = 0; i < kSteps; ++i) rel_spin.push_back(spins.w0[i] - spins.w1[i]);
    expect_decay(rel_spin, kW0, k, "relative spin of two spheres");
    EXPECT_NEAR(spins.w0.back() + spins.w1.back(), kW0, 1e-12 * kW0) << "the sum of the spins is conserved";
    EXPECT_GT(spins.w1.back(), 0.4 * kW0);  // the upper sphere was spun up

    const Spins none = run(stacked(0.0).toml());
    EXPECT_EQ(none.w0.back(), kW0);
    EXPECT_EQ(none.w1.back(), 0.0);
}

// A sphere spinning on the analytic plane: w = w0 exp(-c t / I); with c = 0 it keeps its spin.
TEST(ContactTableToyRun, SpinOnAWallDecaysAsTheClosedForm) {
    const double k = 50.0;
    auto one = [](double c_wall) {
        Case c = toy_case(0.0, c_wall);
        const double z = kRadius - hertz_overlap(sphere_mass(kRadius) * kG, kRadius);
        c.spheres.push_back(Sphere{{0.0, 0.0, z}, {}, {0.0, 0.0, kW0}, kRadius});
        return c.toml();
    };
    expect_decay(run(one(k * inertia())).w0, kW0, k, "spin on a plane wall");
    EXPECT_EQ(run(one(0.0)).w0.back(), kW0);
}

// The same on a mesh floor (two triangles at z = 0, the mesh batch): w = w0 exp(-c t / I).
TEST(ContactTableToyRun, SpinOnAMeshDecaysAsTheClosedForm) {
    const auto d = rheo::test::temp_dir("toy_run_mesh");
    TriangleMesh floor;
    const double L = 0.02;
    floor.vertices = {{-L, -L, 0.0}, {L, -L, 0.0}, {L, L, 0.0}, {-L, L, 0.0}};
    floor.triangles = {{0, 1, 2}, {0, 2, 3}};
    const std::string stl = (d / "floor.stl").string();
    write_stl(stl, floor, false, 1.0, "floor");
    const double k = 50.0;
    auto one = [&](double c_wall) {
        Case c = toy_case(0.0, c_wall);
        c.plane = false;
        const double z = kRadius - hertz_overlap(sphere_mass(kRadius) * kG, kRadius);
        c.spheres.push_back(Sphere{{1e-3, 2e-3, z}, {}, {0.0, 0.0, kW0}, kRadius});
        return c.toml() + "[[meshes]]\nname = \"floor\"\nstl = \"" + stl + "\"\nmaterial = \"plate\"\n";
    };
    const Spins spun = run(one(k * inertia()));
    expect_decay(spun.w0, kW0, k, "spin on a mesh floor");
    EXPECT_EQ(run(one(0.0)).w0.back(), kW0);
}

// The last row of a series.csv: time_s and rotational_energy_J.
std::pair<double, double> last_rotational_energy(const std::filesystem::path& series) {
    std::ifstream in(series);
    std::string header, line, last;
    std::getline(in, header);
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    auto column = [&](const std::string& row, const std::string& name) {
        std::stringstream h(header), r(row);
        std::string key, value;
        while (std::getline(h, key, ',') && std::getline(r, value, ','))
            if (key == name) return std::stod(value);
        ADD_FAILURE() << "no column " << name << " in " << header;
        return 0.0;
    };
    return {column(last, "time_s"), column(last, "rotational_energy_J")};
}

// The spin on a plane through `run` (run_case, as the CLI's `rheodem run`, in this process where
// the toy is registered): the run completes and series.csv's rotational energy
// (1/2) I w^2 decays as exp(-2 c t / I) (2 x the spin's tolerance), or stays with c = 0.
TEST(ContactTableToyRun, ARunOfTheToyCaseWritesTheDecay) {
    const auto d = rheo::test::temp_dir("toy_run_case");
    const double k = 50.0;
    auto run_dir = [&](const std::string& name, double c_wall) {
        Case c = toy_case(0.0, c_wall);
        const double z = kRadius - hertz_overlap(sphere_mass(kRadius) * kG, kRadius);
        c.spheres.push_back(Sphere{{0.0, 0.0, z}, {}, {0.0, 0.0, kW0}, kRadius});
        std::filesystem::create_directories(d);
        std::ofstream(d / (name + ".toml")) << c.toml();
        RunOptions o;
        o.case_path = (d / (name + ".toml")).string();
        o.out_dir = (d / name).string();
        o.overrides = {"run.steps=" + std::to_string(kSteps), "output.series_interval=0.004"};
        o.threads = 1;
        o.quiet = true;
        o.overwrite = true;
        EXPECT_EQ(run_case(o), 0) << name;
        EXPECT_TRUE(std::filesystem::exists(d / name / "summary.json")) << name;
        return last_rotational_energy(d / name / "series.csv");
    };
    const double e0 = 0.5 * inertia() * kW0 * kW0;
    const auto [t, e] = run_dir("toy", k * inertia());
    EXPECT_NEAR(t, kSteps * kDt, 1e-9);
    report("toy rolling: rotational energy after a run of 0.04 s [J]", e0 * std::exp(-2.0 * k * t), e, "0.4 %");
    EXPECT_LT(rel(e, e0 * std::exp(-2.0 * k * t)), 4e-3);
    const auto [t0, e_none] = run_dir("none", 0.0);
    EXPECT_LT(rel(e_none, e0), 1e-8);  // (series.csv prints 10 significant digits)
}

}  // namespace
}  // namespace rheo
