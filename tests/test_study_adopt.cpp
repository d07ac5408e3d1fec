// test_study_adopt.cpp: scripts/adopt-runs.py, which places finished single runs into a study
// directory as the cases they are (docs/studies.md "Adopting single runs"): a run with the case's
// settings (in another order, one key set to the base case's own value) is adopted and keeps its
// bits; `rheodem study --resume` then runs only the missing case and results.csv holds both;
// runs with another value, another seed or for a case already finished are refused, exit 2,
// naming the run and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/files.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("study_adopt"); }

int sh(const std::string& cmd, std::string* log = nullptr) { return rheo::test::shell(cmd, root() / "last.log", log); }

std::string exe() { return RHEODEM_EXE; }

const fs::path kAdopt = fs::path(__FILE__).parent_path().parent_path() / "scripts" / "adopt-runs.py";

std::string adopt(const fs::path& study, const std::string& runs) {
    return "RHEODEM=" + exe() + " /usr/bin/python3 " + kAdopt.string() + " " + study.string() + " " + runs;
}

const char* kStudy =
    "[study]\nbase_case = \"base.toml\"\nmaster_seed = 3\nreplicates = 1\n[design]\n"
    "kind = \"full-factorial\"\n[[factors]]\nkey = \"pairs.particle-particle.friction\"\n"
    "label = \"mu_s\"\nlevels = [0.1, 0.5]\n";

// The seed the plan gives case `id`.
std::string seed_of(const json& plan, const std::string& id) {
    for (const auto& c : plan["cases"])
        if (c["id"] == id)
            for (const auto& o : c["overrides"]) {
                const std::string s = o.get<std::string>();
                if (s.rfind("run.seed=", 0) == 0) return s.substr(9);
            }
    return "";
}

}  // namespace

TEST(StudyAdopt, AdoptsMatchingRunsRefusesOthersAndResumeRunsTheRest) {
    const fs::path s = rheo::test::write_tiny_study(root(), "adopt", kStudy);
    const fs::path dir = root() / "study";
    std::string log;
    // A shard with no case writes the plan and runs nothing.
    ASSERT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --shard 100/101 -q", &log), 0) << log;
    const json plan = json::parse(slurp(dir / "study.json"));
    const std::string seed = seed_of(plan, "p0001_r00");
    ASSERT_FALSE(seed.empty());
    const std::string base = (root() / "base.toml").string();

    // p0001_r00 (mu_s = 0.5) as a single run: the overrides in another order, and a key the case
    // does not set given the base case's own value.
    const fs::path good = root() / "single";
    ASSERT_EQ(sh(exe() + " run " + base + " -o " + good.string() + " -q --set run.seed=" + seed +
                     " --set pairs.particle-particle.friction=0.50 --set run.rayleigh_fraction=0.25", &log), 0) << log;
    ASSERT_EQ(sh(adopt(dir, good.string()), &log), 0) << log;
    EXPECT_NE(log.find("-> p0001_r00 (complete)"), std::string::npos) << log;
    const json st = json::parse(slurp(dir / "cases" / "p0001_r00" / "case_status.json"));
    EXPECT_EQ(st["status"], "complete");
    EXPECT_EQ(st["exit_code"], 0);
    EXPECT_EQ(st["adopted_from"], good.string());

    // Refused: another friction (no case has 0.3), another seed, the same case twice.
    const fs::path other = root() / "other";
    ASSERT_EQ(sh(exe() + " run " + base + " -o " + other.string() + " -q --set run.seed=" + seed +
                     " --set pairs.particle-particle.friction=0.3", &log), 0) << log;
    EXPECT_EQ(sh(adopt(dir, other.string()), &log), 2) << log;
    EXPECT_NE(log.find(other.string() + ": matches no case"), std::string::npos) << log;
    EXPECT_NE(log.find("pairs.particle-particle.friction"), std::string::npos) << log;
    const fs::path reseeded = root() / "reseeded";
    ASSERT_EQ(sh(exe() + " run " + base + " -o " + reseeded.string() +
                     " -q --set run.seed=12345 --set pairs.particle-particle.friction=0.5", &log), 0) << log;
    EXPECT_EQ(sh(adopt(dir, reseeded.string()), &log), 2) << log;
    EXPECT_NE(log.find("run.seed"), std::string::npos) << log;
    EXPECT_EQ(sh(adopt(dir, good.string()), &log), 2) << log;
    EXPECT_NE(log.find("already holds a finished case"), std::string::npos) << log;
    // Refused: the case's overrides, but the base case file edited after the study was planned
    // (a key the case does not set): the resolved cases differ.
    {
        std::string edited = rheo::test::kTinyStudyBase;
        edited.replace(edited.find("rayleigh_fraction = 0.25"), 24, "rayleigh_fraction = 0.2");
        std::ofstream(root() / "base.toml") << edited;
    }
    const fs::path stale = root() / "stale";
    const int stale_rc = sh(exe() + " run " + base + " -o " + stale.string() + " -q --set run.seed=" + seed +
                            " --set pairs.particle-particle.friction=0.1", &log);
    rheo::test::write_tiny_study(root(), "adopt", kStudy);  // base.toml as planned again
    ASSERT_EQ(stale_rc, 0) << log;
    EXPECT_EQ(sh(adopt(dir, stale.string()), &log), 2) << log;
    EXPECT_NE(log.find("run.rayleigh_fraction"), std::string::npos) << log;
    EXPECT_NE(log.find("changed since the run"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir / "cases" / "p0000_r00" / "case_status.json"));

    // --resume runs only the missing case; the adopted one keeps the single run's bits.
    ASSERT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --resume", &log), 0) << log;
    EXPECT_NE(log.find("p0000_r00 complete"), std::string::npos) << log;
    EXPECT_EQ(log.find("p0001_r00 complete"), std::string::npos) << log;
    EXPECT_EQ(slurp(dir / "cases" / "p0001_r00" / "traverse_01.csv"), slurp(good / "traverse_01.csv"));
    const std::string results = slurp(dir / "results.csv");
    EXPECT_EQ(results.find("pending"), std::string::npos) << results;
    const json single = json::parse(slurp(good / "summary.json"));
    const json adopted = json::parse(slurp(dir / "cases" / "p0001_r00" / "summary.json"));
    EXPECT_EQ(adopted["flow_energy_mJ"], single["flow_energy_mJ"]);
}

