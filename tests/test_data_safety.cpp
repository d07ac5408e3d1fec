// test_data_safety.cpp: the command line against the ways a user loses a result (docs/reliability.md
// "Run directories", "I/O errors", "Input paths", "Signals", "Memory"): an existing directory is
// never overwritten without --overwrite, which removes only rheodem's files; two processes never
// share a run directory; a failed write names its file and reason (exit 4) and leaves the
// manifest "failed" and no temporary; a case path that is a FIFO or a directory is refused; a
// signal ends every phase promptly; a case too large for the memory is refused at once; a
// checkpoint streamed to its file holds the bytes of the in-memory encoding.
#include <gtest/gtest.h>

#include <omp.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "core/memory.h"
#include "io/checkpoint.h"
#include "model/model.h"
#include "state/state.h"
#include "state/state_estimate.h"
#include "state/state_memory.h"
#include "support/files.h"
#include "support/settling_case.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("safety"); }

int cli(const std::string& args, std::string* out = nullptr) {
    return rheo::test::shell(std::string(RHEODEM_EXE) + " " + args, root() / "last.log", out);
}

// The settling case with a series row every 0.5 ms.
const std::string kCase = std::string(rheo::test::kSettlingCase) + "[output]\nseries_interval = 0.0005\n";

fs::path write_case(const std::string& name, const std::string& extra = "") {
    const fs::path p = root() / (name + ".toml");
    std::ofstream(p) << kCase << extra;
    return p;
}

std::string run_args(const fs::path& c, const fs::path& dir) { return "run " + c.string() + " -o " + dir.string() + " -q"; }

// The same, killed after 10 s (a reader blocked on a FIFO would never return).
int cli_limited(const std::string& args, std::string* out = nullptr) {
    return rheo::test::shell("timeout -s KILL 10 " + std::string(RHEODEM_EXE) + " " + args, root() / "last.log", out);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

using rheo::test::spawn_cli;
using rheo::test::wait_exit;
pid_t spawn(const std::string& args, const fs::path& log) { return spawn_cli(args, log); }

bool wait_for_file(const fs::path& p, double seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    while (!fs::exists(p)) {
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > seconds) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
}

}  // namespace

// ---- run directories

TEST(RunDirectory, ANonEmptyDirectoryIsRefusedAndLeftAsItWas) {
    const fs::path c = write_case("nonempty");
    const fs::path d = root() / "nonempty";
    fs::create_directories(d);
    std::ofstream(d / "series.csv") << "my own measurements\n";
    std::string out;
    EXPECT_EQ(cli(run_args(c, d), &out), 2) << out;
    EXPECT_TRUE(contains(out, d.string())) << out;
    EXPECT_TRUE(contains(out, "--overwrite")) << out;
    EXPECT_EQ(slurp(d / "series.csv"), "my own measurements\n");
    // Not a rheodem run directory: --overwrite does not touch the user's series.csv either.
    EXPECT_EQ(cli(run_args(c, d) + " --overwrite", &out), 2) << out;
    EXPECT_TRUE(contains(out, "not a rheodem run directory")) << out;
    EXPECT_EQ(slurp(d / "series.csv"), "my own measurements\n");
    EXPECT_FALSE(fs::exists(d / "manifest.json"));
}

