// test_particle_file.cpp: the strict particle and bed file reader (model/particle_sources.h):
// unknown columns, units, conflicting columns, ids, declared counts, cut files, plausible
// ranges and the vessel. Every refusal is an InputError naming the file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "io/bed_file.h"
#include "model/model.h"
#include "model/particle_sources.h"
#include "state/state.h"
#include "support/files.h"
#include "support/settling_case.h"
#include "support/input_error.h"

namespace fs = std::filesystem;
using namespace rheo;
using rheo::test::expect_input_error;

namespace {

const fs::path& dir() { return rheo::test::test_root("particle_file"); }

fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

int material(const std::string& name, const std::string& where) {
    if (name == "particle") return 0;
    throw InputError(where + ": unknown material '" + name + "'");
}

ParticleSet read(const fs::path& p, double scale = 1.0, std::optional<VesselBounds> vessel = std::nullopt,
                 ParticleSet out = {}) {
    read_particle_file(p.string(), scale, material, 0, out, {}, vessel);
    return out;
}

void expect_refused(const std::string& name, const std::string& text, std::initializer_list<const char*> parts,
                    std::optional<VesselBounds> vessel = std::nullopt) {
    SCOPED_TRACE(name);
    const fs::path p = write(name, text);
    expect_input_error([&] { read(p, 1.0, vessel); }, parts);
}

}  // namespace

TEST(ParticleFile, UnknownOrMisspeltColumnsAreErrorsListingTheKnownOnes) {
    // A misspelt velocity column used to be ignored: the sphere silently got vy = 0.
    expect_refused("misspelt.csv", "x,y,z,radius,vx,vyy,vz\n0,0,0.01,0.001,0,-1,0\n",
                   {"misspelt.csv:1", "unknown column 'vyy'", "known: id, x, y, z, radius, diameter, material, vx",
                    "shape_diameter"});
    expect_refused("spaced_unit.csv", "x [mm],y,z,radius\n0,0,10,1\n", {"spaced_unit.csv:1", "unknown column '[mm]'"});
}

TEST(ParticleFile, UnitSuffixesAreHonoured) {
    const ParticleSet ps = read(write("units.csv", "id,x[mm],y[um],z[\xc2\xb5m],diameter[mm],vx[mm/s],vz[m/s],"
                                                   "wz[rad/s]\n3,12.5,-250,4000,2,50,-0.5,7\n"));
    ASSERT_EQ(ps.size(), 1u);
    EXPECT_EQ(ps.id[0], 3);
    EXPECT_DOUBLE_EQ(ps.position[0].x, 12.5e-3);
    EXPECT_DOUBLE_EQ(ps.position[0].y, -250e-6);
    EXPECT_DOUBLE_EQ(ps.position[0].z, 4000e-6);
    EXPECT_DOUBLE_EQ(ps.radius[0], 1e-3);
    EXPECT_DOUBLE_EQ(ps.velocity[0].x, 0.05);
    EXPECT_DOUBLE_EQ(ps.velocity[0].z, -0.5);
    EXPECT_DOUBLE_EQ(ps.angular_velocity[0].z, 7.0);
    // `[m]` and no unit are metres; the file's scale applies to the columns without a unit.
    const ParticleSet m = read(write("metres.csv", "x[m],y,z,radius[m]\n0.001,0.002,0.003,0.0005\n"));
    EXPECT_DOUBLE_EQ(m.position[0].x, 0.001);
    const ParticleSet scaled = read(write("scaled.csv", "x,y,z,radius\n1,2,3,0.5\n"), 1e-3);
    EXPECT_DOUBLE_EQ(scaled.position[0].z, 3e-3);
    EXPECT_DOUBLE_EQ(scaled.radius[0], 0.5e-3);
}

TEST(ParticleFile, UnknownUnitsAndUnitsOnUnitlessColumnsAreRefused) {
    expect_refused("cm.csv", "x[cm],y,z,radius\n0,0,1,0.001\n",
                   {"cm.csv:1", "column 'x[cm]'", "unknown unit 'cm'", "allowed: m, mm, um"});
    expect_refused("kmh.csv", "x,y,z,radius,vz[km/h]\n0,0,0.01,0.001,1\n", {"unknown unit 'km/h'", "m/s, mm/s"});
    expect_refused("id_unit.csv", "id[m],x,y,z,radius\n1,0,0,0.01,0.001\n", {"id_unit.csv:1", "'id' takes no unit"});
    expect_refused("open_bracket.csv", "x[mm,y,z,radius\n0,0,10,1\n", {"open_bracket.csv:1", "name[unit]"});
    // A unit on a length column and a scale other than 1 would apply the unit twice.
    const fs::path p = write("unit_and_scale.csv", "x[mm],y,z,radius\n0,0,10,1\n");
    expect_input_error([&] { read(p, 1e-3); }, {"unit_and_scale.csv:1", "x[mm]", "scale is 0.001"});
}