// A run made with --from-bed is adopted when its bed is the case's own (written by a run of another
// case file with the same bed-changing settings: here a settle-only program), and then holds the
// bits of the full run; a bed filled with another seed or another particle friction is refused,
// naming the key.
TEST(StudyAdopt, FromBedRunsAreAdoptedOnlyOnTheCasesOwnBed) {
    const fs::path top = root() / "frombed";
    fs::create_directories(top);
    const fs::path s = rheo::test::write_tiny_study(top, "adopt", kStudy);
    const fs::path dir = top / "study";
    std::string log;
    ASSERT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --shard 100/101 -q", &log), 0) << log;
    const json plan = json::parse(slurp(dir / "study.json"));
    const std::string seed = seed_of(plan, "p0000_r00");  // mu_s = 0.1
    ASSERT_FALSE(seed.empty());
    const std::string base = (top / "base.toml").string();
    // The bed-only case: the base case's bed with a program that only fills and settles.
    std::string bed_text = rheo::test::kTinyStudyBase;
    bed_text = bed_text.substr(0, bed_text.find("[program]")) +
               "[program]\npreset = \"custom\"\n[[program.step]]\nkind = \"fill\"\n[[program.step]]\nkind = \"settle\"\n";
    const fs::path bed_case = top / "bed.toml";
    std::ofstream(bed_case) << bed_text;
    auto fill = [&](const std::string& name, const std::string& sets) {
        return sh(exe() + " run " + bed_case.string() + " -o " + (top / name).string() + " -q " + sets, &log);
    };
    ASSERT_EQ(fill("bed_ok", "--set run.seed=" + seed + " --set pairs.particle-particle.friction=0.1"), 0) << log;
    ASSERT_EQ(fill("bed_seed", "--set run.seed=12345 --set pairs.particle-particle.friction=0.1"), 0) << log;
    ASSERT_EQ(fill("bed_mu", "--set run.seed=" + seed + " --set pairs.particle-particle.friction=0.5"), 0) << log;
    auto from = [&](const std::string& name, const std::string& bed) {
        return sh(exe() + " run " + base + " -o " + (top / name).string() + " -q --set run.seed=" + seed +
                      " --set pairs.particle-particle.friction=0.1 --from-bed " +
                      (top / bed / "bed_settled.csv").string(), &log);
    };
    ASSERT_EQ(from("on_seed", "bed_seed"), 0) << log;
    EXPECT_EQ(sh(adopt(dir, (top / "on_seed").string()), &log), 2) << log;
    EXPECT_NE(log.find("run.seed"), std::string::npos) << log;
    EXPECT_NE(log.find("not the bed the case fills"), std::string::npos) << log;
    ASSERT_EQ(from("on_mu", "bed_mu"), 0) << log;
    EXPECT_EQ(sh(adopt(dir, (top / "on_mu").string()), &log), 2) << log;
    EXPECT_NE(log.find("pairs.particle-particle.friction"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir / "cases" / "p0000_r00" / "case_status.json"));

    ASSERT_EQ(from("on_ok", "bed_ok"), 0) << log;
    ASSERT_EQ(sh(adopt(dir, (top / "on_ok").string()), &log), 0) << log;
    const json st = json::parse(slurp(dir / "cases" / "p0000_r00" / "case_status.json"));
    EXPECT_EQ(st["from_bed"], (top / "bed_ok" / "bed_settled.csv").string());
    // The full run of the case gives the same traverse, byte for byte.
    ASSERT_EQ(sh(exe() + " run " + base + " -o " + (top / "full").string() + " -q --set run.seed=" + seed +
                     " --set pairs.particle-particle.friction=0.1", &log), 0) << log;
    EXPECT_EQ(slurp(top / "full" / "traverse_01.csv"), slurp(top / "on_ok" / "traverse_01.csv"));
}
