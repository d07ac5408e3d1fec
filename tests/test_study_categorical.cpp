// test_study_categorical.cpp: categorical (string and boolean) study factors (docs/studies.md
// "Categorical factors"): the study file's checks, the overrides cases get (a TOML string for a
// string key), the designs that accept them and those that must refuse them, the results tables
// carrying the level as text, analyze leaving them out of the regression and PCA, report
// plotting them by level, and `rheodem study --dry-run`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "study/analyze.h"
#include "study/study_file.h"
#include "support/files.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("study_categorical"); }

fs::path write_study(const std::string& name, const std::string& text) {
    return rheo::test::write_tiny_study(root(), name, text);
}

std::string head(const std::string& design) {
    return "[study]\nbase_case = \"base.toml\"\nmaster_seed = 3\n[design]\nkind = \"" + design + "\"\n";
}

const std::string kShape =
    "[[factors]]\nkey = \"particles.fill.shape\"\nlabel = \"shape\"\nlevels = [\"sphere\", \"cube\"]\n";
const std::string kFriction =
    "[[factors]]\nkey = \"pairs.particle-particle.friction\"\nlabel = \"mu_s\"\nlevels = [0.1, 0.5]\n";

int sh(const std::string& cmd, std::string* log = nullptr) { return rheo::test::shell(cmd, root() / "last.log", log); }

std::string exe() { return RHEODEM_EXE; }

// load_study must throw InputError naming the study file and every one of `what`.
void expect_error(const std::string& name, const std::string& text, const std::vector<std::string>& what) {
    rheo::test::expect_study_error(root(), name, text, what);
}

}  // namespace

TEST(StudyCategorical, FullFactorialPassesLevelsAsTomlStrings) {
    const auto st = rheo::study::load_study(write_study("ff", head("full-factorial") + kShape + kFriction).string());
    ASSERT_EQ(st.points.size(), 4u);  // 2 shapes x 2 frictions, the first factor fastest
    ASSERT_EQ(st.factors[0].categories, (std::vector<std::string>{"sphere", "cube"}));
    EXPECT_TRUE(st.factors[0].categorical());
    EXPECT_FALSE(st.factors[1].categorical());
    EXPECT_EQ(st.points[1], (std::vector<double>{1, 0.1}));  // level index 1 = "cube"
    EXPECT_EQ(st.cases[1].overrides[0], "particles.fill.shape=\"cube\"");
    EXPECT_EQ(st.cases[1].overrides[1], "pairs.particle-particle.friction=0.1");
    // The shape changes the bed: each point fills its own.
    EXPECT_NE(st.cases[0].bed_key, st.cases[1].bed_key);
}

TEST(StudyCategorical, ListDesignMixesNumbersAndStrings) {
    const std::string pts = "[[design.point]]\nvalues = [\"tetrahedron\", 0.2]\n"
                            "[[design.point]]\nvalues = [\"sphere\", 0.4]\n"
                            "[[design.point]]\nvalues = [\"tetrahedron\", 0.4]\n";
    const auto st = rheo::study::load_study(
        write_study("list", head("list") + "[[factors]]\nkey = \"particles.fill.shape\"\nlabel = \"shape\"\n" +
                                "[[factors]]\nkey = \"pairs.particle-particle.friction\"\n" + pts).string());
    ASSERT_EQ(st.points.size(), 3u);
    // Levels in order of first use; the base case's "sphere" is a level only because a point uses it.
    EXPECT_EQ(st.factors[0].categories, (std::vector<std::string>{"tetrahedron", "sphere"}));
    EXPECT_EQ(st.points[2], (std::vector<double>{0, 0.4}));
    EXPECT_EQ(st.cases[0].overrides[0], "particles.fill.shape=\"tetrahedron\"");
}

TEST(StudyCategorical, BooleanFactorAndOneAtATime) {
    const std::string coh = "[[factors]]\nkey = \"particles.fill.cohesion\"\nlevels = [false, true]\n";
    const auto st = rheo::study::load_study(write_study("oat", head("one-at-a-time") + coh + kFriction).string());
    // The base (cohesion false: the base case's value; friction 0.05), then cohesion true, then
    // friction 0.1 and 0.5.
    ASSERT_EQ(st.points.size(), 4u);
    EXPECT_EQ(st.cases[0].overrides[0], "particles.fill.cohesion=false");
    EXPECT_EQ(st.cases[1].overrides[0], "particles.fill.cohesion=true");
    EXPECT_EQ(st.factors[0].type, rheo::study::Factor::Type::boolean);
}