TEST(RunDirectory, AnEarlierRunIsReplacedOnlyWithOverwriteWhichRemovesOnlyItsFiles) {
    const fs::path d = root() / "again";
    const fs::path first = write_case("again_vtk", "vtk_interval = 0.01\ncheckpoint_interval = 0.01\n");
    std::string out;
    ASSERT_EQ(cli(run_args(first, d), &out), 0) << out;
    ASSERT_TRUE(fs::exists(d / "vtk" / "particles_000001.vtp"));
    ASSERT_TRUE(fs::exists(d / "checkpoint.ckpt"));
    std::ofstream(d / "notes.txt") << "keep me\n";
    std::ofstream(d / "traverse_07.csv") << "a traverse of a longer program\n";
    std::ofstream(d / "failure_snapshot.vtp") << "an earlier failure\n";
    const std::string old_manifest = slurp(d / "manifest.json");

    // Without --overwrite: refused, the earlier run untouched.
    const fs::path second = write_case("again_plain");
    EXPECT_EQ(cli(run_args(second, d), &out), 2) << out;
    EXPECT_TRUE(contains(out, "holds a run")) << out;
    EXPECT_EQ(slurp(d / "manifest.json"), old_manifest);
    // Bad input with --overwrite: refused before anything is removed.
    EXPECT_EQ(cli(run_args(second, d) + " --overwrite --set run.dt=-1", &out), 2) << out;
    EXPECT_EQ(slurp(d / "manifest.json"), old_manifest);
    EXPECT_TRUE(fs::exists(d / "vtk" / "particles_000001.vtp"));

    ASSERT_EQ(cli(run_args(second, d) + " --overwrite", &out), 0) << out;
    EXPECT_TRUE(contains(out, "notes.txt")) << "the file left in place is named: " << out;
    EXPECT_EQ(slurp(d / "notes.txt"), "keep me\n");
    EXPECT_FALSE(fs::exists(d / "vtk")) << "the earlier run's frames are gone";
    EXPECT_FALSE(fs::exists(d / "particles.pvd"));
    EXPECT_FALSE(fs::exists(d / "traverse_07.csv"));
    EXPECT_FALSE(fs::exists(d / "failure_snapshot.vtp"));
    EXPECT_FALSE(fs::exists(d / "checkpoint.ckpt")) << "no checkpoint of another run may stay";
    EXPECT_EQ(json::parse(slurp(d / "manifest.json"))["status"], "complete");
    EXPECT_EQ(json::parse(slurp(d / "manifest.json"))["case_file"], fs::absolute(second).string());
    // The lock file is the only name the run adds beyond docs/outputs.md.
    EXPECT_TRUE(fs::exists(d / ".rheodem.lock"));
}

TEST(RunDirectory, OverwriteAndResumeDoNotGoTogether) {
    std::string out;
    EXPECT_EQ(cli("run --resume " + (root() / "x").string() + " --overwrite", &out), 2) << out;
}

