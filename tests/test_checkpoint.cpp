// test_checkpoint.cpp: the checkpoint format in process: a state survives encode/decode field by
// field, a run continued from a decoded checkpoint is bit-identical to one that went straight
// through (pair, wall and mesh contact history all in play), and damaged or foreign files are
// refused with messages that say what is wrong.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "core/error.h"
#include "io/checkpoint.h"
#include "run/simulation.h"
#include "state/state_fields.h"

using namespace rheo;

namespace {

// 120 spheres poured into the 25 mm vessel onto a blade that turns and moves down through them,
// with cohesion and rolling resistance: every kind of contact history is non-trivial.
const char* kCase = R"(
[run]
dt = 1e-5
steps = 2000
threads = 1
[contact]
cohesion = "sjkr"
rolling = "epsd2"
[vessel]
preset = "ft4-25mm"
[particles.random]
region = "cylinder"
radius_region = 0.011
z_min = 0.0
z_max = 0.012
count = 120
diameter = 0.002
[[meshes]]
name = "blade"
preset = "ft4-23.5mm"
position = [0, 0, 0.004]
[[meshes.motion]]
kind = "helix"
direction = "down"
tip_speed = 0.2
helix_angle_deg = -5
distance = 0.003
)";

// Every field of the state as bytes, for bit-for-bit comparison (stage timings left out: they
// are wall-clock measurements).
std::string bytes_of(const State& s) {
    State t = s;
    t.profile = Profile{};
    ByteWriter w;
    for_each_field(t, w);
    return w.bytes();
}

Simulation make() { return make_simulation_from_toml(kCase); }

}  // namespace

TEST(Checkpoint, EncodeDecodeKeepsEveryField) {
    Simulation sim = make();
    ASSERT_TRUE(sim.advance(300));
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

// Straight through 1200 steps vs 500 steps, checkpoint, decode, restore, 700 more: every field
// of the final states is identical (bit for bit, no tolerance); the blade has touched the bed.
TEST(Checkpoint, ResumedRunIsBitIdentical) {
    Simulation a = make();
    ASSERT_TRUE(a.advance(1200));
    Simulation b = make();
    ASSERT_TRUE(b.advance(500));
    const std::string file = encode_checkpoint(1, "run", b.state, ByteWriter{});
    Simulation c = make();  // a fresh process: same case, state from the file
    c.state = restore_state(c.model(), decode_checkpoint(file, "mem").state, "mem");
    ASSERT_TRUE(c.advance(700));
    EXPECT_EQ(c.state.step, a.state.step);
    EXPECT_GT(a.state.bodies[0].work, 0.0) << "the blade should have done work on the bed";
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
