// test_populations.cpp: generated populations through the command line: a random fill with the
// paper's truncated normal size distribution (summary.json "psd" against the closed-form moments),
// grain coarsening of the fill, and bad population input (exit 2 with the key named).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "particles/size_distribution.h"
#include "support/files.h"

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const fs::path& root() { return rheo::test::test_root("populations"); }

// A box of 3000 spheres; `size` is the [particles.random] size part; one step.
std::string box_case(const std::string& size, const std::string& extra = "") {
    return "[run]\ndt = 1e-6\nsteps = 1\nthreads = 1\n[particles.random]\nregion = \"box\"\n"
           "min = [0, 0, 0]\nmax = [0.1, 0.1, 0.05]\ncount = 3000\n" + size + extra;
}

int run(const std::string& name, const std::string& text, std::string* log = nullptr) {
    return rheo::test::run_case_cli(root(), name, text, "-q", log);
}

json summary(const std::string& name) { return json::parse(rheo::test::slurp(root() / name / "summary.json")); }

}  // namespace

TEST(Populations, NormalFillMatchesTheTruncatedNormalAndRespectsTheCut) {
    // The paper's widest PSD: d0 = 2 mm, sigma = 0.6 mm, cut below 0.6 mm.
    std::string log;
    ASSERT_EQ(run("normal", box_case("[particles.random.size]\ndistribution = \"normal\"\nmean = 2e-3\n"
                                     "sigma = 0.6e-3\nmin = 0.6e-3\n"), &log), 0) << log;
    const json p = summary("normal")["psd"];
    const auto d = rheo::SizeDistribution::normal_distribution(2e-3, 0.6e-3, 0.6e-3);
    EXPECT_EQ(p["count"], 3000);
    EXPECT_GE(p["min_m"].get<double>(), 0.6e-3);
    // 3000 draws: standard errors 0.2 % (mean), 1.3 % (sigma); tolerances about 4 of them.
    std::printf("sampled mean %.5g m sigma %.5g m; truncated normal %.5g m, %.5g m\n",
                p["mean_m"].get<double>(), p["sigma_m"].get<double>(), d.expected_mean(), d.expected_sigma());
    EXPECT_NEAR(p["mean_m"].get<double>(), d.expected_mean(), 0.01 * d.expected_mean());
    EXPECT_NEAR(p["sigma_m"].get<double>(), d.expected_sigma(), 0.05 * d.expected_sigma());
    // By mass the distribution is coarser than by number.
    EXPECT_GT(p["d50_mass_m"].get<double>(), p["d50_number_m"].get<double>());
}

TEST(Populations, CoarseGrainingScalesTheFill) {
    const std::string size = "diameter = 1e-3\n";
    ASSERT_EQ(run("cg1", box_case(size)), 0);
    ASSERT_EQ(run("cg2", box_case(size, "[particles.coarse_grain]\nscale = 2\n")), 0);
    EXPECT_DOUBLE_EQ(summary("cg2")["psd"]["mean_m"].get<double>(), 2 * summary("cg1")["psd"]["mean_m"].get<double>());
    // Bond-number scaling of the particle-particle cohesion, echoed in the manifest.
    const json m = json::parse(rheo::test::slurp(root() / "cg2" / "manifest.json"));
    EXPECT_EQ(m["config"]["particles"]["coarse_grain"]["scale"], 2.0);
}

TEST(Populations, BadPopulationInputExitsTwoNamingTheKey) {
    struct Bad {
        std::string size, key;
    };
    const Bad bad[] = {
        {"[particles.random.size]\ndistribution = \"normal\"\nmean = 2e-3\nsigma = -1e-4\n", "sigma"},
        {"[particles.random.size]\ndistribution = \"table\"\ndiameters = [1e-3, 2e-3]\nnumber_fractions = [0.5, 0.4]\n",
         "fractions"},
        {"[particles.random.size]\ndistribution = \"table\"\ndiameters = [1e-3]\n", "fractions"},
        {"[particles.random.size]\ndistribution = \"lognormal\"\nmedian = 2e-3\ngeometric_sigma = 0.5\n", "geometric_sigma"},
        {"diameter = 1e-3\n[particles.random.size]\ndistribution = \"mono\"\ndiameter = 1e-3\n", "not both"},
        {"diameter = 1e-3\nshape = \"dodecahedron\"\n", "dodecahedron"},
    };
    int k = 0;
    for (const Bad& b : bad) {
        std::string log;
        EXPECT_EQ(run("bad" + std::to_string(k++), box_case(b.size), &log), 2) << b.size;
        EXPECT_NE(log.find(b.key), std::string::npos) << log;
        EXPECT_NE(log.find("error:"), std::string::npos) << log;
    }
}

TEST(Populations, ClumpVtkOutputHasBodyIdsAndPoses) {
    const std::string text =
        "[run]\ndt = 5e-6\nsteps = 20\nthreads = 1\n[output]\nvtk_interval = 5e-5\nvtk_binary = false\n"
        "[[particles.clumps]]\nshape = \"cube\"\nposition = [0, 0, 0.01]\n"
        "[[particles.spheres]]\nposition = [0.01, 0, 0.01]\nradius = 1e-3\n";
    ASSERT_EQ(run("vtk", text), 0);
    const fs::path d = root() / "vtk";
    EXPECT_TRUE(fs::exists(d / "clumps.pvd"));
    const std::string particles = rheo::test::slurp(d / "vtk" / "particles_000000.vtp");
    const std::string clumps = rheo::test::slurp(d / "vtk" / "clumps_000000.vtp");
    EXPECT_NE(particles.find("NumberOfPoints=\"65\""), std::string::npos);  // 1 sphere + 64 members
    EXPECT_NE(particles.find("Name=\"body\""), std::string::npos);
    EXPECT_NE(clumps.find("NumberOfPoints=\"1\""), std::string::npos);
    for (const char* a : {"orientation", "axis_1", "axis_3", "angular_velocity", "shape"})
        EXPECT_NE(clumps.find(std::string("Name=\"") + a + "\""), std::string::npos) << a;
}
