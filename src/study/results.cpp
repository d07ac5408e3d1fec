// results.cpp: see results.h.
#include "study/results.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/input_file.h"
#include "core/csv.h"
#include "io/atomic_file.h"
#include "study/study_dir.h"
#include "study/study_plan.h"

namespace rheo::study {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

nlohmann::json read_json(const fs::path& p) {
    const std::optional<std::string> text = read_whole_file(p.string());
    if (!text) return nullptr;
    try {
        return nlohmann::json::parse(*text);
    } catch (const nlohmann::json::exception&) {
        return nullptr;
    }
}

std::string num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

}  // namespace

std::string Results::factor_text(std::size_t j, double v) const {
    if (!categorical(j)) return num(v);
    const auto i = static_cast<std::size_t>(std::llround(v));
    return i < factor_categories[j].size() ? factor_categories[j][i] : std::string();
}

double Results::analysis_value(std::size_t j, double v) const {
    return j < factor_log.size() && factor_log[j] && v > 0 ? std::log10(v) : v;
}

Results gather_results(const Study& st, const std::string& dir) {
    Results r;
    for (const auto& f : st.factors) {
        r.factor_labels.push_back(f.label);
        r.factor_log.push_back(f.log_scale && !f.categorical());
        r.factor_categories.push_back(f.categorical() ? f.categories : std::vector<std::string>{});
    }
    std::vector<nlohmann::json> summaries;
    std::vector<bool> present(kResponseKeys.size(), false);
    for (const auto& c : st.cases) {
        const CaseStatus cs = read_case_status(dir, c);
        nlohmann::json s = cs.status == "complete" ? read_json(fs::path(case_dir(dir, c)) / "summary.json")
                                                   : nlohmann::json();
        for (std::size_t k = 0; k < kResponseKeys.size(); ++k)
            if (s.is_object() && s.contains(kResponseKeys[k])) present[k] = true;
        ResultRow row;
        row.id = c.id;
        row.point = c.point;
        row.replicate = c.replicate;
        row.seed = c.seed;
        row.factors = c.values;
        row.wall_time_s = cs.wall_time_s;
        row.status = cs.status;
        r.rows.push_back(row);
        summaries.push_back(std::move(s));
    }
    for (std::size_t k = 0; k < kResponseKeys.size(); ++k)
        if (present[k]) r.response_names.push_back(kResponseKeys[k]);
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        for (const auto& name : r.response_names) {
            const auto& s = summaries[i];
            r.rows[i].responses.push_back(s.is_object() && s.contains(name) && s[name].is_number()
                                              ? s[name].get<double>()
                                              : std::numeric_limits<double>::quiet_NaN());
        }
    return r;
}

Results collect_results(const Study& st, const std::string& dir) {
    const Results r = gather_results(st, dir);
    CsvRecord rec;  // RFC 4180: a factor label or level with a comma or a quote is quoted
    for (const char* c : {"case", "point", "replicate", "seed"}) rec.add(c);
    for (const auto& l : r.factor_labels) rec.add(l);
    for (const auto& n : r.response_names) rec.add(n);
    std::string csv = rec.add("wall_time_s").add("status").line();
    ojson j;
    j["study"] = st.name;
    j["factors"] = r.factor_labels;
    j["factor_keys"] = ojson::array();
    for (const auto& f : st.factors) j["factor_keys"].push_back(f.key);
    j["categorical"] = ojson::array();  // labels of the categorical factors (their values are level texts)
    for (std::size_t j2 = 0; j2 < r.factor_labels.size(); ++j2)
        if (r.categorical(j2)) j["categorical"].push_back(r.factor_labels[j2]);
    j["responses"] = r.response_names;
    j["rows"] = ojson::array();
    for (const auto& row : r.rows) {
        rec.add(row.id).add_raw(std::to_string(row.point)).add_raw(std::to_string(row.replicate))
            .add_raw(std::to_string(row.seed));
        ojson jr;
        jr["case"] = row.id;
        jr["point"] = row.point;
        jr["replicate"] = row.replicate;
        jr["seed"] = row.seed;
        for (std::size_t j2 = 0; j2 < row.factors.size(); ++j2) {
            rec.add(r.factor_text(j2, row.factors[j2]));
            if (r.categorical(j2)) jr["factors"][r.factor_labels[j2]] = r.factor_text(j2, row.factors[j2]);
            else jr["factors"][r.factor_labels[j2]] = row.factors[j2];
        }
        jr["responses"] = ojson::object();
        for (std::size_t k = 0; k < row.responses.size(); ++k) {
            rec.add_raw(num(row.responses[k]));
            if (std::isfinite(row.responses[k])) jr["responses"][r.response_names[k]] = row.responses[k];
        }
        csv += rec.add_raw(fmt::format("{:.3f}", row.wall_time_s)).add(row.status).line();
        jr["wall_time_s"] = row.wall_time_s;
        jr["status"] = row.status;
        j["rows"].push_back(jr);
    }
    write_file_atomic((fs::path(dir) / "results.csv").string(), csv);
    write_file_atomic((fs::path(dir) / "results.json").string(), j.dump(2) + "\n");
    return r;
}

Study study_of_dir(const std::string& dir) {
    const fs::path plan = fs::path(dir) / "study.json";
    const nlohmann::json j = read_json(plan);
    if (!j.is_object())
        throw InputError(fmt::format("{}: not a study directory (no readable study.json)", dir));
    // The directory's own plan, not the study file, which may have been edited or moved since.
    return study_from_plan(j, plan.string());
}

}  // namespace rheo::study
