// test_calibrate_cluster.cpp: `rheodem calibrate` on a cluster (docs/calibration.md "Clusters"),
// on the tiny FT4 case of the study tests (100 spheres, well under a second per case): the blade
// friction against a flow energy, 5 simulations in 3 rounds (start, one sequential, the
// verification). Against a `--jobs 1` run of the same file, the same round files and outputs
// (bytes) from
// - `mpirun -np 2` (rank 0 runs the method, both ranks run each round's cases);
// - two `--shard I/2` processes on one directory, and shard 0/2 alone, which takes over shard
//   1/2 after --shard-takeover 0 s;
// and a shard that waits for a live shard's cases gives up after --shard-wait (exit 130).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "io/run_directory.h"
#include "support/files.h"
#include "support/study_case.h"

namespace fs = std::filesystem;
using rheo::test::slurp;

namespace {

const fs::path& root() { return rheo::test::test_root("calibrate_cluster"); }

std::string exe() { return RHEODEM_EXE; }

int sh(const std::string& cmd, std::string* log = nullptr) { return rheo::test::shell(cmd, root() / "last.log", log); }

fs::path cal_file() {
    const fs::path p = root() / "cal.toml";
    if (!fs::exists(p)) {
        std::ofstream(root() / "base.toml") << rheo::test::kTinyStudyBase;
        std::ofstream(p) << "[calibration]\nbase_case = \"base.toml\"\nbudget = 5\ninitial = 3\nbatch = 1\nseed = 7\n"
                            "[[parameters]]\nkey = \"pairs.particle-blade.friction\"\nlabel = \"mu_blade\"\n"
                            "low = 0.1\nhigh = 0.6\n[[targets]]\nresponse = \"flow_energy_mJ\"\nvalue = 10.0\n"
                            "sd = 0.3\n";
    }
    return p;
}

const char* const kFiles[] = {"plan.json",        "rounds/r000.json", "rounds/r001.json", "rounds/r002.json",
                              "calibration.json", "posterior.csv",    "convergence.csv",  "best.toml"};

// The --jobs 1 calibration, run once.
const fs::path& reference() {
    static const fs::path dir = [] {
        const fs::path d = root() / "ref";
        std::string log;
        EXPECT_EQ(sh(exe() + " calibrate " + cal_file().string() + " -o " + d.string() + " -q --jobs 1", &log), 0)
            << log;
        return d;
    }();
    return dir;
}

void expect_same_as_reference(const fs::path& dir) {
    for (const char* f : kFiles) {
        ASSERT_TRUE(fs::exists(reference() / f)) << f;
        EXPECT_EQ(slurp(dir / f), slurp(reference() / f)) << f;
    }
    EXPECT_FALSE(fs::exists(dir / "rounds/r003.json"));
}

}  // namespace

TEST(CalibrateCluster, TwoRankMpiCalibrationMatchesOneJob) {
    const std::string mpirun = RHEO_MPIEXEC;
    if (mpirun.empty() || mpirun.find("NOTFOUND") != std::string::npos) GTEST_SKIP() << "built without MPI";
    reference();
    const fs::path dir = root() / "mpi";
    std::string log;
    ASSERT_EQ(sh("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_plm_rsh_agent= " + mpirun +
                     " --allow-run-as-root --oversubscribe -np 2 " + exe() + " calibrate " + cal_file().string() +
                     " -o " + dir.string(),
                 &log),
              0)
        << log;
    EXPECT_NE(log.find("2 MPI ranks"), std::string::npos) << log;
    EXPECT_NE(log.find("[rank 1]"), std::string::npos) << log;  // rank 1 ran cases
    expect_same_as_reference(dir);
}

TEST(CalibrateCluster, TwoShardsOnOneDirectoryOrOneAloneMatchOneJob) {
    reference();
    const fs::path dir = root() / "shards";
    const std::string cmd = exe() + " calibrate " + cal_file().string() + " -o " + dir.string() + " -q --shard ";
    int rc1 = -1;
    std::thread t([&] { rc1 = std::system((cmd + "1/2 > " + dir.string() + "-1.log 2>&1").c_str()); });
    std::string log;
    const int rc0 = sh(cmd + "0/2", &log);
    t.join();
    EXPECT_EQ(rc0, 0) << log;
    EXPECT_EQ(WEXITSTATUS(rc1), 0) << slurp(dir.string() + "-1.log");
    expect_same_as_reference(dir);
    // Both shards ran cases of round 0 (case index % 2).
    EXPECT_TRUE(fs::exists(dir / "rounds/r000/cases/p0000_r00/summary.json"));
    EXPECT_TRUE(fs::exists(dir / "rounds/r000/cases/p0001_r00/summary.json"));
    EXPECT_EQ(sh(cmd + "2/2", &log), 2) << log;

    // Shard 1/2 never starts: shard 0/2 takes it over at once and finishes the calibration.
    const fs::path alone = root() / "takeover";
    ASSERT_EQ(sh(exe() + " calibrate " + cal_file().string() + " -o " + alone.string() +
                     " --shard 0/2 --shard-takeover 0",
                 &log),
              0)
        << log;
    EXPECT_NE(log.find("takes over shard 1/2"), std::string::npos) << log;
    expect_same_as_reference(alone);
}

TEST(CalibrateCluster, AWaitForALiveShardEnds) {
    std::string log;

    // Shard 1/2 held by a live process (this one) that runs nothing: shard 0/2 waits 1 s, then
    // stops with exit 130 and a message naming the shard and the option.
    const fs::path held = root() / "held";
    fs::create_directories(held);
    const rheo::DirectoryLock lock(held.string(), rheo::DirectoryLock::Mode::exclusive, "test",
                                   ".rheodem-shard-1-of-2.lock");
    EXPECT_EQ(sh(exe() + " calibrate " + cal_file().string() + " -o " + held.string() +
                     " --shard 0/2 --shard-takeover 0 --shard-wait 1",
                 &log),
              130)
        << log;
    EXPECT_NE(log.find("--shard-wait"), std::string::npos) << log;
    EXPECT_NE(log.find("shard(s) 1"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(held / "rounds/r000.json"));
    // Its own cases of round 0 ran and are kept for --resume.
    EXPECT_TRUE(fs::exists(held / "rounds/r000/cases/p0000_r00/summary.json"));
    // A second process for the same shard is refused.
    EXPECT_EQ(sh(exe() + " calibrate " + cal_file().string() + " -o " + held.string() + " --shard 1/2", &log), 2)
        << log;
}
