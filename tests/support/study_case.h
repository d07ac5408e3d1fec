// study_case.h: the tiny FT4 base case of the study tests (test_study_runner.cpp,
// test_study_categorical.cpp): 100 spheres of 2.5 mm, fill, a short settle and one fast
// downward test (tip 0.3 m/s), about a second per case.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "study/study_file.h"
#include "support/files.h"
#include "support/ft4_case.h"

namespace rheo::test {

inline const std::string kTinyStudyBase = ft4_case("rayleigh_fraction = 0.25\n", std::string(R"([particles.fill]
count = 100
diameter = 0.0025
settle_min_time = 0.02
[program]
preset = "custom"
stop_height = 0.001
start_clearance = 0.001
test_tip_speed = 0.3
)") + kFillAndSettleSteps + R"([[program.step]]
kind = "test"
test_number = 1
return_up = false
)");

// Writes DIR/base.toml (kTinyStudyBase) and DIR/NAME.toml with `text`; returns the study file.
inline std::filesystem::path write_tiny_study(const std::filesystem::path& dir, const std::string& name,
                                              const std::string& text) {
    std::ofstream(dir / "base.toml") << kTinyStudyBase;
    const std::filesystem::path p = dir / (name + ".toml");
    std::ofstream(p) << text;
    return p;
}

// Writes DIR/NAME.toml (and DIR/base.toml); load_study on it must throw InputError naming the
// study file and every one of `what`.
inline void expect_study_error(const std::filesystem::path& dir, const std::string& name, const std::string& text,
                               const std::vector<std::string>& what) {
    const std::filesystem::path p = write_tiny_study(dir, name, text);
    try {
        rheo::study::load_study(p.string());
        ADD_FAILURE() << name << ": no error";
    } catch (const rheo::InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(p.string()), std::string::npos) << m;
        for (const auto& w : what) EXPECT_NE(m.find(w), std::string::npos) << name << ": '" << w << "' in " << m;
    }
}

// After `rheodem analyze DIR` of a study with the factor mu_blade at two levels (below and above
// 0.3, two rows each): the first effect of DIR/analysis/analysis.json is mu_blade's, and it is
// the difference of the two levels' mean flow_energy_mJ in DIR/results.json.
inline void expect_mu_blade_effect(const std::filesystem::path& dir) {
    const nlohmann::json a = nlohmann::json::parse(slurp(dir / "analysis" / "analysis.json"));
    const nlohmann::json r = nlohmann::json::parse(slurp(dir / "results.json"));
    ASSERT_TRUE(a.contains("effects"));
    ASSERT_EQ(a["effects"][0]["term"], "mu_blade");
    double lo = 0, hi = 0;
    for (const auto& row : r["rows"])
        (row["factors"]["mu_blade"].get<double>() < 0.3 ? lo : hi) += row["responses"]["flow_energy_mJ"].get<double>() / 2;
    EXPECT_NEAR(a["effects"][0]["effect"].get<double>(), hi - lo, 1e-9 * std::abs(hi));
}

}  // namespace rheo::test
