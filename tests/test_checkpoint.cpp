// test_checkpoint.cpp: the checkpoint format in process: a state survives encode/decode field by
// field, a run continued from a decoded checkpoint is bit-identical to one that went straight
// through (pair, wall and mesh contact history all in play), and damaged or foreign files are
// refused with messages that say what is wrong.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "core/error.h"
#include "io/checkpoint.h"
#include "rheo_version.h"
#include "run/simulation.h"
#include "state/state_fields.h"
#include "step/step.h"
#include "support/files.h"
#include "support/ft4_case.h"
#include "support/settling_case.h"
#include "support/state_bytes.h"

using namespace rheo;

namespace {

// 80 spheres thrown down at 0.3 m/s in the 25 mm vessel onto a square plate (a two-triangle
// STL mesh body) that moves down through the vessel, with cohesion and rolling resistance: pair,
// wall and mesh contact history are all non-trivial.
std::string case_text() {
    static const std::string plate = [] {
        const std::string path = rheo::test::temp_dir("checkpoint_plate").string() + "/plate.stl";
        std::ofstream(path) << "solid plate\n"
                               " facet normal 0 0 1\n  outer loop\n   vertex -0.01 -0.01 0\n"
                               "   vertex 0.01 -0.01 0\n   vertex 0.01 0.01 0\n  endloop\n endfacet\n"
                               " facet normal 0 0 1\n  outer loop\n   vertex -0.01 -0.01 0\n"
                               "   vertex 0.01 0.01 0\n   vertex -0.01 0.01 0\n  endloop\n endfacet\n"
                               "endsolid plate\n";
        return path;
    }();
    return rheo::test::ft4_case("dt = 1e-5\nsteps = 2000\n", R"([particles]
initial_velocity = [0, 0, -0.3]
)" + rheo::test::random_cylinder_fill(80, "0.0095", "0.006", "0.016") + R"([[meshes]]
name = "plate"
stl = ")" + plate + R"("
position = [0, 0, 0.004]
[[meshes.motion]]
kind = "move"
velocity = [0, 0, -0.1]
duration = 0.03
)");
}

// Every field of the state as bytes, for bit-for-bit comparison (stage timings left out: they
// are wall-clock measurements).
std::string bytes_of(const State& s) { return rheo::test::state_bytes(s); }

Simulation make() { return make_simulation_from_toml(case_text()); }

// The same scene with cube clumps (Table 2, 64 spheres each) instead of spheres: clump poses,
// angular momenta and the members' contact history must all carry over.
Simulation make_clumps() {
    std::string t = case_text();
    t.replace(t.find("count = 80\ndiameter = 0.002"), std::string("count = 80\ndiameter = 0.002").size(),
              "count = 6\nshape = \"cube\"\ndiameter = 0.003");
    return make_simulation_from_toml(t);
}

}  // namespace

TEST(Checkpoint, EncodeDecodeKeepsEveryField) {
    Simulation sim = make();
    ASSERT_TRUE(sim.advance(300)) << sim.state.diag.failure;
    ByteWriter driver;
    driver("answer", 42);
    const std::string file = encode_checkpoint(0x1234, "run", sim.state, driver);
    const Checkpoint c = decode_checkpoint(file, "mem");
    EXPECT_EQ(c.case_hash, 0x1234u);
    EXPECT_EQ(c.kind, "run");
    EXPECT_EQ(bytes_of(c.state), bytes_of(sim.state));
    ByteReader r(c.driver.data(), c.driver.size(), "driver");
    int answer = 0;
    r("answer", answer);
    EXPECT_EQ(answer, 42);
}

// Straight through 2000 steps vs 800 steps, checkpoint, decode, restore, 1200 more: every field
// of the final states is identical (bit for bit, no tolerance); the plate has touched particles.
TEST(Checkpoint, ResumedRunIsBitIdentical) {
    Simulation a = make();
    ASSERT_TRUE(a.advance(2000)) << a.state.diag.failure;
    Simulation b = make();
    ASSERT_TRUE(b.advance(800));
    const std::string file = encode_checkpoint(1, "run", b.state, ByteWriter{});
    Simulation c = make();  // a fresh process: same case, state from the file
    c.state = restore_state(c.model(), decode_checkpoint(file, "mem").state, "mem");
    ASSERT_TRUE(c.advance(1200));
    EXPECT_EQ(c.state.step, a.state.step);
    EXPECT_NE(a.state.bodies[0].work, 0.0) << "the plate should have touched particles";
    EXPECT_EQ(bytes_of(c.state), bytes_of(a.state));
}

// A run driver changes a mesh body's drive in the State, never the Model (an FT4 program moves
// the blade this way): the changed drive is carried by a checkpoint, so the run resumed from it
// follows the new motion bit for bit, and the Model's motion is still the case's.
TEST(Checkpoint, ChangedDriveIsCarriedAndTheModelIsNot) {
    auto redrive = [](Simulation& sim) {
        Motion& d = sim.state.drives[0];
        d.origin0 = sim.state.bodies[0].origin;
        d.theta0 = 0.0;
        MotionSegment g;
        g.t0 = sim.state.time;
        g.t1 = sim.state.time + 0.02;
        g.velocity = {0, 0, -0.2};
        g.omega = 3.0;
        g.label = "test";
        d.segments = {g};
    };
    Simulation a = make();
    ASSERT_TRUE(a.advance(300)) << a.state.diag.failure;
    redrive(a);
    const std::string file = encode_checkpoint(1, "run", a.state, ByteWriter{});
    ASSERT_TRUE(a.advance(1200)) << a.state.diag.failure;
    Simulation c = make();
    c.state = restore_state(c.model(), decode_checkpoint(file, "mem").state, "mem");
    ASSERT_EQ(c.state.drives.size(), 1u);
    ASSERT_EQ(c.state.drives[0].segments.size(), 1u);
    EXPECT_EQ(c.state.drives[0].segments[0].omega, 3.0);
    EXPECT_EQ(c.state.drives[0].segments[0].label, "test");
    ASSERT_TRUE(c.advance(1200));
    EXPECT_NE(a.state.bodies[0].theta, 0.0) << "the new drive turns the plate";
    EXPECT_EQ(bytes_of(c.state), bytes_of(a.state));
    EXPECT_EQ(a.model().meshes[0].motion.segments.at(0).velocity.z, -0.1);  // the case's
    EXPECT_EQ(a.model().meshes[0].motion.segments.at(0).omega, 0.0);
}