TEST(ParticleFile, ConflictingAndIncompleteColumnGroupsAreRefused) {
    expect_refused("both_sizes.csv", "x,y,z,radius,diameter\n0,0,0.01,0.001,0.002\n",
                   {"both_sizes.csv:1", "'radius' and 'diameter'", "give one"});
    expect_refused("quat_no_shape.csv", "x,y,z,radius,qw,qx,qy,qz\n0,0,0.01,0.001,1,0,0,0\n",
                   {"quat_no_shape.csv:1", "'qw'", "needs a 'shape' column"});
    expect_refused("half_quat.csv", "x,y,z,radius,shape,qw,qx\n0,0,0.01,0.001,-,1,0\n",
                   {"half_quat.csv:1", "qw, qx, qy, qz", "all of them or none"});
}

TEST(ParticleFile, IdsAreUniqueIntegersNotNegative) {
    expect_refused("dup_id.csv", "id,x,y,z,radius\n4,0,0,0.01,0.001\n4,0.005,0,0.01,0.001\n",
                   {"dup_id.csv:3", "id 4 is already used by line 2"});
    expect_refused("frac_id.csv", "id,x,y,z,radius\n1.5,0,0,0.01,0.001\n", {"frac_id.csv:2", "'1.5'", "integer"});
    expect_refused("neg_id.csv", "id,x,y,z,radius\n-3,0,0,0.01,0.001\n", {"neg_id.csv:2", "'-3'", "0 <= id"});
    expect_refused("exp_id.csv", "id,x,y,z,radius\n1e3,0,0,0.01,0.001\n", {"exp_id.csv:2", "'1e3'"});
    // Against the particles of an earlier source too.
    ParticleSet earlier;
    earlier.add({0, 0, 0.05}, {}, {}, 1e-3, 0, 7);
    const fs::path p = write("clash.csv", "id,x,y,z,radius\n7,0,0,0.01,0.001\n");
    expect_input_error([&] { read(p, 1.0, std::nullopt, earlier); },
                       {"clash.csv:2", "id 7", "a particle of an earlier source"});
    // Without an id column the rows continue after the earlier ids.
    const ParticleSet more = read(write("no_ids.csv", "x,y,z,radius\n0,0,0.01,0.001\n"), 1.0, std::nullopt, earlier);
    EXPECT_EQ(more.id.back(), 8);
}

TEST(ParticleFile, ImplausibleValuesAreRefusedNamingLineAndId) {
    // A positive but tiny radius used to reach the neighbour grid and crash it.
    expect_refused("tiny.csv", "id,x,y,z,radius\n5,0,0,0.01,1e-300\n",
                   {"tiny.csv:2 (id 5)", "radius = 1e-300 m", "5e-07 <= x <= 0.5"});
    expect_refused("huge.csv", "x,y,z,diameter\n0,0,0.01,3\n", {"huge.csv:2 (id 0)", "radius = 1.5 m"});
    expect_refused("far.csv", "x,y,z,radius\n1e6,0,0.01,0.001\n", {"far.csv:2", "x = 1000000 m", "-100 <= x <= 100"});
    expect_refused("fast.csv", "x,y,z,radius,vz\n0,0,0.01,0.001,-5e3\n", {"fast.csv:2", "vz = -5000 m/s"});
    expect_refused("spin.csv", "x,y,z,radius,wx\n0,0,0.01,0.001,1e12\n", {"spin.csv:2", "wx = 1000000000000 rad/s"});
}

