// outputs.cpp: see outputs.h.
#include "calibrate/outputs.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibrate/calibration_dir.h"
#include "config/toml_reader.h"
#include "core/error.h"
#include "core/input_file.h"
#include "io/atomic_file.h"
#include "study/factor_level.h"

namespace rheo::calibrate {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

std::string num(double v) {
    if (!std::isfinite(v)) return "";
    stats::Factor f;
    return study::level_text(f, v);
}

ojson jnum(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

ojson vec(const Eigen::VectorXd& v) {
    ojson a = ojson::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(jnum(v(i)));
    return a;
}

}  // namespace

ojson result_json(const CalibrationSpec& spec, const CalibrationResult& res) {
    ojson j;
    j["calibration"] = spec.name;
    j["file"] = spec.file;
    j["base_case"] = spec.base_case;
    j["stop_reason"] = res.stop_reason;
    j["points"] = res.points;
    j["simulations"] = res.simulations;
    j["budget"] = spec.budget;
    j["rounds"] = static_cast<int>(res.rounds.size());
    j["mcmc"] = {{"chains", res.posterior.chains}, {"samples", res.posterior.samples},
                 {"acceptance", res.posterior.acceptance}, {"max_rhat", jnum(res.posterior.rhat.maxCoeff())}};
    j["parameters"] = ojson::array();
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
        const Parameter& p = spec.parameters[k];
        const ParameterSummary& s = res.posterior.parameters[k];
        j["parameters"].push_back({{"key", p.key}, {"label", p.label}, {"low", p.low}, {"high", p.high},
                                   {"scale", p.log_scale ? "log" : "linear"}, {"q05", s.q05}, {"q50", s.q50},
                                   {"q95", s.q95}, {"mean", s.mean}, {"map", s.map}, {"width_ratio", s.width_ratio},
                                   {"rhat", jnum(res.posterior.rhat(static_cast<Eigen::Index>(k)))}});
    }
    ojson labels = ojson::array();
    for (const auto& p : spec.parameters) labels.push_back(p.label);
    ojson corr = ojson::array();
    for (Eigen::Index a = 0; a < res.posterior.correlation.rows(); ++a)
        corr.push_back(vec(res.posterior.correlation.row(a).transpose()));
    j["correlation"] = {{"labels", labels}, {"space", "mapped (log of log-scale parameters)"}, {"matrix", corr}};
    ojson dirs = ojson::array();
    for (const auto& d : res.directions)
        dirs.push_back({{"kind", d.kind}, {"sd", d.sd}, {"sd_ratio", d.sd_ratio}, {"vector", vec(d.vector)},
                        {"text", d.text}});
    ojson sugg = ojson::array();
    for (const auto& s : res.suggestions)
        sugg.push_back({{"response", s.response}, {"predicted", s.predicted}, {"noise_sd", s.noise_sd},
                        {"volume_ratio", s.volume_ratio}, {"sd_ratio", vec(s.sd_ratio)}});
    ojson flat = ojson::array(), correlated = ojson::array();
    for (const auto& d : res.directions) {
        if (d.kind == "flat") flat.push_back(d.text);
        if (d.kind == "correlated") correlated.push_back(d.text);
    }
    j["identifiability"] = {{"flat_directions", flat}, {"correlated_directions", correlated},
                            {"directions", dirs},
                            {"best_next_measurement", sugg.empty() ? ojson(nullptr) : ojson(sugg[0]["response"])},
                            {"next_measurement", sugg}};
    ojson fits = ojson::array();
    for (const auto& f : res.fits) {
        ojson o = {{"response", f.target.response}, {"value", f.target.value}, {"sd", f.target.sd},
                   {"predicted_at_map", f.map_mean}, {"surrogate_sd_at_map", f.map_sd},
                   {"replicate_sd", f.replicate_sd}, {"posterior_band_05", f.band05},
                   {"posterior_band_95", f.band95}, {"z", f.z}};
        if (f.simulated_n > 0) {
            o["simulated_mean"] = f.simulated_mean;
            o["simulated_sd"] = f.simulated_sd;
            o["simulated_n"] = f.simulated_n;
        } else {
            o["simulated_mean"] = nullptr;
        }
        fits.push_back(o);
    }
    j["targets"] = fits;
    j["responses"] = res.responses;
    ojson rounds = ojson::array();
    for (const auto& r : res.rounds) rounds.push_back({{"round", r.index}, {"kind", r.kind}, {"points", r.u.rows()}});
    j["round_list"] = rounds;
    return j;
}