TEST(RunDirectory, ASecondProcessOnARunningDirectoryIsRefusedWithTheHoldersPid) {
    const fs::path c = write_case("locked");
    const fs::path d = root() / "locked";
    const pid_t first = spawn(run_args(c, d) + " --set run.duration=100 --set output.checkpoint_wall_interval=0.5",
                              root() / "locked_first.log");
    ASSERT_TRUE(wait_for_file(d / "checkpoint.ckpt", 60)) << slurp(root() / "locked_first.log");
    std::string out;
    EXPECT_EQ(cli("run --resume " + d.string() + " -q", &out), 2) << out;
    EXPECT_TRUE(contains(out, "pid " + std::to_string(first))) << out;
    EXPECT_EQ(cli(run_args(c, d) + " --overwrite", &out), 2) << out;
    EXPECT_TRUE(contains(out, "pid " + std::to_string(first))) << out;
    EXPECT_EQ(json::parse(slurp(d / "manifest.json"))["status"], "running") << "the first run is untouched";
    ::kill(first, SIGTERM);
    EXPECT_EQ(wait_exit(first), 130);
    EXPECT_EQ(json::parse(slurp(d / "manifest.json"))["status"], "interrupted");
    // Free again: the resume is accepted (and stopped at once).
    const pid_t again = spawn("run --resume " + d.string() + " -q", root() / "locked_again.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ::kill(again, SIGTERM);
    EXPECT_EQ(wait_exit(again), 130) << slurp(root() / "locked_again.log");
}

// ---- I/O errors: writes fail with EFBIG past a file size limit (SIGXFSZ ignored), as on a full disk.

TEST(IoError, AFailedWriteNamesTheFileAndReasonExitsFourAndMarksTheManifest) {
    const fs::path c = write_case("efbig", "checkpoint_interval = 0.01\n");
    const fs::path d = root() / "efbig";
    std::string out;
    // 16 KiB: the manifest (~6 KiB) fits; series.csv (40 rows a ms) and the checkpoint do not.
    const int rc = rheo::test::shell("bash -c 'ulimit -f 16; trap \"\" XFSZ; exec " + std::string(RHEODEM_EXE) +
                                         " " + run_args(c, d) + " --set run.duration=0.2'",
                                     root() / "efbig.log", &out);
    EXPECT_EQ(rc, 4) << out;
    EXPECT_TRUE(contains(out, "File too large")) << "the system's reason: " << out;
    EXPECT_TRUE(contains(out, d.string())) << "the file: " << out;
    const json m = json::parse(slurp(d / "manifest.json"));
    EXPECT_EQ(m["status"], "failed");
    EXPECT_TRUE(contains(m.value("failure", ""), "File too large")) << m.dump();
    EXPECT_FALSE(fs::exists(d / "summary.json"));
    for (const auto& e : fs::directory_iterator(d)) {
        const std::string name = e.path().filename().string();
        EXPECT_FALSE(contains(name, ".tmp.")) << name;
        EXPECT_NE(name, "checkpoint.ckpt.tmp");
        if (!fs::exists(d / "checkpoint.ckpt")) {
            EXPECT_FALSE(contains(name, ".tmp")) << name;
        }
    }
}

// A write that fails after a checkpoint leaves the run resumable: once there is room, --resume
// finishes it with the outputs of an uninterrupted run.
TEST(IoError, ARunStoppedByAFailedWriteAfterACheckpointResumesToTheUninterruptedResult) {
    const fs::path c = write_case("efbig_resume", "checkpoint_interval = 0.01\n");
    const std::string every_step = " --set output.series_interval=1e-5 --set run.duration=0.1";
    std::string out;
    ASSERT_EQ(cli(run_args(c, root() / "efbig_ref") + every_step, &out), 0) << out;
    ASSERT_GT(fs::file_size(root() / "efbig_ref" / "series.csv"), 300000u) << "the limit must be reached";
    const fs::path d = root() / "efbig_resume";
    const int rc = rheo::test::shell("bash -c 'ulimit -f 256; trap \"\" XFSZ; exec " + std::string(RHEODEM_EXE) +
                                         " " + run_args(c, d) + every_step + "'",
                                     root() / "efbig_resume.log", &out);
    ASSERT_EQ(rc, 4) << out;
    EXPECT_TRUE(contains(out, "series.csv.tmp: File too large")) << out;
    EXPECT_TRUE(contains(out, "--resume")) << out;
    EXPECT_EQ(json::parse(slurp(d / "manifest.json"))["status"], "failed");
    ASSERT_TRUE(fs::exists(d / "checkpoint.ckpt"));
    ASSERT_EQ(cli("run --resume " + d.string() + " -q", &out), 0) << out;
    EXPECT_EQ(slurp(d / "series.csv"), slurp(root() / "efbig_ref" / "series.csv"));
    EXPECT_EQ(json::parse(slurp(d / "manifest.json"))["status"], "complete");
}

// ---- input paths must be regular files

TEST(InputPath, AFifoOrADirectoryIsRefusedWithoutBlocking) {
    const fs::path fifo = root() / "case.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    std::string out;
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(cli_limited("validate " + fifo.string(), &out), 2) << out;
    EXPECT_TRUE(contains(out, "FIFO")) << out;
    EXPECT_EQ(cli_limited(run_args(fifo, root() / "fifo_run"), &out), 2) << out;
    EXPECT_FALSE(fs::exists(root() / "fifo_run"));
    EXPECT_EQ(cli_limited("validate " + root().string(), &out), 2) << out;
    EXPECT_TRUE(contains(out, "a directory")) << out;
    // --from-bed, a particle file named in the case, a study file.
    EXPECT_EQ(cli_limited("validate " + write_case("fifo_bed").string() + " --from-bed " + fifo.string(), &out), 2) << out;
    EXPECT_TRUE(contains(out, "FIFO")) << out;
    std::ofstream(root() / "fifo_files.toml") << "[run]\ndt = 1e-5\nduration = 0.01\n[[particles.files]]\npath = \""
                                              << fifo.string() << "\"\n";
    EXPECT_EQ(cli_limited("validate " + (root() / "fifo_files.toml").string(), &out), 2) << out;
    EXPECT_TRUE(contains(out, "FIFO")) << out;
    EXPECT_EQ(cli_limited("study " + fifo.string() + " --dry-run", &out), 2) << out;
    EXPECT_TRUE(contains(out, "FIFO")) << out;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
}

// ---- signals in every phase

TEST(Signals, SigtermDuringASlowCompileEndsTheProcessAtOnce) {
    // 20000 spheres of 2 mm that cannot fit in a 1 cm box, 1e7 attempts for the first that does not
    // fit: seconds of placement (1e6 took under 0.7 s on a quiet machine).
    std::ofstream(root() / "slow.toml") << "[run]\ndt = 1e-5\nduration = 0.01\n[particles.random]\nregion = \"box\"\n"
                                           "min = [0, 0, 0]\nmax = [0.01, 0.01, 0.01]\ncount = 20000\n"
                                           "diameter = 0.002\nmax_attempts = 10000000\n";
    for (const std::string& cmd : {std::string("validate ") + (root() / "slow.toml").string(),
                                   run_args(root() / "slow.toml", root() / "slow_run")}) {
        const pid_t pid = spawn(cmd, root() / "slow.log");
        std::this_thread::sleep_for(std::chrono::milliseconds(700));
        ::kill(pid, SIGTERM);
        // Ended within 2 s (before the fix it went on placing for minutes: killed here, failed).
        int status = 0;
        pid_t done = 0;
        for (int k = 0; k < 100 && done == 0; ++k) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            done = ::waitpid(pid, &status, WNOHANG);
        }
        if (done == 0) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            ADD_FAILURE() << cmd << ": still running 2 s after SIGTERM";
            continue;
        }
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << cmd << ": " << slurp(root() / "slow.log");
    }
    EXPECT_FALSE(fs::exists(root() / "slow_run")) << "nothing written before the run directory";
}

