// test_tables.cpp: the tables rheodem writes (docs/outputs.md "Tables"): RFC 4180 quoting
// (core/csv.h), no comment lines, metadata in JSON sidecars, units in the names. Every CSV of a
// tiny FT4 program run and of a study whose factor label holds a comma and a double quote loads
// with pandas and numpy defaults (/usr/bin/python3 tests/check_tables.py); `rheodem report` reads
// that study.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/csv.h"
#include "support/files.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("tables"); }

int sh(const std::string& cmd, std::string* log = nullptr) { return rheo::test::shell(cmd, root() / "last.log", log); }

std::string exe() { return RHEODEM_EXE; }

// check_tables.py on the files: {file name -> its JSON line}.
std::map<std::string, json> check_tables(const std::vector<fs::path>& files, bool pandas_only = false) {
    std::string cmd = "/usr/bin/python3 " + std::string(RHEO_SOURCE_DIR) + "/tests/check_tables.py";
    if (pandas_only) cmd += " --pandas-only";
    for (const auto& f : files) cmd += " '" + f.string() + "'";
    std::string log;
    const int rc = rheo::test::shell(cmd, root() / "check.log", &log);
    EXPECT_EQ(rc, 0) << log;
    std::map<std::string, json> out;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] == '{') {
            const json j = json::parse(line);
            out[fs::path(j["file"].get<std::string>()).filename().string()] = j;
        }
    return out;
}

std::vector<fs::path> csv_files(const fs::path& dir) {
    std::vector<fs::path> v;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.path().extension() == ".csv") v.push_back(e.path());
    std::sort(v.begin(), v.end());
    return v;
}

std::vector<std::string> header_of(const fs::path& p) {
    const std::string text = slurp(p);
    std::size_t pos = 0;
    std::vector<std::string> fields;
    std::string error;
    EXPECT_TRUE(rheo::csv_next_record(text, pos, fields, error));
    EXPECT_EQ(error, "");
    return fields;
}

}  // namespace

