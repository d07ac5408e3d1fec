// indices.cpp: see indices.h.
#include "ft4/indices.h"

namespace rheo {

Ft4Indices compute_indices(const std::vector<TraverseResult>& traverses, double split_mass,
                           double split_volume, bool specific_energy) {
    Ft4Indices idx;
    auto test_energy = [&](int number) -> std::optional<double> {
        for (const auto& t : traverses)
            if (t.kind == "test" && t.test_number == number) return t.energy * 1e3;
        return std::nullopt;
    };
    for (const auto& t : traverses)
        if (t.kind == "test" && t.down) idx.flow_energy_mJ = t.energy * 1e3;
    const auto e1 = test_energy(1), e7 = test_energy(7), e8 = test_energy(8), e11 = test_energy(11);
    if (e7) idx.bfe_mJ = *e7;
    if (e1 && e7 && *e1 != 0) idx.si = *e7 / *e1;
    if (e8 && e11 && *e8 != 0) idx.fri = *e11 / *e8;
    if (split_mass > 0 && split_volume > 0) idx.cbd_g_per_mL = (split_mass * 1e3) / (split_volume * 1e6);
    if (specific_energy && split_mass > 0) {
        std::vector<double> ups;
        for (const auto& t : traverses)
            if (t.kind == "test-up") ups.push_back(t.energy * 1e3);
        if (ups.size() >= 2)
            idx.se_mJ_per_g = 0.5 * (ups[ups.size() - 1] + ups[ups.size() - 2]) / (split_mass * 1e3);
    }
    return idx;
}

void to_json(nlohmann::ordered_json& j, const Ft4Indices& idx) {
    j = nlohmann::ordered_json::object();
    auto put = [&](const char* k, const std::optional<double>& v) {
        if (v) j[k] = *v;
    };
    put("flow_energy_mJ", idx.flow_energy_mJ);
    put("bfe_mJ", idx.bfe_mJ);
    put("si", idx.si);
    put("fri", idx.fri);
    put("se_mJ_per_g", idx.se_mJ_per_g);
    put("cbd_g_per_mL", idx.cbd_g_per_mL);
}

}  // namespace rheo
