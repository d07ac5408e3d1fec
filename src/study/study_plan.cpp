// study_plan.cpp: see study_plan.h.
#include "study/study_plan.h"

#include <map>

#include <fmt/format.h>

#include "core/error.h"

namespace rheo::study {

Study study_from_plan(const nlohmann::json& j, const std::string& where) {
    Study st;
    try {
        st.file = j.value("study_file", std::string());
        st.name = j.at("study").get<std::string>();
        st.base_case = j.at("base_case").get<std::string>();
        st.master_seed = j.at("master_seed").get<std::uint64_t>();
        st.replicates = j.at("replicates").get<int>();
        st.seeds = j.value("seeds", std::string("common"));
        st.reuse_beds = j.value("reuse_beds", true);
        st.overrides = j.value("set", std::vector<std::string>{});
        st.design = j.at("design").get<std::string>();
        st.defining_relation = j.value("defining_relation", std::vector<std::string>{});
        st.resolution = j.value("resolution", 0);
        for (const auto& f : j.at("factors")) {
            Factor x;
            x.key = f.at("key").get<std::string>();
            x.label = f.value("label", x.key);
            x.levels = f.value("levels", std::vector<double>{});
            x.min = f.value("min", 0.0);
            x.max = f.value("max", 0.0);
            x.base = f.value("base", 0.0);
            x.log_scale = f.value("log", false);
            x.integer = f.value("integer", false);
            if (f.contains("categories")) {
                x.categories = f.at("categories").get<std::vector<std::string>>();
                bool boolean = !x.categories.empty();
                for (const auto& c : x.categories) boolean = boolean && (c == "true" || c == "false");
                x.type = boolean ? Factor::Type::boolean : Factor::Type::string;
            }
            st.factors.push_back(x);
        }
        std::map<int, std::vector<double>> points;
        int index = 0;
        for (const auto& c : j.at("cases")) {
            Case k;
            k.index = index++;
            k.id = c.at("id").get<std::string>();
            k.point = c.at("point").get<int>();
            k.replicate = c.at("replicate").get<int>();
            k.seed = c.at("seed").get<std::uint64_t>();
            k.values = c.at("values").get<std::vector<double>>();
            k.overrides = c.at("overrides").get<std::vector<std::string>>();
            if (k.values.size() != st.factors.size())
                throw InputError(fmt::format("{}: case {} has {} factor values for {} factors", where, k.id,
                                             k.values.size(), st.factors.size()));
            points.emplace(k.point, k.values);
            st.cases.push_back(k);
        }
        for (const auto& [p, v] : points) st.points.push_back(v);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: not a readable study plan ({})", where, e.what()));
    }
    return st;
}

}  // namespace rheo::study