TEST(StudyCategorical, BadInputNamesFileKeyValueAndWhatIsAllowed) {
    // A categorical key in the designs that need numeric ranges.
    for (const char* d : {"latin-hypercube", "sobol", "halton"})
        expect_error(std::string("fill_") + d, head(d) + "points = 4\n" + kShape,
                     {"particles.fill.shape", d, "numeric ranges", "\"list\", \"full-factorial\""});
    expect_error("frac", head("fractional-factorial") + kShape + kFriction, {"particles.fill.shape", "fractional"});
    // A string level on a numeric key (here in a Latin hypercube) and a number on a string key.
    expect_error("str_on_num", head("latin-hypercube") + "points = 4\n[[factors]]\n"
                                                         "key = \"pairs.particle-particle.friction\"\n"
                                                         "levels = [0.1, \"high\"]\n",
                 {"factors[0].levels", "\"high\"", "must be a number"});
    expect_error("num_on_str", head("full-factorial") + "[[factors]]\nkey = \"particles.fill.shape\"\nlevels = [1, 2]\n",
                 {"factors[0].levels", "level 1", "must be a string"});
    // Empty levels, duplicated levels, a range on a categorical factor, OAT base not a level.
    expect_error("empty", head("full-factorial") + "[[factors]]\nkey = \"particles.fill.shape\"\nlevels = []\n",
                 {"factors[0].levels", "non-empty"});
    expect_error("twice", head("full-factorial") +
                              "[[factors]]\nkey = \"particles.fill.shape\"\nlevels = [\"cube\", \"cube\"]\n",
                 {"\"cube\"", "twice"});
    expect_error("range", head("full-factorial") + kShape + "min = 1\n", {"factors[0].min", "no min"});
    expect_error("oatbase", head("one-at-a-time") +
                                "[[factors]]\nkey = \"particles.fill.shape\"\nlevels = [\"cube\", \"tetrahedron\"]\n",
                 {"\"sphere\"", "one of the levels"});
    // A list value of the wrong kind.
    expect_error("listkind", head("list") + kShape + "[[design.point]]\nvalues = [0.5]\n",
                 {"design.point[0].values", "expected a string"});
    // A level the case itself rejects: the case reader's own message, prefixed with the point.
    expect_error("badshape", head("full-factorial") +
                                 "[[factors]]\nkey = \"particles.fill.shape\"\nlevels = [\"dodecahedron\"]\n",
                 {"design point 0", "dodecahedron"});
    // Through the command line: exit 2, nothing written.
    const fs::path p = write_study("cli_lhs", head("latin-hypercube") + "points = 4\n" + kShape);
    std::string log;
    EXPECT_EQ(sh(exe() + " study " + p.string() + " -o " + (root() / "cli_lhs").string(), &log), 2) << log;
    EXPECT_NE(log.find("particles.fill.shape"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(root() / "cli_lhs"));
}

TEST(StudyCategorical, DryRunChecksAndPrintsThePlanAndRunsNothing) {
    const fs::path p = write_study("dry", head("full-factorial") + "replicates = 2\n" + kShape);
    std::string log;
    // A [study] key after [design]: goes to the design table, which has no "replicates".
    EXPECT_EQ(sh(exe() + " study " + p.string() + " --dry-run", &log), 2) << log;
    EXPECT_NE(log.find("design.replicates"), std::string::npos) << log;
    const fs::path q = write_study("dry2", "[study]\nbase_case = \"base.toml\"\nreplicates = 2\n[design]\n"
                                           "kind = \"full-factorial\"\n" + kShape);
    EXPECT_EQ(sh(exe() + " study " + q.string() + " --dry-run -o " + (root() / "dry2").string(), &log), 0) << log;
    EXPECT_NE(log.find("2 points x 2 replicates = 4 cases"), std::string::npos) << log;
    EXPECT_NE(log.find("shape = particles.fill.shape (string): sphere, cube"), std::string::npos) << log;
    EXPECT_NE(log.find("particles.fill.shape=\"cube\""), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(root() / "dry2"));
    // Without --dry-run the output directory is required.
    EXPECT_EQ(sh(exe() + " study " + q.string(), &log), 2) << log;
    EXPECT_NE(log.find("--out"), std::string::npos) << log;
}

TEST(StudyCategorical, AnalyzeLeavesCategoricalFactorsOutOfRegressionAndPca) {
    using namespace rheo::study;
    Results r;
    r.factor_labels = {"shape", "mu"};
    r.factor_categories = {{"sphere", "cube"}, {}};
    r.response_names = {"y"};
    // y = 10 + 4 mu (coded -1/+1 over mu = 0.1 / 0.5) + 6 when cube: the mu effect is 8.
    for (int s = 0; s < 2; ++s)
        for (int m = 0; m < 2; ++m)
            r.rows.push_back({std::vector<std::string>{"c0", "c1", "c2", "c3"}[2 * s + m], 2 * s + m, 0, 1, {double(s), m ? 0.5 : 0.1},
                              {10.0 + (m ? 4 : -4) + 6.0 * s}, 0, "complete"});
    const fs::path out = root() / "analysis_unit";
    const auto j = analyze_results(r, out.string(), AnalyzeOptions{});
    EXPECT_EQ(j["categorical_factors"], json::array({"shape"}));
    ASSERT_EQ(j["effects"].size(), 1u);  // only mu: no "shape", no "shape*mu"
    EXPECT_EQ(j["effects"][0]["term"], "mu");
    EXPECT_NEAR(j["effects"][0]["effect"].get<double>(), 8.0, 1e-9);
    for (const auto& v : j["pca"]["variables"]) EXPECT_NE(v.get<std::string>(), "shape");
    // Level means and point statistics name the level by its text.
    const std::string lm = slurp(out / "level_means.csv");
    EXPECT_NE(lm.find("y,shape,cube,,,2,16,"), std::string::npos) << lm;  // (12 + 20) / 2
    EXPECT_NE(lm.find("y,shape,sphere,,,2,10,"), std::string::npos) << lm;  // (6 + 14) / 2
    EXPECT_NE(slurp(out / "point_stats.csv").find("\n3,cube,0.5,y,1,20,"), std::string::npos);
    EXPECT_NE(slurp(out / "analysis.md").find("Categorical factors (shape) are left out"), std::string::npos);
}

TEST(StudyCategorical, StudyRunResultsAnalyzeAndReport) {
    // contact.rolling is a string key: "none" vs "epsd2", crossed with the (numeric) blade
    // friction, 1 replicate: 4 cases of 100 spheres.
    const fs::path s = write_study("run", head("full-factorial") +
                                              "[[factors]]\nkey = \"contact.rolling\"\nlabel = \"rolling\"\n"
                                              "levels = [\"none\", \"epsd2\"]\n"
                                              "[[factors]]\nkey = \"pairs.particle-blade.friction\"\n"
                                              "label = \"mu_blade\"\nlevels = [0.1, 0.5]\n");
    const fs::path dir = root() / "run";
    std::string log;
    ASSERT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --jobs 2 -q", &log), 0) << log;
    const std::string csv = slurp(dir / "results.csv");
    EXPECT_NE(csv.find("p0000_r00,0,0,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",none,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",epsd2,"), std::string::npos) << csv;
    const json r = json::parse(slurp(dir / "results.json"));
    EXPECT_EQ(r["categorical"], json::array({"rolling"}));
    EXPECT_EQ(r["rows"][1]["factors"]["rolling"], "epsd2");
    EXPECT_EQ(r["rows"][1]["factors"]["mu_blade"], 0.1);
    const json m = json::parse(slurp(dir / "cases" / "p0001_r00" / "manifest.json"));
    EXPECT_NE(m.dump().find("contact.rolling=\\\"epsd2\\\""), std::string::npos);
    ASSERT_EQ(sh(exe() + " analyze " + dir.string(), &log), 0) << log;
    EXPECT_NE(log.find("categorical factor rolling: left out"), std::string::npos) << log;
    const std::string lm = slurp(dir / "analysis" / "level_means.csv");
    EXPECT_NE(lm.find("flow_energy_mJ,rolling,epsd2,,,2,"), std::string::npos) << lm;
    EXPECT_NE(lm.find("flow_energy_mJ,rolling,none,mu_blade,0.5,1,"), std::string::npos) << lm;
    // The numeric factor is still analysed: its effect is the difference of its level means.
    rheo::test::expect_mu_blade_effect(dir);
    if (sh("/usr/bin/python3 -c 'import matplotlib, numpy'") != 0) GTEST_SKIP() << "no matplotlib";
    ASSERT_EQ(sh(exe() + " report " + dir.string(), &log), 0) << log;
    for (const char* f : {"study_curves", "response_vs_factors", "main_effects", "interactions"})
        EXPECT_TRUE(fs::exists(dir / "report" / (std::string(f) + ".png"))) << f << "\n" << log;
}
