// test_paper_studies.cpp: every study file under examples/paper/ (any .toml with a [study]
// table, sub-folders included) passes `rheodem study FILE --dry-run` (the study file, its base
// case and every design point through the case reader; nothing runs), so the paper's study
// files cannot rot; the paper's figure studies (examples/paper/*.toml) have >= 3 replicates
// (issue 10), and every base case is checked by `rheodem validate`; and the direction check of
// `make validate-quick` (scripts/check_validate_quick.py) passes and fails as it should; and
// `scripts/report.py --kind combine` draws one figure from several archived studies; and the
// report of a degenerate study (two complete cases of one design point) is drawn, and a study's
// report has a Pareto chart of the effects on each response the factors move.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "support/files.h"

namespace fs = std::filesystem;

namespace {

const fs::path kPaper = fs::path(__FILE__).parent_path().parent_path() / "examples" / "paper";

int sh(const std::string& cmd, std::string* log) {
    static const fs::path lf = rheo::test::temp_dir("paper_studies") / "log.txt";
    return rheo::test::shell(cmd, lf, log);
}

}  // namespace

TEST(PaperStudies, EveryStudyFilePassesTheDryRun) {
    ASSERT_TRUE(fs::is_directory(kPaper)) << kPaper;
    std::vector<fs::path> studies, bases;
    for (const auto& e : fs::recursive_directory_iterator(kPaper)) {
        if (e.path().extension() != ".toml") continue;
        const toml::table t = toml::parse_file(e.path().string());
        (t.contains("study") ? studies : bases).push_back(e.path());
    }
    EXPECT_GE(studies.size(), 6u);  // figures 1-5 and the DoS/PCA study, at least
    for (const auto& s : studies) {
        std::string log;
        EXPECT_EQ(sh(std::string(RHEODEM_EXE) + " study " + s.string() + " --dry-run", &log), 0)
            << s << "\n" << log;
        EXPECT_NE(log.find("nothing was run"), std::string::npos) << s << "\n" << log;
        const toml::table t = toml::parse_file(s.string());
        if (s.parent_path() == kPaper && s.stem().string().rfind("fig", 0) == 0) {
            EXPECT_GE(t["study"]["replicates"].value_or(int64_t{1}), 3) << s << ": the paper's figures need >= 3 replicates";
        }
    }
    for (const auto& b : bases) {
        std::string log;
        EXPECT_EQ(sh(std::string(RHEODEM_EXE) + " validate " + b.string(), &log), 0) << b << "\n" << log;
    }
}

namespace {

// results.json of a 2 x 2 study (mu_s, mu_r) x 2 replicates with flow energy
// base + ds [mu_s high] + dr [mu_r high] + 0.1 r (replicate r); `failed` marks the last case.
std::string quick_results(double ds, double dr, bool failed) {
    std::string rows;
    int i = 0;
    for (double ms : {0.05, 0.5})
        for (double mr : {0.05, 0.45})
            for (int r = 0; r < 2; ++r, ++i) {
                const double y = 2.0 + (ms > 0.1 ? ds : 0.0) + (mr > 0.1 ? dr : 0.0) + 0.1 * r;
                const bool bad = failed && i == 7;
                rows += std::string(rows.empty() ? "" : ",") + "{\"case\": \"c" + std::to_string(i) +
                        "\", \"status\": \"" + (bad ? "failed" : "complete") + "\", \"factors\": {\"mu_s\": " +
                        std::to_string(ms) + ", \"mu_r\": " + std::to_string(mr) + "}, \"responses\": {" +
                        (bad ? "" : "\"flow_energy_mJ\": " + std::to_string(y)) + "}}";
            }
    return "{\"factors\": [\"mu_s\", \"mu_r\"], \"responses\": [\"flow_energy_mJ\"], \"rows\": [" + rows + "]}";
}

int check_quick(const std::string& name, const std::string& results, std::string* log) {
    const fs::path d = rheo::test::temp_dir("check_quick_" + name);
    std::ofstream(d / "results.json") << results;
    const fs::path script = kPaper.parent_path().parent_path() / "scripts" / "check_validate_quick.py";
    return sh("/usr/bin/python3 " + script.string() + " " + d.string(), log);
}

}  // namespace

