// test_study_runner.cpp: studies end to end through the command line on a tiny FT4 case
// (100 spheres, one fast downward test): the study file's checks, bed reuse, --jobs,
// resume after SIGKILL of the whole process group, --shard, a 2-rank MPI study, analyze and
// report. "Identical" means results.csv equal byte for byte once the wall-time column is removed.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "study/study_dir.h"
#include "study/study_file.h"
#include "study/study_plan.h"
#include "support/files.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("study"); }

const std::string& kBase = rheo::test::kTinyStudyBase;

// A study of the blade friction (2 levels) x 2 replicates: 4 cases, 2 beds (one per replicate).
std::string study_text(const std::string& extra = "") {
    return "[study]\nbase_case = \"base.toml\"\nmaster_seed = 5\nreplicates = 2\n" + extra +
           "[design]\nkind = \"full-factorial\"\n"
           "[[factors]]\nkey = \"pairs.particle-blade.friction\"\nlabel = \"mu_blade\"\nlevels = [0.1, 0.5]\n";
}

fs::path write_study(const std::string& name, const std::string& text) {
    return rheo::test::write_tiny_study(root(), name, text);
}

int sh(const std::string& cmd, std::string* log = nullptr) { return rheo::test::shell(cmd, root() / "last.log", log); }

std::string exe() { return RHEODEM_EXE; }

// results.csv without its wall_time_s column (the one column that differs between runs).
std::string results_without_wall(const fs::path& dir) {
    std::istringstream in(slurp(dir / "results.csv"));
    std::string line, out;
    int wall = -1;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) cells.push_back(c);
        if (wall < 0)
            for (std::size_t i = 0; i < cells.size(); ++i)
                if (cells[i] == "wall_time_s") wall = static_cast<int>(i);
        for (std::size_t i = 0; i < cells.size(); ++i)
            if (static_cast<int>(i) != wall) out += cells[i] + ",";
        out += "\n";
    }
    return out;
}

// The reference: the study run once, uninterrupted, without bed reuse, one job.
const std::string& reference() {
    static const std::string r = [] {
        const fs::path s = write_study("ref", study_text("reuse_beds = false\n"));
        std::string log;
        EXPECT_EQ(sh(exe() + " study " + s.string() + " -o " + (root() / "ref").string(), &log), 0) << log;
        return results_without_wall(root() / "ref");
    }();
    return r;
}

// Starts `rheodem study STUDY -o DIR -q` (output in DIR.log) in a process group of its own, so
// that kill_study_group() kills the study and its running case at once, as a lost node would.
// Returns the pid (-1 if fork failed).
pid_t start_study_group(const fs::path& study, const fs::path& dir) {
    const std::string cmd = exe() + " study " + study.string() + " -o " + dir.string() + " -q > " +
                            dir.string() + ".log 2>&1";
    return rheo::test::spawn_group(cmd);
}

