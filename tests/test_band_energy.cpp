// test_band_energy.cpp: scripts/band-energy.py (docs/validation.md section 6), the flow energy
// over the top D mm of each bed, on a synthetic study directory whose traverses have a known
// running energy: E(h) = g (top - h) below the bed top (0 above), so the band energy is g D for
// each case (exactly, the rows being on the line), the point's mean the mean of the g D; a case
// whose traverse stops above top - D is left out with a note; a failed case (overlap guard) whose
// traverse (traverse_01.csv.tmp) got past the band counts, its bed top the traverse's start less
// program.start_clearance; --plot writes the figure; a depth <= 0 is refused, exit 2. With
// --to-height H the band runs from each bed top down to the tip height H (beds split to one height).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "support/files.h"

namespace fs = std::filesystem;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("band_energy"); }

const fs::path kScript = fs::path(__FILE__).parent_path().parent_path() / "scripts" / "band-energy.py";

int sh(const std::string& args, std::string* log) {
    return rheo::test::shell("/usr/bin/python3 " + kScript.string() + " " + args, root() / "last.log", log);
}

// A case: bed top `top` mm, energy gradient g mJ/mm, traverse from top + 2 (the start clearance)
// down to `stop`; complete (summary.json, traverse_01.csv) or failed there (manifest.json with the
// clearance, the traverse's rows in traverse_01.csv.tmp, no summary).
void write_case(const fs::path& study, const std::string& id, double top, double g, double stop,
                bool failed = false, bool new_format = false) {
    const fs::path c = study / "cases" / id;
    fs::create_directories(c);
    std::ofstream(c / "case_status.json") << (failed ? R"({"status": "failed", "exit_code": 3})"
                                                     : R"({"status": "complete", "exit_code": 0})");
    if (failed)
        std::ofstream(c / "manifest.json")
            << R"({"config": {"program": {"start_clearance": 0.002, "row_spacing": 0.00025}}})";
    else
        std::ofstream(c / "summary.json") << fmt::format(R"({{"bed_height_mm": {}, "flow_energy_mJ": {}}})", top,
                                                          g * (top - stop));
    std::ofstream t(c / (failed ? "traverse_01.csv.tmp" : "traverse_01.csv"));
    const std::string header = "height_mm,time_s,force_N,torque_mNm,energy_gradient_mJ_per_mm,power_mW,energy_mJ,"
                               "work_mJ,contacts,kind,test\n";
    double h0 = top + 2.0;
    if (new_format) {
        // Since session 14: no comment lines; the start height in the sidecar (written when the
        // traverse ends, so a failed one has none); the first row one row spacing below it.
        t << header;
        if (!failed) std::ofstream(c / "traverse_01.json") << fmt::format(R"({{"start_height_mm": {}}})", h0);
        h0 -= 0.25;
    } else {
        t << fmt::format("# traverse 1 (test 1): down at tip speed 100 mm/s, helix angle -5 deg, tip height "
                         "{:.4f} -> 7.0000 mm\n# columns\n", h0) << header;
    }
    for (double h = h0; h >= stop - 1e-9; h -= 0.25)
        t << fmt::format("{},0,0,0,0,0,{},0,0,test,1\n", h, h > top ? 0.0 : g * (top - h));
}

}  // namespace

