// test_report.cpp: `rheodem report` end to end (scripts/report.py through the command line): the
// one-page FT4 report of a tiny SVFR run (150 spheres, fast traverses, about 3 s) carries
// summary.json's indices and tip speeds, in the output formats before and after session 14
// (CSV comment lines, key names); a plain run's report; a study with a log-scaled factor; bad
// directories and a failing script give a non-zero exit and a message; the FT4 module report
// (compressibility, yield locus, wall friction) of a synthetic run directory written by the
// src/ft4/ writers (support/ft4_module_run.h), its figures and report.json numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/files.h"
#include "support/ft4_case.h"
#include "support/ft4_module_run.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("report"); }

int sh(const std::string& cmd, std::string* log = nullptr) { return rheo::test::shell(cmd, root() / "last.log", log); }

std::string exe() { return RHEODEM_EXE; }

bool have_matplotlib() { return sh("/usr/bin/python3 -c 'import matplotlib, numpy'") == 0; }

// The stability-variable-flow-rate program on 150 spheres of 2.5 mm: conditioning, split at
// 4 mm, tests 1-7 at 500 mm/s and 8-11 at 500, 350, 200, 100 mm/s, every traverse at +-30 deg
// down to 2.5 mm (46 short traverses).
const std::string kSvfrCase = rheo::test::ft4_case("rayleigh_fraction = 0.25\n", R"([particles.fill]
count = 150
diameter = 0.0025
settle_min_time = 0.02
[program]
preset = "stability-variable-flow-rate"
stop_height = 0.0025
start_clearance = 0.001
split_height = 0.004
test_tip_speed = 0.5
conditioning_tip_speed = 0.5
vfr_tip_speeds = [0.5, 0.35, 0.2, 0.1]
test_helix_angle_deg = -30
up_helix_angle_deg = 30
conditioning_helix_angle_deg = 30
)");

// The SVFR run, made once.
const fs::path& svfr_run() {
    static const fs::path d = [] {
        std::string log;
        EXPECT_EQ(rheo::test::run_case_cli(root(), "svfr", kSvfrCase, "-q", &log), 0) << log;
        return root() / "svfr";
    }();
    return d;
}

json read_json(const fs::path& p) { return json::parse(slurp(p)); }

void write_json(const fs::path& p, const json& j) { std::ofstream(p) << j.dump(2) << "\n"; }

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// A copy of the run directory `from` in the output format of one side of session 14: `old_format`
// (traverse CSVs begin with two '#' lines and end with an '# overload' line, summary.json
// "program" is the preset, psd keys without "_m", manifest "program": "rheodem") or the new one
// (no '#' lines, a traverse_NN.json sidecar, "program_preset", "mean_m", ..., "software"),
// whichever format the writer has today.
fs::path format_copy(const fs::path& from, const std::string& name, bool old_format) {
    const fs::path to = root() / name;
    fs::remove_all(to);
    fs::copy(from, to, fs::copy_options::recursive);
    fs::remove_all(to / "report");
    json s = read_json(to / "summary.json");
    json m = read_json(to / "manifest.json");
    const std::string preset = s.contains("program_preset") ? s["program_preset"] : s["program"];
    s.erase("program");
    s.erase("program_preset");
    m.erase("program");
    m.erase("software");
    json psd;
    for (auto it = s["psd"].begin(); it != s["psd"].end(); ++it) {
        std::string k = it.key();
        if (k.size() > 2 && k.compare(k.size() - 2, 2, "_m") == 0) k.resize(k.size() - 2);
        psd[old_format || k == "count" ? k : k + "_m"] = it.value();
    }
    s["psd"] = psd;
    s[old_format ? "program" : "program_preset"] = preset;
    m[old_format ? "program" : "software"] = "rheodem";
    write_json(to / "summary.json", s);
    write_json(to / "manifest.json", m);
    for (const auto& t : s["traverses"]) {
        const fs::path f = to / t["file"].get<std::string>();
        std::istringstream in(slurp(f));
        std::string line, body;
        while (std::getline(in, line))
            if (!starts_with(line, "#")) body += line + "\n";
        std::ofstream out(f);
        if (old_format)
            out << "# traverse " << t["index"] << " (" << t["kind"].get<std::string>() << ")\n"
                << "# force_N: axial force resisting the blade\n";
        out << body;
        if (old_format)  // the line an old traverse file ended with after an overload
            out << "# overload (force): |F| above program.max_force; the traverse stopped at tip height 3 mm\n";
        fs::path side = f;
        side.replace_extension(".json");
        if (old_format) fs::remove(side);
        else write_json(side, t);
    }
    return to;
}

