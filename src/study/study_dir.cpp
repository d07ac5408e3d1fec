// study_dir.cpp: see study_dir.h.
#include "study/study_dir.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"
#include "io/atomic_file.h"

namespace rheo::study {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

std::string slurp_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

std::string case_dir(const std::string& study_dir, const Case& c) {
    return (fs::path(study_dir) / "cases" / c.id).string();
}

CaseStatus read_case_status(const std::string& study_dir, const Case& c) {
    CaseStatus s;
    const fs::path p = fs::path(case_dir(study_dir, c)) / "case_status.json";
    if (!fs::exists(p)) return s;
    try {
        const auto j = nlohmann::json::parse(slurp_file(p));
        s.status = j.value("status", "pending");
        s.exit_code = j.value("exit_code", -1);
        s.wall_time_s = j.value("wall_time_s", 0.0);
        s.from_bed = j.value("from_bed", "");
    } catch (const nlohmann::json::exception&) {
        s = CaseStatus{};  // unreadable: run it again
    }
    return s;
}

void write_case_status(const std::string& study_dir, const Case& c, const CaseStatus& s) {
    ojson j;
    j["case"] = c.id;
    j["status"] = s.status;
    j["exit_code"] = s.exit_code;
    j["wall_time_s"] = s.wall_time_s;
    j["from_bed"] = s.from_bed;
    write_file_atomic((fs::path(case_dir(study_dir, c)) / "case_status.json").string(), j.dump(2) + "\n");
}

ojson plan_json(const Study& st) {
    ojson j;
    j["study"] = st.name;
    j["study_file"] = fs::absolute(st.file).string();
    j["base_case"] = st.base_case;
    j["base_case_text"] = slurp_file(st.base_case);
    j["master_seed"] = st.master_seed;
    j["replicates"] = st.replicates;
    j["seeds"] = st.seeds;
    j["reuse_beds"] = st.reuse_beds;
    j["set"] = st.overrides;
    j["design"] = st.design;
    if (st.design == "fractional-factorial") {
        j["defining_relation"] = st.defining_relation;
        j["resolution"] = st.resolution;
    }
    for (const auto& f : st.factors) {
        j["factors"].push_back({{"key", f.key}, {"label", f.label}, {"levels", f.levels}, {"min", f.min},
                                {"max", f.max}, {"base", f.base}, {"log", f.log_scale}, {"integer", f.integer}});
        if (f.categorical())  // levels and values are indices into these
            j["factors"].back()["categories"] = f.categories;
    }
    for (const auto& c : st.cases)
        j["cases"].push_back({{"id", c.id}, {"point", c.point}, {"replicate", c.replicate}, {"seed", c.seed},
                              {"values", c.values}, {"overrides", c.overrides}});
    return j;
}

void prepare_study_dir(const Study& st, const std::string& dir, bool allow_existing) {
    const fs::path d(dir);
    const fs::path plan = d / "study.json";
    ojson want = plan_json(st);
    if (fs::exists(plan)) {
        ojson have;
        try {
            have = ojson::parse(slurp_file(plan));
        } catch (const nlohmann::json::exception& e) {
            throw InputError(fmt::format("{}: unreadable ({})", plan.string(), e.what()));
        }
        // The study file may have moved: compare everything but its path.
        have.erase("study_file");
        ojson cmp = want;
        cmp.erase("study_file");
        if (have != cmp)
            throw InputError(fmt::format("{}: holds a different study (other base case, design, factors or "
                                         "seeds than {}); use a new output directory",
                                         plan.string(), st.file));
        if (!allow_existing)
            throw InputError(fmt::format("{}: already holds this study; use --resume to run its unfinished "
                                         "cases", dir));
        return;
    }
    std::error_code ec;
    fs::create_directories(d / "cases", ec);
    if (ec) throw InputError(fmt::format("cannot create the study directory {}: {}", dir, ec.message()));
    write_file_atomic(plan.string(), want.dump(2) + "\n");
}

}  // namespace rheo::study