// The direction check of `make validate-quick` on synthetic results: PASS (exit 0) only when both
// main effects are positive and every case is complete.
TEST(PaperStudies, ValidateQuickCheckPassesAndFails) {
    std::string log;
    EXPECT_EQ(check_quick("rise", quick_results(3.0, 0.5, false), &log), 0) << log;
    EXPECT_NE(log.find("PASS"), std::string::npos) << log;
    EXPECT_NE(log.find("2.05"), std::string::npos) << log;  // the (0.05, 0.05) mean of 2.0 and 2.1
    EXPECT_EQ(check_quick("fall", quick_results(3.0, -0.5, false), &log), 1) << log;
    EXPECT_NE(log.find("does NOT rise with mu_r"), std::string::npos) << log;
    EXPECT_EQ(check_quick("flat", quick_results(0.0, 0.5, false), &log), 1) << log;  // an effect of 0 fails
    EXPECT_EQ(check_quick("failed", quick_results(3.0, 0.5, true), &log), 1) << log;
    EXPECT_NE(log.find("status failed"), std::string::npos) << log;
    EXPECT_EQ(check_quick("bad", "not json", &log), 2) << log;
}

// `scripts/report.py --kind combine` (the Figure 2 figure of docs/validation.md) draws one
// paper-style figure from design points of several archived studies, and exits 2 when the
// selection holds no complete case.
TEST(PaperStudies, CombinedFigureFromArchivedStudies) {
    if (sh("/usr/bin/python3 -c 'import matplotlib, numpy'", nullptr) != 0) GTEST_SKIP() << "no matplotlib";
    const fs::path script = kPaper.parent_path().parent_path() / "scripts" / "report.py";
    const fs::path results = kPaper / "results";
    const fs::path out = rheo::test::temp_dir("paper_combine");
    std::string log;
    ASSERT_EQ(sh("/usr/bin/python3 " + script.string() + " --kind combine -o " + out.string() +
                     " --title t " + (results / "fig2-low-friction").string() + " '" +
                     (results / "fig1").string() + ":0@k=1e5'",
                 &log),
              0)
        << log;
    ASSERT_TRUE(fs::exists(out / "paper_figure.png")) << log;
    EXPECT_GT(fs::file_size(out / "paper_figure.png"), 10000u);
    EXPECT_NE(sh("/usr/bin/python3 " + script.string() + " --kind combine -o " + out.string() +
                     " '" + (results / "fig1").string() + ":99'",
                 &log),
              0)
        << log;
    EXPECT_NE(log.find("no complete case"), std::string::npos) << log;
}

// A study with two complete cases of a single design point (its third case pending): the PCA has
// one non-zero component, and the biplot must still be a figure of normal size (it was drawn
// 400 million pixels high when the axes zoomed onto the scores that all lie on PC1).
TEST(PaperStudies, ReportOfTwoCasesOfOnePoint) {
    if (sh("/usr/bin/python3 -c 'import matplotlib, numpy'", nullptr) != 0) GTEST_SKIP() << "no matplotlib";
    const fs::path dir = rheo::test::temp_dir("paper_two_cases") / "study";
    fs::copy(kPaper / "results" / "fig3-size-1mm", dir, fs::copy_options::recursive);
    fs::remove(dir / "cases" / "p0000_r02" / "case_status.json");
    fs::remove_all(dir / "report");
    std::string log;
    const std::string exe = RHEODEM_EXE;
    ASSERT_EQ(sh(exe + " analyze " + dir.string(), &log), 0) << log;
    ASSERT_EQ(sh(exe + " report " + dir.string(), &log), 0) << log;
    const fs::path png = dir / "report" / "pca_biplot.png";
    ASSERT_TRUE(fs::exists(png)) << log;
    // The PNG header: width and height, big-endian, at bytes 16-23.
    std::ifstream in(png, std::ios::binary);
    unsigned char h[24] = {};
    in.read(reinterpret_cast<char*>(h), sizeof h);
    const unsigned height = (h[20] << 24) | (h[21] << 16) | (h[22] << 8) | h[23];
    EXPECT_GT(height, 100u);
    EXPECT_LT(height, 2000u);
}

// The reduced specific-energy design (SE, CBD and the split mass besides the flow energy): one
// Pareto chart per response that the factors move, the flow energy's as pareto_effects.png.
TEST(PaperStudies, ReportDrawsTheEffectsOnEveryResponse) {
    if (sh("/usr/bin/python3 -c 'import matplotlib, numpy'", nullptr) != 0) GTEST_SKIP() << "no matplotlib";
    const fs::path dir = rheo::test::temp_dir("paper_se_report") / "study";
    fs::copy(kPaper / "results" / "dos-pca-quick-se", dir, fs::copy_options::recursive);
    fs::remove_all(dir / "report");
    std::string log;
    ASSERT_EQ(sh(std::string(RHEODEM_EXE) + " report " + dir.string(), &log), 0) << log;
    for (const char* f : {"pareto_effects", "pareto_effects_se_mJ_per_g", "pareto_effects_cbd_g_per_mL"})
        EXPECT_TRUE(fs::exists(dir / "report" / (std::string(f) + ".png"))) << f << "\n" << log;
}