// report.json of `run` (written by `rheodem report run`) against its summary.json.
void expect_report_matches_summary(const fs::path& run) {
    const json s = read_json(run / "summary.json");
    const json r = read_json(run / "report" / "report.json");
    EXPECT_EQ(r["kind"], "program run");
    EXPECT_EQ(r["preset"], "stability-variable-flow-rate");
    for (const char* k : {"bfe_mJ", "si", "fri", "cbd_g_per_mL", "flow_energy_mJ"}) {
        ASSERT_TRUE(s.contains(k) && s[k].is_number()) << k;
        EXPECT_EQ(r["indices"][k].get<double>(), s[k].get<double>()) << k;  // the same double
    }
    EXPECT_TRUE(r["indices"]["se_mJ_per_g"].is_null());  // the SE preset's index
    EXPECT_EQ(r["index_notes"]["se_mJ_per_g"], "specific-energy preset only");
    ASSERT_EQ(r["tests"].size(), 11u);
    const std::vector<double> speeds{500, 500, 500, 500, 500, 500, 500, 500, 350, 200, 100};
    int n = 0;
    for (const auto& t : s["traverses"]) {
        if (t["kind"] != "test") continue;
        EXPECT_EQ(r["tests"][n]["test_number"], t["test_number"]);
        EXPECT_EQ(r["tests"][n]["energy_mJ"].get<double>(), t["energy_mJ"].get<double>());
        EXPECT_EQ(r["tests"][n]["tip_speed_mm_per_s"].get<double>(), speeds[n]);
        ++n;
    }
    EXPECT_EQ(n, 11);
    const std::string pdf = slurp(run / "report" / "report.pdf");
    EXPECT_TRUE(starts_with(pdf, "%PDF-")) << pdf.substr(0, 16);
    EXPECT_GT(pdf.size(), 10000u);
    const std::string png = slurp(run / "report" / "report.png");
    EXPECT_TRUE(starts_with(png, "\x89PNG\r\n")) << png.size();
    EXPECT_GT(png.size(), 10000u);
    for (const char* f : {"run_curves.png", "run_curves.svg", "energy_per_test.png", "energy_per_test.svg"})
        EXPECT_GT(fs::file_size(run / "report" / f), 1000u) << f;
}

}  // namespace

TEST(Report, SvfrRunReportCarriesTheSummaryIndices) {
    if (!have_matplotlib()) GTEST_SKIP() << "no matplotlib";
    const fs::path run = svfr_run();
    std::string log;
    ASSERT_EQ(sh(exe() + " report " + run.string(), &log), 0) << log;
    EXPECT_NE(log.find("report.pdf"), std::string::npos) << log;
    expect_report_matches_summary(run);
}

// The same run in the output format before and after session 14 (one test each: a report takes
// seconds).
static void expect_format_read(bool old_format) {
    const fs::path run = format_copy(svfr_run(), old_format ? "svfr_old" : "svfr_new", old_format);
    std::string log;
    ASSERT_EQ(sh(exe() + " report " + run.string(), &log), 0) << log;
    expect_report_matches_summary(run);
}

TEST(Report, ReadsTheOutputFormatBeforeSession14) {
    if (!have_matplotlib()) GTEST_SKIP() << "no matplotlib";
    expect_format_read(true);
}

TEST(Report, ReadsTheOutputFormatAfterSession14) {
    if (!have_matplotlib()) GTEST_SKIP() << "no matplotlib";
    expect_format_read(false);
}