TEST(ParticleFile, SpheresOutsideTheVesselAreRefused) {
    const VesselBounds v{0.0125, 0.0};
    expect_refused("beyond_bore.csv", "id,x,y,z,radius\n1,0.02,0,0.01,0.001\n",
                   {"beyond_bore.csv:2 (id 1)", "0.02 m from the vessel axis", "radius 0.0125 m"}, v);
    expect_refused("above_rim.csv", "id,x,y,z,radius\n1,0,0,0.01,0.001\n2,0.015,0.01,0.2,0.001\n",
                   {"above_rim.csv:3 (id 2)", "outside the bore"}, v);
    expect_refused("below_floor.csv", "id,x,y,z,radius\n1,0,0,-0.002,0.001\n",
                   {"below_floor.csv:2 (id 1)", "below the vessel floor z = 0 m"}, v);
    // Inside the bore any height is fine (a sphere above the rim can still fall in).
    EXPECT_EQ(read(write("inside.csv", "x,y,z,radius\n0.01,0,0.3,0.001\n0,0,0.001,0.001\n"), 1.0, v).size(), 2u);
}

TEST(ParticleFile, DeclaredCountsMustMatchAndTheLastRowMustBeComplete) {
    const std::string head = "# rheodem bed: 2 spheres, 0 clumps, SI units\nid,x,y,z,radius\n";
    EXPECT_EQ(read(write("declared_ok.csv", head + "0,0,0,0.01,0.001\n1,0.005,0,0.01,0.001\n")).size(), 2u);
    expect_refused("declared_short.csv", head + "0,0,0,0.01,0.001\n",
                   {"declared_short.csv", "declares 2 spheres and 0 clumps", "holds 1 sphere rows"});
    // The last number cut (0.0012 -> 0.001): the row still has every field, but no line end.
    expect_refused("declared_cut.csv", head + "0,0,0,0.01,0.001\n1,0.005,0,0.01,0.001",
                   {"declared_cut.csv:4", "no line end", "cut short"});
    expect_refused("declared_bad.csv", "# rheodem bed: many spheres\nx,y,z,radius\n0,0,0.01,0.001\n",
                   {"declared_bad.csv:1", "N spheres, M clumps"});
}

