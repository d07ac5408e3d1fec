// study_model.cpp: see study_model.h.
#include "calibrate/study_model.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "calibrate/calibration_dir.h"
#include "calibrate/curve_target.h"
#include "config/load_config.h"
#include "core/error.h"
#include "core/input_file.h"
#include "study/factor_level.h"
#include "study/results.h"
#include "study/run_study.h"
#include "study/seeds.h"
#include "study/study_plan.h"
#include "study/study_dir.h"

namespace rheo::calibrate {

namespace fs = std::filesystem;

StudyModel::StudyModel(const CalibrationSpec& spec, StudyModelOptions options)
    : spec_(spec), opt_(std::move(options)) {
    const LoadedConfig cfg = load_config_file(spec_.base_case, spec_.overrides);
    const auto& fill = cfg.resolved["particles"]["fill"];
    if (fill.is_object() && fill.contains("cohesion") && fill["cohesion"].is_boolean())
        fill_cohesion_ = fill["cohesion"].get<bool>();
    for (const auto& o : spec_.overrides)
        if (o.rfind("particles.fill.cohesion=", 0) == 0) fill_cohesion_ = o.substr(o.find('=') + 1) != "false";
    responses_ = study::kResponseKeys;
    const auto add = [&](const std::string& r) {
        if (std::find(responses_.begin(), responses_.end(), r) == responses_.end()) responses_.push_back(r);
    };
    for (const auto& t : spec_.targets) add(t.response);
    for (const auto& c : spec_.candidates) add(c);
}

study::Study StudyModel::round_study(int round, const std::vector<std::vector<double>>& points) const {
    study::Study st;
    st.file = spec_.file;
    st.name = fmt::format("{}-r{:03d}", spec_.name, round);
    st.base_case = spec_.base_case;
    st.master_seed = spec_.seed;
    st.replicates = spec_.replicates;
    st.seeds = "common";
    st.reuse_beds = spec_.reuse_beds;
    st.overrides = spec_.overrides;
    st.design = "list";
    for (const auto& p : spec_.parameters) {
        stats::Factor f;
        f.key = p.key;
        f.label = p.label;
        f.min = p.low;
        f.max = p.high;
        f.log_scale = p.log_scale;
        st.factors.push_back(f);
    }
    st.points = points;
    for (std::size_t p = 0; p < points.size(); ++p) {
        std::vector<std::string> point_set = st.overrides;
        for (std::size_t j = 0; j < st.factors.size(); ++j)
            point_set.push_back(study::factor_override(st.factors[j], points[p][j]));
        for (int r = 0; r < st.replicates; ++r) {
            study::Case c;
            c.index = static_cast<int>(st.cases.size());
            c.point = static_cast<int>(p);
            c.replicate = r;
            c.id = fmt::format("p{:04d}_r{:02d}", p, r);
            c.seed = study::derive_seed(st.master_seed, 0, static_cast<std::uint64_t>(r));
            c.values = points[p];
            c.overrides = point_set;
            c.overrides.push_back(fmt::format("run.seed={}", c.seed));
            c.bed_key = study::bed_key_of(c.overrides, fill_cohesion_);
            st.cases.push_back(std::move(c));
        }
        try {
            load_config_file(st.base_case, st.cases.back().overrides);
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}: round {} point {} is not a valid case: {}", spec_.file, round, p,
                                         e.what()));
        }
    }
    return st;
}

std::vector<std::pair<std::string, std::string>> StudyModel::earlier_beds(int round) const {
    std::vector<std::pair<std::string, std::string>> beds;
    if (!spec_.reuse_beds) return beds;
    std::set<std::string> seen;
    for (int k = 0; k < round; ++k) {
        const std::string dir = fs::absolute(round_dir(opt_.dir, k)).lexically_normal().string();
        const auto text = read_whole_file((fs::path(dir) / "study.json").string());
        if (!text) continue;  // an analytic round, or none
        study::Study earlier;
        try {
            earlier = study::study_from_plan(nlohmann::json::parse(*text), dir + "/study.json");
        } catch (const nlohmann::json::exception&) {
            continue;  // unreadable: its beds are not reused (filled again: the same bits)
        } catch (const InputError&) {
            continue;
        }
        for (const auto& c : earlier.cases) {
            const std::string bed = (fs::path(study::case_dir(dir, c)) / "bed_settled.csv").string();
            if (study::read_case_status(dir, c).status != "complete" || !fs::exists(bed)) continue;
            std::string key = study::bed_key_of(c.overrides, fill_cohesion_);
            if (seen.insert(key).second) beds.emplace_back(std::move(key), bed);
        }
    }
    return beds;
}

std::vector<PointRuns> StudyModel::evaluate(int round, const std::vector<std::vector<double>>& points) {
    study::Study st = round_study(round, points);
    st.earlier_beds = earlier_beds(round);
    study::StudyRunOptions ro;
    ro.out_dir = round_dir(opt_.dir, round);
    ro.jobs = opt_.jobs;
    ro.threads_per_job = opt_.threads_per_job;
    ro.resume = fs::exists(fs::path(ro.out_dir) / "study.json");
    ro.quiet = opt_.quiet;
    ro.max_memory = opt_.max_memory;
    ro.exe = opt_.exe;
    const int rc = study::run_study(st, ro);
    if (rc == kExitInterrupted || rc == kExitIo) throw Interrupted{rc};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<PointRuns> out(points.size());
    for (auto& p : out)
        for (const auto& r : responses_) p[r].assign(static_cast<std::size_t>(st.replicates), nan);
    for (const auto& c : st.cases) {
        if (study::read_case_status(ro.out_dir, c).status != "complete") continue;
        const std::string path = (fs::path(study::case_dir(ro.out_dir, c)) / "summary.json").string();
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(read_whole_file(path).value_or(""));
        } catch (const nlohmann::json::exception&) {
            continue;  // counted as failed
        }
        for (const auto& r : responses_)
            if (j.contains(r) && j[r].is_number())
                out[static_cast<std::size_t>(c.point)][r][static_cast<std::size_t>(c.replicate)] = j[r].get<double>();
        // Curve targets: the bins of the test's traverse rows (NaN where a bin has no row).
        std::vector<double> heights, gradients;
        int read_test = 0;
        for (const auto& t : spec_.targets) {
            if (t.curve_test <= 0) continue;
            if (t.curve_test != read_test) {
                read_test = t.curve_test;
                if (!read_test_curve(study::case_dir(ro.out_dir, c), read_test, heights, gradients)) heights.clear();
            }
            out[static_cast<std::size_t>(c.point)][t.response][static_cast<std::size_t>(c.replicate)] =
                bin_mean(heights, gradients, {t.curve_test, t.curve_height_mm, t.curve_half_width_mm});
        }
    }
    return out;
}

}  // namespace rheo::calibrate