std::string posterior_csv(const CalibrationSpec& spec, const CalibrationResult& res) {
    std::string out = "chain,draw";
    for (const auto& p : spec.parameters) out += "," + p.label;
    out += ",log_posterior\n";
    const McmcResult& m = res.mcmc;
    for (Eigen::Index i = 0; i < m.samples.rows(); ++i) {
        out += fmt::format("{},{}", i / m.per_chain, i % m.per_chain);
        for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
            out += ',';  // appended piece by piece: GCC 12's -Wrestrict misreads "," + std::string&&
            out += num(from_unit(spec.parameters[j], m.samples(i, static_cast<Eigen::Index>(j))));
        }
        out += ',';
        out += num(m.log_density(i));
        out += '\n';
    }
    return out;
}

std::string convergence_csv(const CalibrationSpec& spec, const CalibrationResult& res) {
    std::string out = "round,points,simulations,change";
    for (const auto& p : spec.parameters)
        out += fmt::format(",{0}_q05,{0}_q50,{0}_q95,{0}_width", p.label);
    out += "\n";
    for (const auto& r : res.convergence) {
        out += fmt::format("{},{},{},{}", r.round, r.points, r.simulations, num(r.change));
        for (const auto& s : r.parameters)
            out += fmt::format(",{},{},{},{}", num(s.q05), num(s.q50), num(s.q95), num(s.q95 - s.q05));
        out += "\n";
    }
    return out;
}

std::string best_case_toml(const CalibrationSpec& spec, const CalibrationResult& res) {
    if (spec.base_case.empty()) return "";
    toml::table table = parse_toml_file(spec.base_case, "base case");
    std::string head = fmt::format("# best.toml: written by `rheodem calibrate` ({}): the base case {}\n",
                                   spec.file.empty() ? spec.name : spec.file, spec.base_case);
    if (!spec.overrides.empty()) head += "# with [calibration] set";
    for (const auto& o : spec.overrides) {
        apply_override(table, o);
        head += " " + o;
    }
    if (!spec.overrides.empty()) head += "\n";
    head += "# and the posterior's MAP point (the highest posterior density among the MCMC samples):\n";
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
        const auto& s = res.posterior.parameters[k];
        const std::string set = spec.parameters[k].key + "=" + num(s.map);
        apply_override(table, set);
        head += fmt::format("#   {} (90 % interval {} .. {}, median {})\n", set, num(s.q05), num(s.q95), num(s.q50));
    }
    head += "# Relative file paths are those of the base case (relative to its directory).\n\n";
    std::ostringstream os;
    os << table << "\n";
    return head + os.str();
}

void write_outputs(const CalibrationSpec& spec, const CalibrationResult& res, const std::string& dir, bool shared) {
    const fs::path d(dir);
    const auto put = [&](const char* name, const std::string& text) {
        if (shared) write_or_verify((d / name).string(), text);
        else write_file_atomic((d / name).string(), text);
    };
    put("posterior.csv", posterior_csv(spec, res));
    put("convergence.csv", convergence_csv(spec, res));
    const std::string best = best_case_toml(spec, res);
    if (!best.empty()) put("best.toml", best);
    put("calibration.json", result_json(spec, res).dump(2) + "\n");
}

}  // namespace rheo::calibrate
