// print_plan.cpp: see print_plan.h.
#include "study/print_plan.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "study/factor_level.h"

namespace rheo::study {

void print_plan(const Study& st, std::ostream& out) {
    out << fmt::format("study '{}' ({}): base case {}\n", st.name, st.file, st.base_case);
    out << fmt::format("design {}: {} points x {} replicates = {} cases, seeds {}, master_seed {}\n", st.design,
                       st.points.size(), st.replicates, st.cases.size(), st.seeds, st.master_seed);
    for (std::size_t j = 0; j < st.factors.size(); ++j) {
        const Factor& f = st.factors[j];
        std::vector<std::string> lv;  // the values the design uses, in order of first use
        for (const auto& point : st.points) {
            const std::string t = level_text(f, point[j]);
            if (std::find(lv.begin(), lv.end(), t) == lv.end()) lv.push_back(t);
        }
        const char* type = f.type == Factor::Type::number ? "number" : f.type == Factor::Type::string ? "string" : "boolean";
        if (lv.size() <= 12)
            out << fmt::format("  factor {} = {} ({}): {}\n", f.label, f.key, type, fmt::join(lv, ", "));
        else
            out << fmt::format("  factor {} = {} ({}): {} values in [{}, {}]\n", f.label, f.key, type, lv.size(),
                               level_text(f, f.min), level_text(f, f.max));
    }
    for (const auto& c : st.cases)
        out << fmt::format("  {} seed {}: --set {}\n", c.id, c.seed, fmt::join(c.overrides, " --set "));
    out << "dry run: every design point passed the case reader; nothing was run\n";
}

}  // namespace rheo::study
