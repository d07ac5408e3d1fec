// study_dir.cpp: see study_dir.h.
#include "study/study_dir.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"
#include "core/input_file.h"
#include "io/atomic_file.h"
#include "io/run_directory.h"

namespace rheo::study {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;


std::string case_dir(const std::string& study_dir, const Case& c) {
    return (fs::path(study_dir) / "cases" / c.id).string();
}

CaseStatus read_case_status(const std::string& study_dir, const Case& c) {
    CaseStatus s;
    const fs::path p = fs::path(case_dir(study_dir, c)) / "case_status.json";
    if (!fs::exists(p)) return s;
    try {
        const auto j = nlohmann::json::parse(read_whole_file(p.string()).value_or(""));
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
    j["base_case_text"] = read_whole_file(st.base_case).value_or("");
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

namespace {

// Names a study writes at the top of its directory (docs/studies.md "Study directory").
bool is_study_output(const std::string& rel) {
    for (const char* top : {"study.json", "results.csv", "results.json"})
        if (rel == top || rel.rfind(std::string(top) + ".tmp", 0) == 0) return true;
    for (const char* sub : {"cases", "analysis", "report"})
        if (rel == sub || rel.rfind(std::string(sub) + "/", 0) == 0) return true;
    return false;
}

void remove_or_throw(const fs::path& p) {
    std::error_code ec;
    if (!fs::remove(p, ec) && ec) throw write_error(p.string(), ec.value(), "cannot remove");
}

}  // namespace

std::vector<std::string> clear_study_directory(const std::string& dir) {
    const fs::path d(dir);
    std::vector<std::string> left;
    std::error_code ec;
    if (fs::is_directory(d / "cases", ec))
        for (const auto& e : fs::directory_iterator(d / "cases")) {
            if (!e.is_directory()) {
                left.push_back(fs::relative(e.path(), d).generic_string());
                continue;
            }
            const std::string cdir = e.path().string();
            {
                // A case still run by a process of an earlier study (killed, its children not)
                // is refused with that process's pid.
                const DirectoryLock busy(cdir, DirectoryLock::Mode::exclusive, "case directory");
                for (const std::string& rel : clear_run_directory(cdir)) {
                    if (rel == "log.txt" || rel.rfind("case_status.json", 0) == 0) remove_or_throw(e.path() / rel);
                    else left.push_back("cases/" + e.path().filename().string() + "/" + rel);
                }
                remove_or_throw(e.path() / kLockFileName);
            }
            if (fs::is_empty(e.path(), ec)) remove_or_throw(e.path());
        }
    for (const char* sub : {"analysis", "report"})
        if (fs::is_directory(d / sub, ec)) {
            for (const std::string& rel : directory_entries((d / sub).string()))
                if (!fs::is_directory(d / sub / rel, ec)) remove_or_throw(d / sub / rel);
            fs::remove_all(d / sub, ec);  // the directories left, now empty
        }
    for (const std::string& rel : directory_entries(dir)) {
        if (fs::is_directory(d / rel, ec)) continue;
        if (rel.find('/') == std::string::npos && is_study_output(rel)) remove_or_throw(d / rel);
        else if (rel.rfind("cases/", 0) != 0) left.push_back(rel);
    }
    if (fs::is_directory(d / "cases", ec) && fs::is_empty(d / "cases", ec)) remove_or_throw(d / "cases");
    return left;
}

void prepare_study_dir(const Study& st, const std::string& dir, bool allow_existing, bool overwrite) {
    const fs::path d(dir);
    const fs::path plan = d / "study.json";
    ojson want = plan_json(st);
    if (fs::exists(plan) && overwrite) {
        const std::vector<std::string> left = clear_study_directory(dir);
        if (!left.empty())
            std::cerr << fmt::format("note: --overwrite left {} in {} (not written by rheodem)\n",
                                     name_list(left), dir);
    } else if (fs::exists(plan)) {
        ojson have;
        try {
            have = ojson::parse(read_whole_file(plan.string()).value_or(""));
        } catch (const nlohmann::json::exception& e) {
            throw InputError(fmt::format("{}: unreadable ({})", plan.string(), e.what()));
        }
        // The study file may have moved: compare everything but its path.
        have.erase("study_file");
        ojson cmp = want;
        cmp.erase("study_file");
        if (have != cmp)
            throw InputError(fmt::format("{}: holds a different study (other base case, design, factors or "
                                         "seeds than {}); use a new output directory, or --overwrite to "
                                         "replace that study (only the files rheodem wrote are removed)",
                                         plan.string(), st.file));
        if (!allow_existing)
            throw InputError(fmt::format("{}: already holds this study; use --resume to run its unfinished "
                                         "cases, or --overwrite to start it again", dir));
        return;
    } else {
        // No plan: an empty directory, or (shards starting at once) what another shard of this
        // study is creating. Anything else is not ours to write into.
        std::vector<std::string> ours, theirs;
        for (const std::string& rel : directory_entries(dir)) (is_study_output(rel) ? ours : theirs).push_back(rel);
        if (!ours.empty() && !allow_existing)
            throw InputError(fmt::format("{}: not a study directory (no study.json) but it holds {}: rheodem "
                                         "removes only what it wrote; move them or choose another directory",
                                         dir, name_list(ours)));
        if (!theirs.empty() && !overwrite)
            throw InputError(fmt::format("{}: the study directory is not empty (it holds {}); choose another "
                                         "directory, or give --overwrite to write the study beside them "
                                         "(they are left as they are)", dir, name_list(theirs)));
    }
    std::error_code ec;
    fs::create_directories(d / "cases", ec);
    if (ec) throw InputError(fmt::format("cannot create the study directory {}: {}", dir, ec.message()));
    write_file_atomic(plan.string(), want.dump(2) + "\n");
}

}  // namespace rheo::study