// ---- memory

TEST(Memory, ACaseTooLargeForTheMemoryIsRefusedAtOnceWithTheEstimate) {
    std::string out;
    // 1e8 spheres: refused from the case's counts, before they are placed.
    std::ofstream(root() / "huge.toml") << "[run]\nduration = 0.01\n[vessel]\npreset = \"ft4-50mm\"\n"
                                           "[particles.fill]\ncount = 100000000\ndiameter = 0.0001\n";
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(cli(run_args(root() / "huge.toml", root() / "huge_run") + " --max-memory 16GiB", &out), 2) << out;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
    EXPECT_TRUE(contains(out, "estimated memory")) << out;
    EXPECT_TRUE(contains(out, "--max-memory")) << out;
    EXPECT_FALSE(fs::exists(root() / "huge_run"));
    EXPECT_EQ(cli("validate " + (root() / "huge.toml").string() + " --max-memory 16GiB", &out), 2) << out;
    // A small case under a tiny limit: refused after compile, no directory; validate prints the estimate.
    const fs::path c = write_case("small_mem");
    EXPECT_EQ(cli(run_args(c, root() / "small_mem") + " --max-memory 100KiB", &out), 2) << out;
    EXPECT_TRUE(contains(out, "estimated memory")) << out;
    EXPECT_FALSE(fs::exists(root() / "small_mem"));
    EXPECT_EQ(cli(run_args(c, root() / "small_mem") + " --max-memory lots", &out), 2) << out;
    EXPECT_EQ(cli("validate " + c.string(), &out), 0) << out;
    EXPECT_TRUE(contains(out, "estimated memory")) << out;
    EXPECT_TRUE(contains(out, "available")) << out;
}

