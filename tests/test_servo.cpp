// test_servo.cpp: load-controlled mesh bodies ([meshes.servo], docs/mesh.md "Servo bodies").
//
// The closed-form case: a disc piston (a fan of triangles written as an STL) servo-pressed onto
// nine columns of two touching spheres on a floor plane, under gravity. At rest the piston's
// axial load is the target stress times its area, whatever the bed's stiffness; the test checks
// it to 1 %, that the piston then holds still, that it never moves faster than max_speed, the
// ramp of the target, the rotation, determinism (threads, a checkpoint resume) and the key errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "support/ball_plate_materials.h"
#include "support/files.h"
#include "support/input_error.h"
#include "support/scenarios.h"
#include "support/state_bytes.h"

#include "io/checkpoint.h"
#include "mesh/stl.h"
#include "run/simulation.h"
#include "step/step.h"

using namespace rheo;
namespace fs = std::filesystem;

namespace {

constexpr double kRadius = 1e-3;       // [m] spheres
constexpr double kPitch = 2.5e-3;      // [m] column spacing
constexpr double kDisc = 4.5e-3;       // [m] piston radius
constexpr double kDt = 4e-6;           // [s]

// A flat disc of radius r in the body's z = 0 plane: a fan of n triangles about the centre.
TriangleMesh disc(double r, int n) {
    TriangleMesh m;
    m.vertices.push_back({0, 0, 0});
    for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n;
        m.vertices.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    for (int k = 0; k < n; ++k) m.triangles.push_back({0, 1 + k, 1 + (k + 1) % n});
    return m;
}

const fs::path& disc_stl() {
    static const fs::path p = [] {
        const fs::path d = rheo::test::temp_dir("servo");
        write_stl((d / "disc.stl").string(), disc(kDisc, 24), true, 1.0, "piston");
        return d / "disc.stl";
    }();
    return p;
}

// The case text; `servo` is the body of [meshes.servo].
std::string case_text(const std::string& servo, const std::string& extra = "") {
    std::string t = fmt::format(R"(
[run]
dt = {}
steps = 1
gravity = [0, 0, -9.81]
{}[[walls]]
kind = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "plate"
[[meshes]]
name = "piston"
stl = "{}"
material = "plate"
position = [0, 0, {}]
{}
[meshes.servo]
{}
)", scenarios::num(kDt), test::kBallPlateMaterials, disc_stl().string(), scenarios::num(4 * kRadius + 1e-4), extra, servo);
    for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
            for (int k = 0; k < 2; ++k)
                t += fmt::format("[[particles.spheres]]\nposition = [{}, {}, {}]\nradius = {}\nmaterial = \"ball\"\n",
                                 scenarios::num(i * kPitch), scenarios::num(j * kPitch),
                                 scenarios::num((1 + 2 * k) * kRadius), scenarios::num(kRadius));
    return t;
}

const char* kServo = "stress = 1000.0\nmax_speed = 0.02\ngain = 2.0\nramp_time = 0.004\n";

}  // namespace

// The steady load equals the target within 1 %, the piston then holds still, and it never moves
// faster than max_speed; the target follows the ramp; the default area is pi R^2.
TEST(Servo, SteadyLoadEqualsTargetAndHoldsStill) {
    scenarios::OmpThreads one(1);
    Simulation sim = make_simulation_from_toml(case_text(kServo));
    const ServoDrive& sv = sim.state.drives[0].servo;
    ASSERT_TRUE(sv.active);
    const double area = M_PI * kDisc * kDisc;
    EXPECT_NEAR(sv.area, area, 1e-6 * area);  // the STL stores float32 vertices
    const int steps = 6000;  // 24 ms: 5 ms of approach, 4 ms of ramp, then the hold
    double peak_speed = 0, z_hold = 0, mean = 0;
    int n_mean = 0;
    for (int k = 1; k <= steps; ++k) {
        ASSERT_TRUE(sim.advance(1));
        const MeshBodyState& bs = sim.state.bodies[0];
        peak_speed = std::max(peak_speed, norm(bs.velocity));
        if (k == 500) {
            EXPECT_NEAR(sv.target, 1000.0 * 500 * kDt / 0.004, 1e-9);  // on the ramp
        }
        if (k == steps - 1000) z_hold = bs.origin.z;
        if (k > steps - 1000) mean += sv.measured, ++n_mean;
    }
    mean /= n_mean;
    const double z_end = sim.state.bodies[0].origin.z;
    std::printf("servo: measured %.9g Pa (mean of the last 1000 steps %.9g) for a target of %.9g Pa; "
                "F_z %.9g N; peak speed %.9g m/s; moved %.3g m in the last 1000 steps\n",
                sv.measured, mean, sv.target, sim.state.bodies[0].force.z, peak_speed, z_end - z_hold);
    EXPECT_EQ(sv.target, 1000.0);
    EXPECT_NEAR(sv.measured, 1000.0, 10.0);
    EXPECT_NEAR(mean, 1000.0, 10.0);
    EXPECT_NEAR(sim.state.bodies[0].force.z, 1000.0 * area, 0.01 * 1000.0 * area);
    EXPECT_LE(peak_speed, 0.02);
    EXPECT_GT(peak_speed, 0.019);  // it did travel at the limit on the approach
    EXPECT_LT(std::fabs(z_end - z_hold), 1e-7);  // held still: 0.1 um (the bed deflects ~50 um)
}