// The peaks behind the run's warnings (step/checks.cpp) are state: a run resumed from a
// checkpoint taken after the deepest overlap (0.033 of the radius at step 1554, above half of
// checks.max_overlap = 0.05 here) reports
// the same warning, with the same particle, time and place, as the run that went straight through.
TEST(Checkpoint, PeakWarningsSurviveACheckpoint) {
    const std::vector<std::string> low = {"checks.max_overlap=0.05"};
    Simulation a = make_simulation_from_toml(case_text(), low);
    ASSERT_TRUE(a.advance(2000)) << a.state.diag.failure;
    const std::vector<std::string> wa = state_warnings(a.model(), a.state);
    ASSERT_EQ(wa.size(), 1u);
    EXPECT_NE(wa[0].find("above half of checks.max_overlap = 0.05"), std::string::npos) << wa[0];
    Simulation b = make_simulation_from_toml(case_text(), low);
    ASSERT_TRUE(b.advance(1600));
    ASSERT_EQ(b.state.diag.peak_overlap_step, a.state.diag.peak_overlap_step) << "the peak comes before the checkpoint";
    const std::string file = encode_checkpoint(1, "run", b.state, ByteWriter{});
    Simulation c = make_simulation_from_toml(case_text(), low);
    c.state = restore_state(c.model(), decode_checkpoint(file, "mem").state, "mem");
    ASSERT_TRUE(c.advance(400));
    EXPECT_EQ(state_warnings(c.model(), c.state), wa);
    // The tracking changes no result: the same state as with the default max_overlap, but for the
    // peak fields.
    Simulation d = make();
    ASSERT_TRUE(d.advance(2000));
    EXPECT_TRUE(state_warnings(d.model(), d.state).empty());
    Diagnostics peaks_cleared = d.state.diag;  // d's diagnostics: no peaks, a's last overlap
    peaks_cleared.max_overlap_ratio = a.state.diag.max_overlap_ratio;
    a.state.diag = peaks_cleared;
    EXPECT_TRUE(bytes_of(a.state) == bytes_of(d.state));
}

TEST(Checkpoint, ResumedClumpRunIsBitIdentical) {
    Simulation a = make_clumps();
    ASSERT_EQ(a.state.clumps.nb, 6);
    ASSERT_TRUE(a.advance(1500)) << a.state.diag.failure;
    Simulation b = make_clumps();
    ASSERT_TRUE(b.advance(600));
    const std::string file = encode_checkpoint(1, "run", b.state, ByteWriter{});
    Simulation c = make_clumps();
    c.state = restore_state(c.model(), decode_checkpoint(file, "mem").state, "mem");
    ASSERT_TRUE(c.advance(900));
    EXPECT_NE(a.state.clumps.lx[0], 0.0) << "the clumps should have been turned by contacts";
    EXPECT_EQ(bytes_of(c.state), bytes_of(a.state));
}

TEST(Checkpoint, DamagedAndForeignFilesAreRefused) {
    Simulation sim = make();
    const std::string good = encode_checkpoint(7, "run", sim.state, ByteWriter{});
    auto message = [](const std::string& bytes) {
        try {
            decode_checkpoint(bytes, "ck");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message("").find("not a rheodem checkpoint"), std::string::npos);
    EXPECT_NE(message("PK\x03\x04 a zip file").find("not a rheodem checkpoint"), std::string::npos);
    EXPECT_NE(message(good.substr(0, 20)).find("header is incomplete"), std::string::npos);
    EXPECT_NE(message(good.substr(0, good.size() - 1)).find("truncated"), std::string::npos);
    std::string flipped = good;
    flipped[good.size() / 2] ^= 1;
    EXPECT_NE(message(flipped).find("checksum"), std::string::npos);
    std::string version = good;
    version[8] = 9;  // format version 9
    EXPECT_NE(message(version).find("format version 9"), std::string::npos);
    version[8] = 4;  // the format before the drives were State fields
    EXPECT_NE(message(version).find(fmt::format("format version 4; this rheodem ({}) reads version {} only",
                                                RHEO_VERSION, kCheckpointFormat)),
              std::string::npos)
        << message(version);
    EXPECT_EQ(kCheckpointFormat, 6u);
    // A checkpoint of another case: the particle count does not match.
    Simulation other = make_simulation_from_toml("[run]\ndt = 1e-5\nsteps = 10\n[[particles.spheres]]\n"
                                                 "position = [0, 0, 0.01]\nradius = 0.001\n");
    const Checkpoint c = decode_checkpoint(encode_checkpoint(7, "run", other.state, ByteWriter{}), "ck");
    try {
        restore_state(sim.model(), c.state, "ck");
        FAIL() << "a foreign state was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ck: checkpoint"), std::string::npos) << e.what();
    }
}