// SIGKILL to the group; returns the wait status of the study's shell.
int kill_study_group(pid_t pid) {
    ::kill(-pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

}  // namespace

TEST(StudyFile, BadInputNamesTheFileKeyAndValue) {
    std::ofstream(root() / "base.toml") << kBase;
    auto expect_error = [](const std::string& name, const std::string& text, const std::string& what) {
        rheo::test::expect_study_error(root(), name, text, {what});
    };
    expect_error("unknown", study_text("replicate = 3\n"), "study.replicate");
    expect_error("nokey", "[study]\nbase_case = \"base.toml\"\n[[factors]]\nkey = \"pairs.particle-particle.frictio\"\n"
                          "levels = [0.1, 0.2]\n", "pairs.particle-particle.frictio");
    expect_error("range", "[study]\nbase_case = \"base.toml\"\n[[factors]]\nkey = \"pairs.particle-particle.friction\"\n"
                          "levels = [0.1, -0.2]\n", "friction");
    expect_error("nobase", "[study]\nbase_case = \"missing.toml\"\n", "missing.toml");
    expect_error("lhs", "[study]\nbase_case = \"base.toml\"\n[design]\nkind = \"latin-hypercube\"\npoints = 4\n"
                        "[[factors]]\nkey = \"pairs.particle-particle.friction\"\nmin = 0.3\nmax = 0.1\n", "min < max");
    expect_error("gen", "[study]\nbase_case = \"base.toml\"\n[design]\nkind = \"fractional-factorial\"\n"
                        "generators = [\"C=AD\"]\n[[factors]]\nkey = \"run.gravity\"\nlevels = [1, 2]\n", "not a number");
    // And through the command line: exit 2, nothing run.
    std::string bad = study_text();
    bad.replace(bad.find("replicates = 2"), 14, "replicates = 0");
    const fs::path p = write_study("cli_bad", bad);
    std::string log;
    EXPECT_EQ(sh(exe() + " study " + p.string() + " -o " + (root() / "cli_bad").string(), &log), 2) << log;
    EXPECT_NE(log.find("study.replicates"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(root() / "cli_bad" / "study.json"));
}

// A factor given twice, a level given twice and a fractional level of an integer key (a count,
// which the study used to round silently) are refused naming the file and the key.
TEST(StudyFile, RepeatedFactorsLevelsAndFractionalCountsAreRefused) {
    auto expect_error = [](const std::string& name, const std::string& text, const std::vector<std::string>& what) {
        rheo::test::expect_study_error(root(), name, text, what);
    };
    const std::string head = "[study]\nbase_case = \"base.toml\"\n";
    const std::string mu = "[[factors]]\nkey = \"pairs.particle-blade.friction\"\nlevels = [0.1, 0.5]\n";
    expect_error("twice", head + mu + mu, {"factors[1].key", "the same key as factors[0]"});
    expect_error("level_twice", head + "[[factors]]\nkey = \"pairs.particle-blade.friction\"\nlevels = [0.1, 0.5, 0.1]\n",
                 {"factors[0].levels", "level 0.1 is given twice"});
    expect_error("float_count", head + "[[factors]]\nkey = \"particles.fill.count\"\nlevels = [100, 150.5]\n",
                 {"factors[0].levels", "level 150.5", "integer key", "whole number"});
    expect_error("float_list", head + "[design]\nkind = \"list\"\n[[factors]]\nkey = \"particles.fill.count\"\n"
                                      "[[design.point]]\nvalues = [120.25]\n",
                 {"design.point[0].values", "120.25", "whole numbers"});
    // Whole numbers written as floats are levels of a count.
    const fs::path ok = write_study("whole", head + "[[factors]]\nkey = \"particles.fill.count\"\nlevels = [100, 150.0]\n");
    EXPECT_EQ(rheo::study::load_study(ok.string()).cases.size(), 2u);
}

TEST(StudyFile, CasesSeedsAndBedGroups) {
    const fs::path p = write_study("plan", study_text());
    const auto st = rheo::study::load_study(p.string());
    ASSERT_EQ(st.cases.size(), 4u);
    // Common seeds: replicate r has the same seed at every point; the blade friction does not
    // change the bed, so the two points of a replicate share one.
    EXPECT_EQ(st.cases[0].seed, st.cases[2].seed);
    EXPECT_NE(st.cases[0].seed, st.cases[1].seed);
    EXPECT_EQ(st.cases[0].bed_key, st.cases[2].bed_key);
    EXPECT_NE(st.cases[0].bed_key, st.cases[1].bed_key);
    EXPECT_EQ(st.cases[3].id, "p0001_r01");
    EXPECT_TRUE(rheo::study::bed_relevant_key("pairs.particle-particle.friction"));
    EXPECT_TRUE(rheo::study::bed_relevant_key("program.preset"));
    EXPECT_FALSE(rheo::study::bed_relevant_key("program.test_tip_speed"));
    EXPECT_FALSE(rheo::study::bed_relevant_key("pairs.particle-blade.friction"));
    // Cohesion is zero while a fill settles without cohesion (the default).
    EXPECT_FALSE(rheo::study::bed_relevant_key("pairs.particle-particle.cohesion_energy_density", false));
    EXPECT_TRUE(rheo::study::bed_relevant_key("pairs.particle-particle.cohesion_energy_density", true));
    EXPECT_FALSE(rheo::study::bed_relevant_key("pairs.particle-particle.surface_energy", false));
    EXPECT_TRUE(rheo::study::bed_relevant_key("pairs.particle-particle.surface_energy", true));
    // Per-point seeds differ between points.
    const auto pp = rheo::study::load_study(write_study("plan2", study_text("seeds = \"per-point\"\n")).string());
    EXPECT_NE(pp.cases[0].seed, pp.cases[2].seed);
    EXPECT_NE(pp.cases[0].bed_key, pp.cases[2].bed_key);
}

TEST(StudyRun, SharedBedsGiveTheResultsOfFullRuns) {
    const fs::path s = write_study("shared", study_text());
    const fs::path dir = root() / "shared";
    std::string log;
    ASSERT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --jobs 2", &log), 0) << log;
    // Two cases filled their bed, two started from it.
    int from_bed = 0;
    for (const auto& e : fs::directory_iterator(dir / "cases")) {
        const json st = json::parse(slurp(e.path() / "case_status.json"));
        EXPECT_EQ(st["status"], "complete");
        from_bed += !st["from_bed"].get<std::string>().empty();
    }
    EXPECT_EQ(from_bed, 2);
    EXPECT_EQ(results_without_wall(dir), reference());
    const json r = json::parse(slurp(dir / "results.json"));
    ASSERT_EQ(r["rows"].size(), 4u);
    EXPECT_GT(r["rows"][0]["responses"]["flow_energy_mJ"].get<double>(), 0.0);
    // The same directory again without --resume is refused; with --resume nothing reruns.
    EXPECT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string(), &log), 2) << log;
    EXPECT_NE(log.find("--resume"), std::string::npos) << log;
    const std::string before = slurp(dir / "cases" / "p0000_r00" / "manifest.json");
    EXPECT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --resume", &log), 0) << log;
    EXPECT_EQ(slurp(dir / "cases" / "p0000_r00" / "manifest.json"), before);
}