TEST(Report, PlainRunReportPlotsTheSeries) {
    if (!have_matplotlib()) GTEST_SKIP() << "no matplotlib";
    const std::string plain = rheo::test::ft4_case("dt = 1e-5\nduration = 0.02\n",
                                                   "[particles.random]\nregion = \"cylinder\"\nradius_region = 0.0115\n"
                                                   "z_min = 0.0\nz_max = 0.02\ncount = 60\ndiameter = 0.002\n"
                                                   "[output]\nseries_interval = 0.001\n");
    std::string log;
    ASSERT_EQ(rheo::test::run_case_cli(root(), "plain", plain, "-q", &log), 0) << log;
    const fs::path run = root() / "plain";
    ASSERT_EQ(sh(exe() + " report " + run.string() + " -o " + (root() / "plain_report").string(), &log), 0) << log;
    EXPECT_TRUE(starts_with(slurp(root() / "plain_report" / "report.pdf"), "%PDF-"));
    for (const char* f : {"report.png", "series.png", "series.svg"})
        EXPECT_GT(fs::file_size(root() / "plain_report" / f), 1000u) << f;
    const json r = read_json(root() / "plain_report" / "report.json");
    EXPECT_EQ(r["kind"], "plain run");
    EXPECT_EQ(r["series_rows"].get<int>(), 21);
}

TEST(Report, StudyWithALogFactorGetsNamedLogAxes) {
    if (!have_matplotlib()) GTEST_SKIP() << "no matplotlib";
    const fs::path st = rheo::test::write_tiny_study(
        root(), "logstudy",
        "[study]\nbase_case = \"base.toml\"\nmaster_seed = 5\n[design]\nkind = \"latin-hypercube\"\npoints = 3\n"
        "[[factors]]\nkey = \"pairs.particle-particle.cohesion_energy_density\"\nlabel = \"k_coh\"\n"
        "min = 1000.0\nmax = 100000.0\nscale = \"log\"\n"
        "[[factors]]\nkey = \"pairs.particle-blade.friction\"\nlabel = \"mu_blade\"\nmin = 0.1\nmax = 0.5\n");
    const fs::path dir = root() / "logstudy";
    std::string log;
    ASSERT_EQ(sh(exe() + " study " + st.string() + " -o " + dir.string() + " -q", &log), 0) << log;
    ASSERT_EQ(sh(exe() + " report " + dir.string(), &log), 0) << log;
    for (const char* f : {"study_curves", "response_vs_factors", "main_effects", "pareto_effects", "pca_biplot"})
        EXPECT_GT(fs::file_size(dir / "report" / (std::string(f) + ".png")), 1000u) << f;
    const json r = read_json(dir / "report" / "report.json");
    ASSERT_EQ(r["factors"].size(), 2u);
    EXPECT_EQ(r["factors"][0]["key"], "pairs.particle-particle.cohesion_energy_density");
    EXPECT_TRUE(r["factors"][0]["log"].get<bool>());
    EXPECT_EQ(r["factors"][0]["axis"], "particle–particle cohesion energy density k [J/m³] (k_coh)");
    EXPECT_FALSE(r["factors"][1]["log"].get<bool>());
    EXPECT_EQ(r["factors"][1]["axis"], "particle–blade sliding friction μ_s [–] (mu_blade)");
}