TEST(Memory, ByteCountsAsUsersWriteThem) {
    EXPECT_EQ(rheo::parse_bytes("123", "x"), 123u);
    EXPECT_EQ(rheo::parse_bytes("64GiB", "x"), 64ull << 30);
    EXPECT_EQ(rheo::parse_bytes("1.5 GB", "x"), 1500000000ull);
    EXPECT_EQ(rheo::parse_bytes("512mib", "x"), 512ull << 20);
    EXPECT_THROW(rheo::parse_bytes("-1GB", "x"), rheo::InputError);
    EXPECT_THROW(rheo::parse_bytes("12 parsecs", "x"), rheo::InputError);
    EXPECT_GT(rheo::available_memory_bytes(), 0u);
}

// The estimate is what make_state allocates, for plain spheres, walls, clumps and a mesh blade.
TEST(Memory, StateEstimateMatchesTheStateMakeStateBuilds) {
    const std::string cases[] = {
        std::string(kCase) + "[particles]\n",
        R"([run]
dt = 1e-5
duration = 0.01
[vessel]
preset = "ft4-25mm"
[particles.fill]
count = 1500
diameter = 0.0015
[program]
preset = "paper"
)",
        R"([run]
dt = 1e-6
duration = 0.001
[particles.random]
region = "box"
min = [0, 0, 0]
max = [0.05, 0.05, 0.05]
count = 1200
diameter = 0.002
shape = "tetrahedron"
)",
    };
    for (const std::string& text : cases) {
        const rheo::LoadedConfig lc = rheo::load_config_string(text, "estimate.toml", {}, false);
        const rheo::CompiledCase cc = rheo::compile(lc.config);
        const rheo::State s = rheo::make_state(cc.model, cc.particles);
        const double est = rheo::estimate_state_bytes(rheo::state_counts(cc.model, cc.particles, omp_get_max_threads()));
        // state_bytes leaves out the spatial sort's scratch, which make_state allocates too.
        const double got = static_cast<double>(rheo::state_bytes(s) + s.sort.key.capacity() * 8 +
                                                (s.sort.order.capacity() + s.sort.inv.capacity()) * 4 +
                                                s.sort.block.capacity());
        EXPECT_NEAR(est / got, 1.0, 0.02) << text << "\nestimate " << est << " state " << got;
    }
}

// ---- checkpoints are streamed: the file is the in-memory encoding, byte for byte

TEST(Checkpoint, StreamedFileHoldsTheBytesOfTheEncoding) {
    std::ofstream(root() / "stream.toml") << kCase;
    const rheo::LoadedConfig lc = rheo::load_config_file((root() / "stream.toml").string(), {}, false);
    const rheo::CompiledCase cc = rheo::compile(lc.config);
    const rheo::State s = rheo::make_state(cc.model, cc.particles);
    rheo::ByteWriter driver;
    driver("run.k", std::int64_t{7});
    driver("big", std::vector<double>(300000, 1.25));  // > one streaming chunk
    const fs::path p = root() / "stream.ckpt";
    rheo::write_checkpoint(p.string(), 42, "run", s, driver);
    EXPECT_EQ(slurp(p), rheo::encode_checkpoint(42, "run", s, driver));
    EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
    const rheo::Checkpoint back = rheo::read_checkpoint(p.string());
    EXPECT_EQ(back.case_hash, 42u);
    EXPECT_EQ(back.driver, driver.bytes());
}

// ---- study directories