TEST(StudyRun, ResumeAfterKillLosesAndDuplicatesNothing) {
    const fs::path s = write_study("killed", study_text("reuse_beds = false\n"));
    const fs::path dir = root() / "killed";
    const pid_t pid = start_study_group(s, dir);
    ASSERT_GE(pid, 0);
    // Kill the whole process group (the study and its running case) once the first case ended.
    const auto t0 = std::chrono::steady_clock::now();
    while (!fs::exists(dir / "cases" / "p0000_r00" / "case_status.json") &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(300))
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the next case is running
    const int status = kill_study_group(pid);
    ASSERT_TRUE(WIFSIGNALED(status) || WIFEXITED(status));
    // What finished before the kill.
    std::map<std::string, std::string> finished;
    for (const auto& e : fs::directory_iterator(dir / "cases"))
        if (fs::exists(e.path() / "case_status.json"))
            finished[e.path().filename().string()] = slurp(e.path() / "manifest.json");
    ASSERT_GE(finished.size(), 1u);
    ASSERT_LT(finished.size(), 4u) << "the study ended before it was killed; nothing to resume";
    std::string log;
    ASSERT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --resume", &log), 0) << log;
    // Finished cases were not run again (their manifests, with start times, are unchanged) ...
    for (const auto& [id, manifest] : finished)
        EXPECT_EQ(slurp(dir / "cases" / id / "manifest.json"), manifest) << id;
    // ... the others ran exactly once more, and the results are those of the uninterrupted study.
    EXPECT_EQ(log.find("p0000_r00"), std::string::npos) << log;
    EXPECT_EQ(results_without_wall(dir), reference());
}

