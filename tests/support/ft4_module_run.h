// ft4_module_run.h: a synthetic run directory of the three FT4 modules (compressibility, shear
// cell, wall friction in one summary.json, which a real run never has: one preset per run),
// written with the writers of src/ft4/ from made-up measurements, so that it is exactly what the
// programs write (docs/ft4-modules.md). Used by test_report.cpp (`rheodem report` on it) and by
// test_ft4_module_analysis.cpp, which checks that the committed copy the Python tests read,
// tests/python/data/ft4_modules_run/, is what these writers give today.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ft4/compressibility.h"
#include "ft4/compressibility_output.h"
#include "ft4/module_trace.h"
#include "ft4/shear_cell_output.h"
#include "ft4/wall_friction.h"
#include "ft4/wall_friction_output.h"
#include "ft4/yield_locus.h"

namespace rheo::test {

// The made-up measurements.
struct ModuleRunInput {
    // compressibility: 25 mm vessel, 10 mL split (20.37 mm), 4.6 g
    double area = std::numbers::pi * 0.0125 * 0.0125, split_height = 0.02037, mass = 0.0046;
    std::vector<double> stresses = {500, 1000, 2000, 4000, 6000, 8000, 10000, 12000, 15000};
    std::vector<double> cps_pct = {0.8, 1.5, 2.6, 4.1, 5.2, 6.0, 6.7, 7.3, 8.1};
    // shear cell: c = 0.8 kPa, phi = 32 deg, failure points scattered by +-1.5 %, pre-shear at 9 kPa
    double cohesion = 800, phi_deg = 32, pre_shear_stress = 9000;
    std::vector<double> shear_stresses = {7000, 6000, 5000, 4000, 3000};
    std::vector<double> scatter = {1.01, 0.985, 1.0, 1.015, 0.99};
    // wall friction: adhesion 0.15 kPa, 18 deg, descending 15 -> 3 kPa
    std::vector<double> wall_stresses = {15000, 12000, 9000, 6000, 3000};
};

struct ModuleRun {
    CompressibilityResult compression;
    std::vector<bool> steady;
    std::vector<double> hold;
    YieldLocus locus;
    std::vector<double> pre_shear_tau;
    WallFrictionResult wall;
    nlohmann::ordered_json summary;
};

inline ModuleRun make_module_run(const ModuleRunInput& in = {}) {
    ModuleRun r;
    std::vector<CompressionStep> steps;
    for (std::size_t i = 0; i < in.stresses.size(); ++i) {
        steps.push_back({in.stresses[i], in.split_height * (1 - in.cps_pct[i] / 100)});
        r.steady.push_back(i + 1 < in.stresses.size());  // the last hold reached its maximum time
        r.hold.push_back(0.05 + 0.01 * static_cast<double>(i));
    }
    r.compression = compressibility(in.split_height, in.mass, in.area, steps);

    const double m = std::tan(in.phi_deg * std::numbers::pi / 180);
    std::vector<ShearPoint> failure;
    double pre_sum = 0;
    for (std::size_t i = 0; i < in.shear_stresses.size(); ++i) {
        failure.push_back({in.shear_stresses[i], (in.cohesion + m * in.shear_stresses[i]) * in.scatter[i]});
        r.pre_shear_tau.push_back((in.cohesion + m * in.pre_shear_stress) * (0.96 + 0.005 * static_cast<double>(i)));
        pre_sum += r.pre_shear_tau.back();
    }
    r.locus = yield_locus({in.pre_shear_stress, pre_sum / static_cast<double>(failure.size())}, failure);

    const double mw = std::tan(18 * std::numbers::pi / 180);
    std::vector<ShearPoint> wall;
    for (double s : in.wall_stresses) wall.push_back({s, 150 + mw * s});
    r.wall = wall_friction(wall);

    auto& s = r.summary;
    s["program_preset"] = "custom";
    s["particles"] = 400;
    s["bed_mass_g"] = in.mass * 1e3;
    s["compressibility"] = compressibility_json(r.compression, r.steady, r.hold);
    add_compressibility_responses(s, r.compression);
    s["shear_cell"] = shear_cell_json(r.locus, r.pre_shear_tau);
    add_shear_cell_responses(s, r.locus);
    s["wall_friction"] = wall_friction_json(r.wall, "steel-304");
    add_wall_friction_responses(s, r.wall);
    s["traverses"] = nlohmann::ordered_json::array();
    s["warnings"] = nlohmann::ordered_json::array();
    s["wall_time_s"] = 1.5;
    return r;
}

// A trace: for each step, a rise to the step's stress over 10 samples, then 10 at it.
inline std::vector<ModuleTraceSample> make_trace(const std::vector<double>& sigma, const std::vector<double>& tau,
                                                 const char* phase) {
    std::vector<ModuleTraceSample> out;
    double t = 0, angle = 0;
    for (std::size_t i = 0; i < sigma.size(); ++i)
        for (int k = 0; k < 20; ++k) {
            const double f = k < 10 ? (k + 1) / 10.0 : 1.0 - 0.01 * (k - 10);
            out.push_back({t, phase, static_cast<int>(i) + 1, sigma[i], tau[i] * f, 0.0185 - 1e-5 * static_cast<double>(i),
                           angle});
            t += 0.001;
            angle += 0.002;
        }
    return out;
}

// Writes the run directory `dir` (created): manifest.json, summary.json and the five CSVs.
inline ModuleRun write_module_run(const std::filesystem::path& dir, const ModuleRunInput& in = {}) {
    std::filesystem::create_directories(dir);
    ModuleRun r = make_module_run(in);
    std::ofstream(dir / "manifest.json") << "{\n  \"software\": \"rheodem\",\n  \"status\": \"complete\",\n"
                                            "  \"case_file\": \"ft4-modules-synthetic.toml\"\n}\n";
    std::ofstream(dir / "summary.json") << r.summary.dump(2) << "\n";
    write_compressibility_csv((dir / "compressibility.csv").string(), r.compression, r.steady, r.hold);
    write_shear_cell_csv((dir / "shear_cell.csv").string(), r.locus, r.pre_shear_tau);
    std::vector<double> sig, tau;
    for (std::size_t i = 0; i < r.locus.points.size(); ++i) {
        sig.push_back(in.pre_shear_stress);
        tau.push_back(r.pre_shear_tau[i]);
        sig.push_back(r.locus.points[i].normal_stress);
        tau.push_back(r.locus.points[i].shear_stress);
    }
    auto shear = make_trace(sig, tau, "shear");
    for (std::size_t k = 0; k < shear.size(); ++k)
        if ((shear[k].step - 1) % 2 == 0) shear[k].phase = "pre-shear";
    for (auto& x : shear) x.step = (x.step + 1) / 2;
    write_module_trace_csv((dir / "shear_trace.csv").string(), shear);
    write_wall_friction_csv((dir / "wall_friction.csv").string(), r.wall);
    std::vector<double> ws, wt;
    for (const auto& p : r.wall.points) {
        ws.push_back(p.normal_stress);
        wt.push_back(p.shear_stress);
    }
    write_module_trace_csv((dir / "wall_friction_trace.csv").string(), make_trace(ws, wt, "wall"));
    return r;
}

}  // namespace rheo::test