TEST(BandEnergy, IntegratesTheTopBandOfEachBedAndAveragesPerPoint) {
    const fs::path s = root() / "study";
    fs::create_directories(s);
    std::ofstream(s / "study.json") << R"({"factors": [{"label": "shape", "categories": ["sphere", "cube"]}],
      "cases": [{"id": "p0000_r00", "point": 0, "replicate": 0, "values": [0]},
                {"id": "p0000_r01", "point": 0, "replicate": 1, "values": [0]},
                {"id": "p0001_r00", "point": 1, "replicate": 0, "values": [1]},
                {"id": "p0001_r01", "point": 1, "replicate": 1, "values": [1]},
                {"id": "p0001_r02", "point": 1, "replicate": 2, "values": [1]},
                {"id": "p0001_r03", "point": 1, "replicate": 3, "values": [1]},
                {"id": "p0001_r04", "point": 1, "replicate": 4, "values": [1]}]})";
    write_case(s, "p0000_r00", 14.0, 0.2, 7.0);
    write_case(s, "p0000_r01", 13.0, 0.4, 7.0);
    write_case(s, "p0001_r00", 17.0, 1.0, 7.0);
    write_case(s, "p0001_r01", 11.0, 1.0, 7.0);  // reaches 4 mm below its top only
    // p0001_r02 has no case_status.json: unfinished, not listed.
    write_case(s, "p0001_r03", 16.0, 3.0, 10.0, true);  // failed 6 mm below its top: counts
    write_case(s, "p0001_r04", 16.0, 3.0, 12.0, true);  // failed 4 mm below: left out
    std::string log;
    ASSERT_EQ(sh(s.string() + " 5 -o " + (root() / "band.csv").string(), &log), 0) << log;
    EXPECT_NE(log.find("p0001_r01: the traverse ends above"), std::string::npos) << log;
    const std::string out = slurp(root() / "band.csv");
    EXPECT_NE(out.find("case,point,replicate,shape,status,bed_height_mm,band_energy_mJ_top_5mm,flow_energy_mJ"),
              std::string::npos) << out;
    EXPECT_NE(out.find("p0000_r00,0,0,sphere,complete,14.0000,1,1.4"), std::string::npos) << out;   // 0.2 x 5
    EXPECT_NE(out.find("p0000_r01,0,1,sphere,complete,13.0000,2,2.4"), std::string::npos) << out;   // 0.4 x 5
    EXPECT_NE(out.find("p0001_r00,1,0,cube,complete,17.0000,5,10"), std::string::npos) << out;
    EXPECT_NE(out.find("p0001_r03,1,3,cube,failed,16.0000,15,\n"), std::string::npos) << out;  // 3 x 5
    EXPECT_EQ(out.find("p0001_r01"), std::string::npos) << out;
    EXPECT_EQ(out.find("p0001_r04"), std::string::npos) << out;
    EXPECT_NE(log.find("p0001_r04: the traverse ends above"), std::string::npos) << log;
    EXPECT_NE(out.find("0,sphere,1.5,0.707,2"), std::string::npos) << out;  // mean 1.5, SD 0.7071
    EXPECT_NE(out.find("1,cube,10,7.07,2"), std::string::npos) << out;      // 5 and 15
    // --plot: the figure (force, torque against depth; the band energies).
    if (rheo::test::shell("/usr/bin/python3 -c 'import matplotlib, numpy'", root() / "mpl.log") == 0) {
        ASSERT_EQ(sh(s.string() + " 5 --plot " + (root() / "band.png").string(), &log), 0) << log;
        EXPECT_GT(fs::file_size(root() / "band.png"), 10000u);
    }
    // --to-height: from each bed top down to a common tip height (9 mm); the failed case that
    // stopped at 10 mm is left out now, the shallow bed counts (11 -> 9 mm).
    ASSERT_EQ(sh(s.string() + " --to-height 9 -o " + (root() / "to9.csv").string(), &log), 0) << log;
    const std::string to9 = slurp(root() / "to9.csv");
    EXPECT_NE(to9.find("status,bed_height_mm,band_energy_mJ_to_9mm,flow_energy_mJ"), std::string::npos) << to9;
    EXPECT_NE(to9.find("p0000_r00,0,0,sphere,complete,14.0000,1,1.4"), std::string::npos) << to9;   // 0.2 x 5
    EXPECT_NE(to9.find("p0000_r01,0,1,sphere,complete,13.0000,1.6,2.4"), std::string::npos) << to9; // 0.4 x 4
    EXPECT_NE(to9.find("p0001_r00,1,0,cube,complete,17.0000,8,10"), std::string::npos) << to9;      // 1 x 8
    EXPECT_NE(to9.find("p0001_r01,1,1,cube,complete,11.0000,2,4"), std::string::npos) << to9;       // 1 x 2
    EXPECT_EQ(to9.find("p0001_r03"), std::string::npos) << to9;
    EXPECT_NE(log.find("p0001_r03: the traverse ends above 9.000 mm"), std::string::npos) << log;
    EXPECT_NE(to9.find("0,sphere,1.3,0.424,2"), std::string::npos) << to9;
    EXPECT_NE(to9.find("1,cube,5,4.24,2"), std::string::npos) << to9;
    if (rheo::test::shell("/usr/bin/python3 -c 'import matplotlib, numpy'", root() / "mpl.log") == 0) {
        ASSERT_EQ(sh(s.string() + " --to-height 9 --plot " + (root() / "to9.png").string(), &log), 0) << log;
        EXPECT_GT(fs::file_size(root() / "to9.png"), 10000u);
    }
    EXPECT_EQ(sh(s.string() + " --to-height 13.5", &log), 2) << log;  // above the 13 mm bed's top
    EXPECT_NE(log.find("p0000_r01: bed top 13.000 mm is not above the band's end 13.500 mm"), std::string::npos) << log;
    EXPECT_EQ(sh(s.string() + " 5 --to-height 9", &log), 2) << log;
    EXPECT_NE(log.find("give either DEPTH_MM or --to-height"), std::string::npos) << log;
    EXPECT_EQ(sh(s.string() + " 0", &log), 2) << log;
    EXPECT_NE(log.find("DEPTH_MM = 0.0: must be > 0"), std::string::npos) << log;
    EXPECT_EQ(sh((root() / "nowhere").string() + " 5", &log), 2) << log;
}

// Runs since session 14: traverse files without comment lines, the start height from the sidecar
// traverse_01.json (complete) or, for a traverse cut short (no sidecar), the first row plus
// program.row_spacing; the same band energies as from the old files.
TEST(BandEnergy, ReadsTheNewTraverseFilesAndSidecars) {
    const fs::path s = root() / "study_new";
    fs::create_directories(s);
    std::ofstream(s / "study.json") << R"({"factors": [{"label": "shape", "categories": ["sphere", "cube"]}],
      "cases": [{"id": "p0000_r00", "point": 0, "replicate": 0, "values": [0]},
                {"id": "p0001_r03", "point": 1, "replicate": 3, "values": [1]}]})";
    write_case(s, "p0000_r00", 14.0, 0.2, 7.0, false, true);
    write_case(s, "p0001_r03", 16.0, 3.0, 10.0, true, true);
    std::string log;
    ASSERT_EQ(sh(s.string() + " 5 -o " + (root() / "band_new.csv").string(), &log), 0) << log;
    const std::string out = slurp(root() / "band_new.csv");
    EXPECT_NE(out.find("p0000_r00,0,0,sphere,complete,14.0000,1,1.4"), std::string::npos) << out;
    EXPECT_NE(out.find("p0001_r03,1,3,cube,failed,16.0000,15,\n"), std::string::npos) << out;
}