TEST(ParticleFile, ABedFileCutInHalfIsRefusedAndAWholeOneReadsBackBitIdentical) {
    const LoadedConfig lc = load_config_string(R"(
[run]
dt = 1e-5
steps = 10
[vessel]
preset = "ft4-25mm"
)" + rheo::test::random_bore_fill(250, "0.03"), (dir() / "bed_case.toml").string());
    const CompiledCase cc = compile(lc.config);
    const State s = make_state(cc.model, cc.particles);
    const fs::path bed = dir() / "bed.csv";
    write_bed_file(bed.string(), cc.model, s);
    const std::string csv = rheo::test::slurp(bed);
    // RFC 4180 data only: the header first, no comment line; the counts and units in bed.json.
    EXPECT_EQ(csv.rfind("id,x,y,z,radius,material,vx,vy,vz,wx,wy,wz\n", 0), 0u) << csv.substr(0, 80);
    EXPECT_EQ(csv.find('#'), std::string::npos);
    const nlohmann::json side = nlohmann::json::parse(rheo::test::slurp(dir() / "bed.json"));
    EXPECT_EQ(side["format"], "rheodem bed");
    EXPECT_EQ(side["version"], 1);
    EXPECT_EQ(side["spheres"], 250);
    EXPECT_EQ(side["clumps"], 0);
    EXPECT_EQ(side["units"]["x"], "m");
    EXPECT_EQ(side["units"]["vx"], "m/s");
    EXPECT_EQ(side["units"]["wz"], "rad/s");
    EXPECT_FALSE(side["units"].contains("shape"));  // no clumps, no clump columns
    const VesselBounds v{0.0125, 0.0};
    // The new form (sidecar) and the old one (the "# rheodem bed:" line, no sidecar) read back
    // bit-identical and hold the file to the same counts.
    const std::string old_text = "# rheodem bed: 250 spheres, 0 clumps, SI units\n" + csv;
    for (const bool old_form : {false, true}) {
        SCOPED_TRACE(old_form ? "old form" : "sidecar");
        const std::string stem = old_form ? "old" : "new";
        const std::string text = old_form ? old_text : csv;
        // A copy of the bed, with the sidecar (new form) or without it (old form).
        auto copy = [&](const std::string& suffix, const std::string& body) {
            const fs::path p = write(stem + suffix + ".csv", body);
            std::error_code ec;
            fs::remove(dir() / (stem + suffix + ".json"), ec);
            if (!old_form) fs::copy_file(dir() / "bed.json", dir() / (stem + suffix + ".json"));
            return p;
        };
        const ParticleSet back = read(copy("_whole", text), 1.0, v);
        ASSERT_EQ(back.size(), 250u);
        for (std::size_t i = 0; i < back.size(); ++i) {
            EXPECT_EQ(back.id[i], s.id[i]);
            EXPECT_EQ(back.position[i].x, s.x[i]);
            EXPECT_EQ(back.position[i].y, s.y[i]);
            EXPECT_EQ(back.position[i].z, s.z[i]);
            EXPECT_EQ(back.radius[i], s.radius[i]);
            EXPECT_EQ(back.velocity[i].x, s.vx[i]);
            EXPECT_EQ(back.velocity[i].z, s.vz[i]);
        }
        // Cut in half at a line end: 125 whole rows, 250 declared.
        const std::size_t line_end = text.find('\n', text.size() / 2) + 1;
        const std::string half = stem + "_half.csv", mid = stem + "_mid.csv:",
                          tail = stem + "_tail.csv:" + std::to_string(old_form ? 252 : 251);
        expect_input_error([&] { read(copy("_half", text.substr(0, line_end)), 1.0, v); },
                           {half.c_str(), "declares 250 spheres", "cut short",
                            old_form ? "'# rheodem bed:' line" : "its sidecar"});
        // Cut in the middle of a row: that row is incomplete.
        expect_input_error([&] { read(copy("_mid", text.substr(0, line_end + 40)), 1.0, v); },
                           {mid.c_str(), "fields, the header has 12"});
        // Only the final line end lost: every row is whole and the count matches, but the file was cut.
        expect_input_error([&] { read(copy("_tail", text.substr(0, text.size() - 1)), 1.0, v); },
                           {tail.c_str(), "no line end"});
    }
    // Both forms at once must agree; a sidecar that is not valid is refused by name.
    write("both.csv", "# rheodem bed: 249 spheres, 0 clumps, SI units\n" + csv);
    fs::copy_file(dir() / "bed.json", dir() / "both.json", fs::copy_options::overwrite_existing);
    expect_input_error([&] { read(dir() / "both.csv", 1.0, v); }, {"both.csv:1", "249 spheres", "both.json"});
    write("badside.csv", csv);
    write("badside.json", R"({"format": "rheodem bed", "version": 1, "spheres": -1, "clumps": 0})");
    expect_input_error([&] { read(dir() / "badside.csv", 1.0, v); }, {"badside.json", "\"spheres\""});
    // A JSON file of that name that is not a bed sidecar is not the reader's business.
    write("other.csv", csv);
    write("other.json", R"({"something": "else"})");
    EXPECT_EQ(read(dir() / "other.csv", 1.0, v).size(), 250u);
}

// Fields in double quotes (RFC 4180): a material name with a comma, a doubled quote.
TEST(ParticleFile, QuotedFieldsAreRead) {
    const MaterialLookup lookup = [](const std::string& name, const std::string& where) {
        if (name == "glass, coarse") return 1;
        if (name == "say \"hi\"") return 2;
        throw InputError(where + ": unknown material '" + name + "'");
    };
    ParticleSet ps;
    const fs::path p = write("quoted.csv", "x,y,z,radius,material\n0,0,0.01,0.001,\"glass, coarse\"\n"
                                           "0.005,0,0.01,0.001,\"say \"\"hi\"\"\"\n");
    read_particle_file(p.string(), 1.0, lookup, 0, ps);
    ASSERT_EQ(ps.size(), 2u);
    EXPECT_EQ(ps.material[0], 1);
    EXPECT_EQ(ps.material[1], 2);
    // A quoted number is the number (pandas and csv.QUOTE_NONNUMERIC write them so).
    EXPECT_EQ(read(write("quoted_numbers.csv", "x,y,z,radius\n\"0\",\"0\",\"0.01\",\"0.001\"\n"))
                  .radius.at(0), 0.001);
    expect_refused("quoted_text_after.csv", "x,y,z,radius\n\"0\"1,0,0.01,0.001\n",
                   {"quoted_text_after.csv:2", "after the closing double quote"});
    expect_refused("unclosed.csv", "x,y,z,radius\n0,0,0.01,\"0.001\n", {"unclosed.csv:2", "no closing double quote"});
}