TEST(Csv, FieldsAreQuotedOnlyWhereRfc4180NeedsIt) {
    EXPECT_EQ(rheo::csv_field("mu_s"), "mu_s");
    EXPECT_EQ(rheo::csv_field(""), "");
    EXPECT_EQ(rheo::csv_field("a,b"), "\"a,b\"");
    EXPECT_EQ(rheo::csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(rheo::csv_field("two\nlines"), "\"two\nlines\"");
    EXPECT_EQ(rheo::csv_field("cr\r"), "\"cr\r\"");
    EXPECT_EQ(rheo::csv_row({"a", "b,c", "", "d\"e"}), "a,\"b,c\",,\"d\"\"e\"\n");
    rheo::CsvRecord r;
    EXPECT_TRUE(r.empty());
    EXPECT_EQ(r.add("x, y").add_raw("1.5").add_raw("").line(), "\"x, y\",1.5,\n");
    EXPECT_TRUE(r.empty());
    EXPECT_EQ(r.add("z").line(), "z\n");
}

TEST(Csv, RecordsSplitBackToTheirFields) {
    const std::vector<std::vector<std::string>> rows = {
        {"case", "mu, \"blade\"", "status"}, {"p0", "0.1", ""}, {"", "a\nb", "c\r\nd"}, {"only"}};
    std::string text;
    for (const auto& r : rows) text += rheo::csv_row(r);
    std::size_t pos = 0;
    std::vector<std::string> fields;
    std::string error;
    for (const auto& r : rows) {
        ASSERT_TRUE(rheo::csv_next_record(text, pos, fields, error));
        EXPECT_EQ(error, "");
        EXPECT_EQ(fields, r);
    }
    EXPECT_FALSE(rheo::csv_next_record(text, pos, fields, error));
    // CRLF line ends; a trailing comma is an empty last field.
    pos = 0;
    ASSERT_TRUE(rheo::csv_next_record("a,\"b\"\r\nc,\r\n", pos, fields, error));
    EXPECT_EQ(fields, (std::vector<std::string>{"a", "b"}));
    ASSERT_TRUE(rheo::csv_next_record("a,\"b\"\r\nc,\r\n", pos, fields, error));
    EXPECT_EQ(fields, (std::vector<std::string>{"c", ""}));
    // Malformed quoting is reported, not guessed.
    pos = 0;
    rheo::csv_next_record("\"open,1\n", pos, fields, error);
    EXPECT_NE(error.find("no closing double quote"), std::string::npos) << error;
    pos = 0;
    rheo::csv_next_record("\"a\"b,1\n", pos, fields, error);
    EXPECT_NE(error.find("after the closing double quote"), std::string::npos) << error;
}

// A tiny program run (100 spheres, fill, settle, one test): every CSV loads with pandas and numpy
// defaults, has no comment line, and the sidecars say what the comment lines said.
TEST(Tables, ProgramRunFilesLoadWithDefaultsAndSidecarsHoldTheMetadata) {
    std::string log;
    ASSERT_EQ(rheo::test::run_case_cli(root(), "prog", rheo::test::kTinyStudyBase, "-q", &log), 0) << log;
    const fs::path d = root() / "prog";
    const auto files = csv_files(d);
    std::set<std::string> names;
    for (const auto& f : files) names.insert(f.filename().string());
    EXPECT_EQ(names, (std::set<std::string>{"bed_settled.csv", "series.csv", "traverse_01.csv"}));
    for (const auto& f : files) EXPECT_EQ(slurp(f).find('#'), std::string::npos) << f;
    const auto checked = check_tables(files);
    EXPECT_EQ(checked.size(), files.size());

    const json summary = json::parse(slurp(d / "summary.json"));
    const json manifest = json::parse(slurp(d / "manifest.json"));
    // The naming clash: the software in the manifest, the FT4 preset in the summary.
    EXPECT_EQ(manifest["software"], "rheodem");
    EXPECT_FALSE(manifest.contains("program"));
    EXPECT_EQ(summary["program_preset"], "custom");
    EXPECT_FALSE(summary.contains("program"));
    // Units in the psd keys.
    const json& psd = summary["psd"];
    EXPECT_EQ(psd["count"], 100);
    for (const char* k : {"mean_m", "sigma_m", "min_m", "max_m", "d10_number_m", "d50_number_m", "d90_number_m",
                          "d10_mass_m", "d50_mass_m", "d90_mass_m"})
        EXPECT_TRUE(psd.contains(k)) << k << " in " << psd.dump();
    EXPECT_DOUBLE_EQ(psd["mean_m"].get<double>(), 0.0025);
    EXPECT_EQ(psd.size(), 11u) << psd.dump();

    // traverse_01.json: the summary's entry plus the tip radius and the columns of the CSV.
    const json side = json::parse(slurp(d / "traverse_01.json"));
    json entry = side;
    entry.erase("tip_radius_mm");
    entry.erase("columns");
    EXPECT_EQ(entry, summary["traverses"][0]);
    EXPECT_EQ(side["file"], "traverse_01.csv");
    EXPECT_NEAR(side["tip_radius_mm"].get<double>(), 12.0, 0.5);  // the 25 mm vessel's blade
    std::vector<std::string> cols;
    for (const auto& c : side["columns"]) {
        cols.push_back(c["name"]);
        EXPECT_TRUE(c.contains("unit") && c.contains("meaning")) << c.dump();
    }
    EXPECT_EQ(cols, header_of(d / "traverse_01.csv"));
    EXPECT_EQ(checked.at("traverse_01.csv")["columns"], json(cols));

    // bed_settled.json: the counts of bed_settled.csv and its units.
    const json bed = json::parse(slurp(d / "bed_settled.json"));
    EXPECT_EQ(bed["format"], "rheodem bed");
    EXPECT_EQ(bed["version"], 1);
    EXPECT_EQ(bed["spheres"].get<int>(), checked.at("bed_settled.csv")["rows"].get<int>());
    EXPECT_EQ(bed["clumps"], 0);
    EXPECT_EQ(bed["units"]["radius"], "m");

    // The run starts again from its own bed (the sidecar's counts hold) and --overwrite knows the
    // sidecars: nothing of the earlier run is left.
    fs::copy_file(d / "bed_settled.csv", root() / "bed_copy.csv", fs::copy_options::overwrite_existing);
    fs::copy_file(d / "bed_settled.json", root() / "bed_copy.json", fs::copy_options::overwrite_existing);
    const std::string from_bed = std::string(RHEODEM_EXE) + " run " + (root() / "prog.toml").string() + " -o " +
                                 d.string() + " --overwrite -q --from-bed " + (root() / "bed_copy.csv").string();
    ASSERT_EQ(sh(from_bed, &log), 0) << log;
    EXPECT_TRUE(fs::exists(d / "traverse_01.json"));
    EXPECT_FALSE(fs::exists(d / "bed_settled.json"));  // a run from a bed does not settle
}

// A study whose factor label holds a comma and a double quote: results.csv and the analysis
// tables keep their columns in pandas; `rheodem report` reads them.
TEST(Tables, StudyLabelWithACommaAndAQuoteSurvives) {
    const std::string label = "mu \"blade\", steel";
    const fs::path s = rheo::test::write_tiny_study(
        root(), "comma",
        "[study]\nbase_case = \"base.toml\"\nmaster_seed = 3\nreplicates = 2\n[design]\nkind = \"full-factorial\"\n"
        "[[factors]]\nkey = \"pairs.particle-blade.friction\"\nlabel = '" + label + "'\nlevels = [0.1, 0.5]\n");
    const fs::path dir = root() / "comma_study";
    std::string log;
    ASSERT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --jobs 2 -q", &log), 0) << log;
    ASSERT_EQ(sh(exe() + " analyze " + dir.string(), &log), 0) << log;
    const fs::path results = dir / "results.csv", ps = dir / "analysis" / "point_stats.csv",
                   lm = dir / "analysis" / "level_means.csv";
    // numpy's genfromtxt splits at every comma (it knows no quotes): pandas only for these three.
    const auto checked = check_tables({results, ps, lm}, true);
    const json rc = checked.at("results.csv")["columns"];
    EXPECT_EQ(rc, json(header_of(results)));
    ASSERT_GT(rc.size(), 7u) << rc.dump();  // case, point, replicate, seed, the factor, responses, ...
    EXPECT_EQ(rc[4], label);
    EXPECT_EQ(rc[5], "flow_energy_mJ");
    EXPECT_EQ(rc.back(), "status");
    EXPECT_EQ(checked.at("results.csv")["rows"], 4);
    const json pc = checked.at("point_stats.csv")["columns"];
    EXPECT_EQ(pc, json({"point", label, "response", "n", "mean", "sd", "rsd_pct"}));
    EXPECT_EQ(header_of(results)[4], label);
    EXPECT_NE(slurp(lm).find(rheo::csv_field(label) + ",0.1,,,2,"), std::string::npos) << slurp(lm);
    // The other analysis tables (no label text in their header) load with both readers.
    std::vector<fs::path> rest;
    for (const auto& f : csv_files(dir / "analysis"))
        if (f != ps && f != lm) rest.push_back(f);
    EXPECT_FALSE(rest.empty());
    check_tables(rest, true);
    if (sh("/usr/bin/python3 -c 'import matplotlib, numpy'") == 0) {
        ASSERT_EQ(sh(exe() + " report " + dir.string(), &log), 0) << log;
    }
}