// The rotation is integrated at omega; the same bits on 1 and 2 threads; a resume from a
// checkpoint taken mid-run continues bit for bit.
TEST(Servo, RotatesAndIsDeterministicAndResumesBitForBit) {
    const std::string text = case_text(std::string(kServo) + "omega = 3.0\n");
    std::string bytes1, bytes2;
    for (int threads : {1, 2}) {
        scenarios::OmpThreads t(threads);
        Simulation sim = make_simulation_from_toml(text);
        ASSERT_TRUE(sim.advance(2000));
        (threads == 1 ? bytes1 : bytes2) = rheo::test::state_bytes(sim.state);
        if (threads == 1) {
            EXPECT_NEAR(sim.state.bodies[0].theta, 3.0 * 2000 * kDt, 1e-12);
            EXPECT_EQ(sim.state.bodies[0].omega, 3.0);
        }
    }
    EXPECT_TRUE(bytes1 == bytes2) << "the servo run differs between 1 and 2 threads";

    scenarios::OmpThreads one(1);
    Simulation a = make_simulation_from_toml(text);
    ASSERT_TRUE(a.advance(1500));  // mid-approach, while the servo is moving
    const std::string ck = encode_checkpoint(0, "run", a.state, ByteWriter{});
    Simulation b = make_simulation_from_toml(text);
    b.state = restore_state(b.model(), decode_checkpoint(ck, "servo checkpoint").state, "servo checkpoint");
    ASSERT_TRUE(a.advance(1500));
    ASSERT_TRUE(b.advance(1500));
    EXPECT_NE(a.state.drives[0].servo.speed, 0.0);
    EXPECT_TRUE(rheo::test::state_bytes(a.state) == rheo::test::state_bytes(b.state))
        << "the resumed servo run differs";
}

// Bad keys: InputErrors naming key, value and range; the command line exits with 2. The series
// has the stress columns.
TEST(Servo, BadKeysAndSeriesColumns) {
    using rheo::test::expect_input_error;
    expect_input_error([] { make_simulation_from_toml(case_text("stress = -5.0\n")); },
                       {"servo.stress", "-5"});
    expect_input_error([] { make_simulation_from_toml(case_text("max_speed = 0.01\n")); }, {"stress"});
    expect_input_error([] { make_simulation_from_toml(case_text("stress = 100.0\nmax_speed = 0.0\n")); },
                       {"max_speed", "0"});
    expect_input_error([] { make_simulation_from_toml(case_text("stress = 100.0\ngain = -1.0\n")); },
                       {"gain", "-1"});
    expect_input_error([] { make_simulation_from_toml(case_text("stress = 100.0\nramp = 1.0\n")); },
                       {"ramp"});
    expect_input_error(
        [] {
            make_simulation_from_toml(
                case_text("stress = 100.0\n", "[[meshes.motion]]\nkind = \"pause\"\nduration = 0.1\n"));
        },
        {"servo", "motion"});

    const fs::path d = rheo::test::temp_dir("servo_cli");
    std::string log;
    EXPECT_EQ(rheo::test::run_case_cli(d, "bad", case_text("stress = 100.0\nmax_speed = 50.0\n"), "", &log), 2)
        << log;
    EXPECT_NE(log.find("max_speed"), std::string::npos) << log;
    std::string good = case_text(kServo);
    good.replace(good.find("steps = 1\n"), 10, "steps = 200\n");
    ASSERT_EQ(rheo::test::run_case_cli(d, "good", good, "", &log), 0) << log;
    const std::string series = rheo::test::slurp(d / "good" / "series.csv");
    const std::string head = series.substr(0, series.find('\n'));
    EXPECT_NE(head.find(",piston_stress_Pa,piston_target_stress_Pa"), std::string::npos) << head;
}