// A study killed while a case runs continues that case from its checkpoint instead of from the
// start; a checkpoint left by another case is not used. Either way the results are those of the
// uninterrupted study (a checkpoint changes no bit).
TEST(StudyRun, ResumeContinuesAnInterruptedCaseFromItsCheckpoint) {
    // The tiny base with a checkpoint every 10 ms of simulated time (a case simulates about 1 s).
    std::ofstream(root() / "base_ckpt.toml") << kBase << "[output]\ncheckpoint_interval = 0.01\n";
    std::string text = study_text("reuse_beds = false\n");
    text.replace(text.find("base.toml"), 9, "base_ckpt.toml");
    const fs::path s = write_study("ckpt", text);
    const fs::path dir = root() / "ckpt";
    const pid_t pid = start_study_group(s, dir);
    ASSERT_GE(pid, 0);
    // Kill the study and its case (SIGKILL: no last checkpoint) as soon as a running case has
    // written its first checkpoint, about 1 % into it.
    const std::vector<std::string> ids = {"p0000_r00", "p0000_r01", "p0001_r00", "p0001_r01"};
    std::string running;
    const auto t0 = std::chrono::steady_clock::now();
    while (running.empty() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(300)) {
        for (const auto& id : ids)
            if (fs::exists(dir / "cases" / id / "checkpoint.ckpt") &&
                !fs::exists(dir / "cases" / id / "case_status.json"))
                running = id;
        if (running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    kill_study_group(pid);
    ASSERT_FALSE(running.empty()) << "no checkpoint appeared";
    ASSERT_FALSE(fs::exists(dir / "cases" / running / "case_status.json")) << "the case ended before the kill";
    // A case that never started gets that case's run directory (manifest and checkpoint): it is
    // another case's run, so it must start afresh.
    std::string other;
    for (const auto& id : ids)
        if (!fs::exists(dir / "cases" / id)) other = id;
    ASSERT_FALSE(other.empty());
    fs::create_directories(dir / "cases" / other);
    for (const char* f : {"manifest.json", "checkpoint.ckpt"})
        fs::copy_file(dir / "cases" / running / f, dir / "cases" / other / f);

    std::string log;
    ASSERT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --resume", &log), 0) << log;
    EXPECT_NE(log.find(running + " complete"), std::string::npos) << log;
    EXPECT_NE(log.find("resumed from its checkpoint"), std::string::npos) << log;
    EXPECT_NE(log.find(other + " complete"), std::string::npos) << log;
    EXPECT_NE(log.find("restarted: "), std::string::npos) << log;
    const json resumed = json::parse(slurp(dir / "cases" / running / "manifest.json"));
    ASSERT_TRUE(resumed.contains("resumes")) << running;
    EXPECT_EQ(resumed["resumes"].size(), 1u);
    const json fresh = json::parse(slurp(dir / "cases" / other / "manifest.json"));
    EXPECT_FALSE(fresh.contains("resumes")) << other;
    EXPECT_EQ(results_without_wall(dir), reference());
}

// A case whose run completed but whose status was never written (the study was killed in
// between) is recorded on --resume, not run again; a complete run of another case in its
// directory, or a run of another value of a key, is not taken for it; a key added since the run
// (absent from its manifest) is no difference.
TEST(StudyRun, ResumeRecordsACompleteRunWithoutItsStatus) {
    reference();
    const fs::path dir = root() / "unrecorded";
    fs::copy(root() / "ref", dir, fs::copy_options::recursive);
    const fs::path s = root() / "ref.toml";  // the study the copied directory was run from
    const fs::path done = dir / "cases" / "p0000_r00", foreign = dir / "cases" / "p0001_r01";
    fs::remove(done / "case_status.json");
    // A run made before a key existed (run.simd, added later) lacks it: still the same case.
    json old_run = json::parse(slurp(done / "manifest.json"));
    ASSERT_TRUE(old_run["config"]["run"].contains("simd"));
    old_run["config"]["run"].erase("simd");
    std::ofstream(done / "manifest.json") << old_run.dump(2) << "\n";
    const std::string done_manifest = slurp(done / "manifest.json");
    // p0000_r01 ran another value of a key (as after an edit of the base case): run again.
    const fs::path edited = dir / "cases" / "p0000_r01";
    fs::remove(edited / "case_status.json");
    json edited_run = json::parse(slurp(edited / "manifest.json"));
    edited_run["config"]["run"]["rayleigh_fraction"] = 0.2;
    std::ofstream(edited / "manifest.json") << edited_run.dump(2) << "\n";
    // p0001_r01 holds p0001_r00's complete run (another seed): it must run afresh.
    fs::remove_all(foreign);
    fs::copy(dir / "cases" / "p0001_r00", foreign, fs::copy_options::recursive);
    fs::remove(foreign / "case_status.json");
    std::string log;
    ASSERT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --resume", &log), 0) << log;
    EXPECT_NE(log.find("p0000_r00 complete"), std::string::npos) << log;
    EXPECT_NE(log.find("recorded, not rerun"), std::string::npos) << log;
    EXPECT_EQ(slurp(done / "manifest.json"), done_manifest);  // not run again
    EXPECT_EQ(json::parse(slurp(edited / "manifest.json"))["config"]["run"]["rayleigh_fraction"], 0.25);
    const std::size_t line = log.find("p0000_r01 complete");
    ASSERT_NE(line, std::string::npos) << log;
    EXPECT_EQ(log.substr(line, log.find('\n', line) - line).find("recorded"), std::string::npos) << log;
    EXPECT_NE(log.find("p0001_r01 complete"), std::string::npos) << log;
    const json rerun = json::parse(slurp(foreign / "manifest.json"));
    const json own = json::parse(slurp(root() / "ref" / "cases" / "p0001_r01" / "manifest.json"));
    EXPECT_EQ(rerun["overrides"], own["overrides"]);
    EXPECT_EQ(results_without_wall(dir), reference());
}

TEST(StudyRun, ShardsTogetherGiveTheWholeStudy) {
    const fs::path s = write_study("sharded", study_text("reuse_beds = false\n"));
    const fs::path dir = root() / "sharded";
    std::string log;
    int rc[2] = {-1, -1};
    std::thread t([&] { rc[1] = std::system((exe() + " study " + s.string() + " -o " + dir.string() +
                                             " --shard 1/2 -q > /dev/null 2>&1").c_str()); });
    rc[0] = sh(exe() + " study " + s.string() + " -o " + dir.string() + " --shard 0/2", &log);
    t.join();
    EXPECT_EQ(rc[0], 0) << log;
    EXPECT_EQ(WEXITSTATUS(rc[1]), 0);
    ASSERT_EQ(sh(exe() + " analyze " + dir.string(), &log), 0) << log;  // collects every shard
    EXPECT_EQ(results_without_wall(dir), reference());
    EXPECT_EQ(sh(exe() + " study " + s.string() + " -o " + dir.string() + " --shard 2/2", &log), 2);
}

TEST(StudyRun, TwoRankMpiStudyMatchesTheLocalRun) {
    const std::string mpirun = RHEO_MPIEXEC;
    if (mpirun.empty() || mpirun.find("NOTFOUND") != std::string::npos) GTEST_SKIP() << "built without MPI";
    const fs::path s = write_study("mpi", study_text());
    const fs::path dir = root() / "mpi";
    std::string log;
    ASSERT_EQ(sh("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_plm_rsh_agent= " + mpirun +
                     " --allow-run-as-root --oversubscribe -np 2 " + exe() + " study " + s.string() + " -o " +
                     dir.string(),
                 &log),
              0)
        << log;
    EXPECT_NE(log.find("2 MPI ranks"), std::string::npos) << log;
    EXPECT_NE(log.find("[rank 1]"), std::string::npos) << log;  // rank 1 ran cases
    EXPECT_EQ(results_without_wall(dir), reference());
}

// analyze works from the directory's plan alone: the plan read back is the plan (every key of
// study.json), and a copy whose study file is gone (an archive, an edited or deleted study
// file) gives the same analysis as the original.
TEST(StudyRun, AnalyzeReadsTheDirectoryNotTheStudyFile) {
    reference();
    const auto st = rheo::study::load_study((root() / "ref.toml").string());
    const auto plan = rheo::study::plan_json(st);
    const auto back = rheo::study::study_from_plan(json::parse(plan.dump()), "study.json");
    EXPECT_EQ(rheo::study::plan_json(back), plan);
    EXPECT_EQ(back.points, st.points);
    const fs::path dir = root() / "archived";
    fs::copy(root() / "ref", dir, fs::copy_options::recursive);
    json j = json::parse(slurp(dir / "study.json"));
    j["study_file"] = (root() / "no-such-study.toml").string();
    std::ofstream(dir / "study.json") << j.dump(2) << "\n";
    std::string log;
    ASSERT_EQ(sh(exe() + " analyze " + (root() / "ref").string(), &log), 0) << log;
    ASSERT_EQ(sh(exe() + " analyze " + dir.string(), &log), 0) << log;
    EXPECT_EQ(slurp(dir / "analysis" / "analysis.json"), slurp(root() / "ref" / "analysis" / "analysis.json"));
    EXPECT_EQ(slurp(dir / "results.csv"), slurp(root() / "ref" / "results.csv"));
    std::ofstream(dir / "study.json") << "{\"study\": 1}\n";
    EXPECT_EQ(sh(exe() + " analyze " + dir.string(), &log), 2);
    EXPECT_NE(log.find("study.json"), std::string::npos) << log;
}

TEST(StudyRun, AnalyzeAndReport) {
    const fs::path dir = root() / "ref";
    reference();
    std::string log;
    ASSERT_EQ(sh(exe() + " analyze " + dir.string(), &log), 0) << log;
    for (const char* f : {"point_stats.csv", "level_means.csv", "effects.csv", "surface.csv", "pca_variance.csv",
                          "pca_loadings.csv", "pca_scores.csv", "analysis.md", "analysis.json"})
        EXPECT_TRUE(fs::exists(dir / "analysis" / f)) << f;
    // The effect is the difference of the two level means (two levels, equal replicates).
    rheo::test::expect_mu_blade_effect(dir);
    if (sh("/usr/bin/python3 -c 'import matplotlib, numpy'") != 0) GTEST_SKIP() << "no matplotlib";
    ASSERT_EQ(sh(exe() + " report " + dir.string(), &log), 0) << log;
    for (const char* f : {"study_curves", "response_vs_factors", "main_effects", "pareto_effects", "pca_biplot"}) {
        EXPECT_TRUE(fs::exists(dir / "report" / (std::string(f) + ".png"))) << f;
        EXPECT_TRUE(fs::exists(dir / "report" / (std::string(f) + ".svg"))) << f;
    }
    const fs::path run = dir / "cases" / "p0000_r00";
    ASSERT_EQ(sh(exe() + " report " + run.string(), &log), 0) << log;
    EXPECT_TRUE(fs::exists(run / "report" / "run_curves.png"));
    EXPECT_TRUE(fs::exists(run / "report" / "energy_per_test.svg"));
    // Missing matplotlib: exit 2 and a clear message.
    EXPECT_EQ(sh("RHEO_PYTHON=/bin/false " + exe() + " report " + run.string(), &log), 2);
    EXPECT_NE(log.find("python3-matplotlib"), std::string::npos) << log;
}

TEST(StudyFile, EveryDesignKindBuildsItsPoints) {
    auto load = [](const std::string& name, const std::string& design, const std::string& factors) {
        return rheo::study::load_study(
            write_study(name, "[study]\nbase_case = \"base.toml\"\n[design]\n" + design + factors).string());
    };
    const std::string two = "[[factors]]\nkey = \"pairs.particle-particle.friction\"\nlevels = [0.1, 0.5]\nmin = 0.1\n"
                            "max = 0.5\n[[factors]]\nkey = \"pairs.particle-particle.restitution\"\nlevels = [0.5, 0.9]\n"
                            "min = 0.5\nmax = 0.9\n";
    const auto oat = load("oat", "kind = \"one-at-a-time\"\n", two);
    ASSERT_EQ(oat.points.size(), 5u);  // the base (0.05, 0.85: the base case's values), 2 + 2 levels
    EXPECT_EQ(oat.points[0], (std::vector<double>{0.05, 0.85}));
    EXPECT_EQ(load("ff", "kind = \"full-factorial\"\n", two).cases.size(), 4u);
    const auto lhs = load("lhs", "kind = \"latin-hypercube\"\npoints = 5\n", two);
    ASSERT_EQ(lhs.points.size(), 5u);
    for (const auto& p : lhs.points) {
        EXPECT_GE(p[0], 0.1);
        EXPECT_LT(p[0], 0.5);
    }
    const auto sob = load("sob", "kind = \"sobol\"\npoints = 8\n", two);
    EXPECT_NEAR(sob.points[1][0], 0.3, 1e-15);  // the Sobol point (1/2, 1/2)
    EXPECT_NEAR(sob.points[1][1], 0.7, 1e-15);
    EXPECT_EQ(load("hal", "kind = \"halton\"\npoints = 2\n", two).points.size(), 2u);
    const auto list = load("list", "kind = \"list\"\n[[design.point]]\nvalues = [0.2, 0.6]\n", two);
    ASSERT_EQ(list.points.size(), 1u);
    EXPECT_NE(list.cases[0].overrides[0].find("friction=0.2"), std::string::npos);
    const auto frac = load("frac", "kind = \"fractional-factorial\"\ngenerators = [\"C=AB\"]\n",
                           two + "[[factors]]\nkey = \"pairs.particle-vessel.friction\"\nlevels = [0.1, 0.4]\n");
    EXPECT_EQ(frac.points.size(), 4u);
    EXPECT_EQ(frac.resolution, 3);
}
