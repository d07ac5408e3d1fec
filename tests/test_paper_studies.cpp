// test_paper_studies.cpp: every study file under examples/paper/ (any .toml with a [study]
// table, sub-folders included) passes `rheodem study FILE --dry-run` (the study file, its base
// case and every design point through the case reader; nothing runs), so the paper's study
// files cannot rot; the paper's figure studies (examples/paper/*.toml) have >= 3 replicates
// (issue 10), and every base case is checked by `rheodem validate`.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "support/files.h"

namespace fs = std::filesystem;

namespace {

const fs::path kPaper = fs::path(__FILE__).parent_path().parent_path() / "examples" / "paper";

int sh(const std::string& cmd, std::string* log) {
    const fs::path lf = rheo::test::temp_dir("paper_studies") / "log.txt";
    const int rc = std::system((cmd + " > " + lf.string() + " 2>&1").c_str());
    *log = rheo::test::slurp(lf);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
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