// The module report of the synthetic run (support/ft4_module_run.h): the page, a figure per
// module and per trace, and report.json holding summary.json's numbers (the same doubles).
TEST(Report, Ft4ModuleRunPlotsCompressibilityYieldLocusAndWallFriction) {
    if (!have_matplotlib()) GTEST_SKIP() << "no matplotlib";
    const fs::path run = root() / "modules";
    fs::remove_all(run);
    const rheo::test::ModuleRun m = rheo::test::write_module_run(run);
    std::string log;
    ASSERT_EQ(sh(exe() + " report " + run.string(), &log), 0) << log;
    const json s = read_json(run / "summary.json");
    const json r = read_json(run / "report" / "report.json");
    EXPECT_EQ(r["kind"], "module run");
    EXPECT_EQ(r["preset"], "custom");
    // compressibility: every step's stress, % and density
    ASSERT_EQ(r["compressibility"]["steps"].size(), 9u);
    for (std::size_t i = 0; i < 9; ++i)
        for (const char* k : {"normal_stress_kPa", "compressibility_pct", "bulk_density_kg_per_m3", "steady"})
            EXPECT_EQ(r["compressibility"]["steps"][i][k], s["compressibility"]["steps"][i][k]) << i << " " << k;
    EXPECT_EQ(r["compressibility"]["steps"][8]["steady"], false);
    EXPECT_NEAR(r["compressibility"]["steps"][8]["compressibility_pct"].get<double>(), 8.1, 1e-9);
    // shear cell: the indices and the two circles
    const json& sc = r["shear_cell"];
    for (const char* k : {"cohesion_kPa", "angle_internal_friction_deg", "unconfined_yield_strength_kPa",
                          "major_principal_stress_kPa", "ffc", "effective_angle_deg", "r_squared"}) {
        ASSERT_TRUE(sc[k].is_number()) << k;
        EXPECT_EQ(sc[k].get<double>(), s["shear_cell"][k].get<double>()) << k;
    }
    EXPECT_EQ(sc["cohesion_kPa"].get<double>(), s["cohesion_kPa"].get<double>());
    EXPECT_EQ(sc["ffc"].get<double>(), s["ffc"].get<double>());
    EXPECT_NEAR(sc["uys_circle_kPa"][1].get<double>(), m.locus.unconfined_yield_strength * 0.5e-3, 1e-12);
    EXPECT_NEAR(sc["mps_circle_kPa"][0].get<double>(), m.locus.mps_circle_centre * 1e-3, 1e-12);
    EXPECT_NEAR(sc["mps_circle_kPa"][1].get<double>(), m.locus.mps_circle_radius * 1e-3, 1e-12);
    EXPECT_EQ(sc["points"], 5);
    EXPECT_EQ(sc["flow_class"], m.locus.ffc < 4 ? "cohesive" : m.locus.ffc < 10 ? "easy-flowing" : "free-flowing");
    // wall friction: the locus angle and each point's angle
    EXPECT_EQ(r["wall_friction"]["wall_material"], "steel-304");
    EXPECT_EQ(r["wall_friction"]["locus_angle_deg"].get<double>(), s["wall_friction_angle_deg"].get<double>());
    EXPECT_NEAR(r["wall_friction"]["locus_angle_deg"].get<double>(), 18, 1e-9);
    ASSERT_EQ(r["wall_friction"]["points"].size(), 5u);
    EXPECT_EQ(r["wall_friction"]["points"][4]["wall_friction_angle_deg"].get<double>(),
              s["wall_friction_angle_deg_at_3kPa"].get<double>());
    EXPECT_EQ(r["figures"], json({"compressibility", "yield_locus", "shear_trace", "wall_friction",
                                  "wall_friction_trace"}));
    const std::string pdf = slurp(run / "report" / "report.pdf");
    EXPECT_TRUE(starts_with(pdf, "%PDF-")) << pdf.substr(0, 16);
    EXPECT_GT(fs::file_size(run / "report" / "report.png"), 10000u);
    for (const char* f : {"compressibility", "yield_locus", "shear_trace", "wall_friction", "wall_friction_trace"})
        for (const char* ext : {".png", ".svg"})
            EXPECT_GT(fs::file_size(run / "report" / (std::string(f) + ext)), 1000u) << f << ext;
}