TEST(StudyDirectory, RefusedWhenNotEmptyReplacedOnlyWithOverwriteAndLocked) {
    const fs::path dir = root() / "study";
    const fs::path s = rheo::test::write_tiny_study(
        root(), "safety_study",
        "[study]\nbase_case = \"base.toml\"\nmaster_seed = 5\n[design]\nkind = \"full-factorial\"\n"
        "[[factors]]\nkey = \"pairs.particle-blade.friction\"\nlevels = [0.3]\n");
    std::string out;
    fs::create_directories(dir);
    std::ofstream(dir / "results.csv") << "someone else's results\n";
    EXPECT_EQ(cli("study " + s.string() + " -o " + dir.string() + " -q", &out), 2) << out;
    EXPECT_TRUE(contains(out, "not a study directory")) << out;
    EXPECT_EQ(slurp(dir / "results.csv"), "someone else's results\n");
    fs::remove(dir / "results.csv");
    std::ofstream(dir / "notes.txt") << "mine\n";
    EXPECT_EQ(cli("study " + s.string() + " -o " + dir.string() + " -q", &out), 2) << out;
    ASSERT_EQ(cli("study " + s.string() + " -o " + dir.string() + " -q --overwrite", &out), 0) << out;
    ASSERT_TRUE(fs::exists(dir / "study.json"));
    // The same study again: --resume (nothing to do) or --overwrite (run again), never silently.
    EXPECT_EQ(cli("study " + s.string() + " -o " + dir.string() + " -q", &out), 2) << out;
    EXPECT_TRUE(contains(out, "--overwrite")) << out;
    EXPECT_EQ(cli("study " + s.string() + " -o " + dir.string() + " -q --resume", &out), 0) << out;
    const std::string id = json::parse(slurp(dir / "study.json"))["cases"][0]["id"];
    std::ofstream(dir / "cases" / id / "my_plot.png") << "x";
    const auto case_dirs = [&] {
        int n = 0;
        for (const auto& e : fs::directory_iterator(dir / "cases")) n += e.is_directory();
        return n;
    };
    const int cases = case_dirs();
    ASSERT_EQ(cli("study " + s.string() + " -o " + dir.string() + " -q --overwrite", &out), 0) << out;
    EXPECT_EQ(case_dirs(), cases);
    EXPECT_EQ(slurp(dir / "notes.txt"), "mine\n");
    EXPECT_TRUE(fs::exists(dir / "cases" / id / "my_plot.png")) << out;
    EXPECT_TRUE(fs::exists(dir / "cases" / id / "summary.json")) << "the case ran again";
    EXPECT_EQ(cli("study " + s.string() + " -o " + dir.string() + " -q --overwrite --resume", &out), 2) << out;
    // --max-memory reaches every case's run: under 100 KiB the case is refused (exit 2, "error").
    const fs::path small = root() / "study_small";
    EXPECT_EQ(cli("study " + s.string() + " -o " + small.string() + " -q --max-memory 100KiB", &out), 3) << out;
    EXPECT_TRUE(contains(slurp(small / "cases" / id / "log.txt"), "estimated memory"));
    EXPECT_EQ(cli("study " + s.string() + " -o " + small.string() + " -q --overwrite --max-memory x", &out), 2) << out;
    // Locked while it runs: a second study on the directory is refused with the first's pid.
    const fs::path slow = rheo::test::write_tiny_study(
        root(), "safety_slow",
        "[study]\nbase_case = \"base.toml\"\nmaster_seed = 5\n"
        "set = [\"particles.fill.settle_min_time=2.5\", \"particles.fill.settle_max_time=3\"]\n"
        "[design]\nkind = \"full-factorial\"\n[[factors]]\nkey = \"pairs.particle-blade.friction\"\nlevels = [0.3]\n");
    const fs::path dir2 = root() / "study_locked";
    const pid_t first = spawn("study " + slow.string() + " -o " + dir2.string() + " -q", root() / "study_first.log");
    ASSERT_TRUE(wait_for_file(dir2 / "cases" / id / "manifest.json", 60)) << slurp(root() / "study_first.log");
    EXPECT_EQ(cli("study " + slow.string() + " -o " + dir2.string() + " -q --resume", &out), 2) << out;
    EXPECT_TRUE(contains(out, "pid " + std::to_string(first))) << out;
    // The case's own run directory is locked by its run.
    EXPECT_EQ(cli("run --resume " + (dir2 / "cases" / id).string() + " -q", &out), 2) << out;
    EXPECT_TRUE(contains(out, "in use")) << out;
    ::kill(first, SIGTERM);
    EXPECT_EQ(wait_exit(first), 130) << slurp(root() / "study_first.log");
}