// The edge cases reach the page: a cohesionless locus (ffc infinite, printed as such, in
// report.json ffc null with ffc_infinite) and one whose pre-shear point lies above it (no
// major principal stress circle, ffc null): both reports are drawn, the notes are warnings.
TEST(Report, Ft4ModuleRunWithoutCirclesIsStillReported) {
    if (!have_matplotlib()) GTEST_SKIP() << "no matplotlib";
    rheo::test::ModuleRunInput in;
    in.cohesion = 0;
    in.scatter = {1, 1, 1, 1, 1};
    const fs::path run = root() / "modules_cohesionless";
    fs::remove_all(run);
    rheo::test::write_module_run(run, in);
    std::string log;
    ASSERT_EQ(sh(exe() + " report " + run.string(), &log), 0) << log;
    json r = read_json(run / "report" / "report.json");
    EXPECT_TRUE(r["shear_cell"]["ffc"].is_null());
    EXPECT_EQ(r["shear_cell"]["ffc_infinite"], true);
    EXPECT_EQ(r["shear_cell"]["flow_class"], "free-flowing");
    EXPECT_TRUE(r["shear_cell"]["uys_circle_kPa"].is_null());
    EXPECT_FALSE(r["shear_cell"]["mps_circle_kPa"].is_null());
    bool noted = false;
    for (const auto& w : r["warnings"]) noted = noted || w.get<std::string>().find("ffc is infinite") != std::string::npos;
    EXPECT_TRUE(noted) << r["warnings"].dump();

    // A pre-shear point above the locus: take the cohesive run and raise tau_pre by hand.
    const fs::path above = root() / "modules_above";
    fs::remove_all(above);
    const rheo::test::ModuleRun m = rheo::test::write_module_run(above);
    const rheo::YieldLocus y = rheo::yield_locus({m.locus.pre_shear.normal_stress, 1.3 * m.locus.pre_shear.shear_stress},
                                                 m.locus.points);
    json s = read_json(above / "summary.json");
    s["shear_cell"] = json::parse(rheo::shear_cell_json(y, m.pre_shear_tau).dump());
    write_json(above / "summary.json", s);
    ASSERT_EQ(sh(exe() + " report " + above.string(), &log), 0) << log;
    r = read_json(above / "report" / "report.json");
    EXPECT_TRUE(r["shear_cell"]["major_principal_stress_kPa"].is_null());
    EXPECT_TRUE(r["shear_cell"]["mps_circle_kPa"].is_null());
    EXPECT_FALSE(r["shear_cell"]["uys_circle_kPa"].is_null());
    EXPECT_EQ(r["shear_cell"]["flow_class"], nullptr);
}

TEST(Report, BadDirectoriesAndAFailingScriptAreErrors) {
    std::string log;
    // Neither a run nor a study: exit 2 naming the directory.
    fs::create_directories(root() / "empty");
    EXPECT_EQ(sh(exe() + " report " + (root() / "empty").string(), &log), 2);
    EXPECT_NE(log.find("neither a run directory"), std::string::npos) << log;
    EXPECT_EQ(sh(exe() + " report " + (root() / "no_such_dir").string(), &log), 2);
    EXPECT_NE(log.find("no such directory"), std::string::npos) << log;
    if (!have_matplotlib()) GTEST_SKIP() << "no matplotlib";
    // An unfinished program run (no summary.json) and a missing traverse file: exit 2 naming it.
    const fs::path run = svfr_run();
    const fs::path part = root() / "svfr_partial";
    fs::remove_all(part);
    fs::copy(run, part, fs::copy_options::recursive);
    fs::remove(part / "traverse_05.csv");
    EXPECT_EQ(sh(exe() + " report " + part.string(), &log), 2);
    EXPECT_NE(log.find("traverse_05.csv"), std::string::npos) << log;
    fs::remove(part / "summary.json");
    EXPECT_EQ(sh(exe() + " report " + part.string(), &log), 2);
    EXPECT_NE(log.find("summary.json"), std::string::npos) << log;
    // The script's own failure is passed on, not hidden: a script that crashes gives exit 1.
    std::ofstream(root() / "crash.py") << "raise RuntimeError('boom')\n";
    EXPECT_EQ(sh("RHEO_REPORT_SCRIPT=" + (root() / "crash.py").string() + " " + exe() + " report " + run.string(),
                 &log),
              1);
    EXPECT_NE(log.find("report.py failed"), std::string::npos) << log;
}
