// shear_cell_output.cpp: see shear_cell_output.h.
#include "ft4/shear_cell_output.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/csv.h"
#include "io/atomic_file.h"

namespace rheo {

namespace {

void check_size(const YieldLocus& y, const std::vector<double>& pre) {
    if (pre.size() != y.points.size())
        throw std::invalid_argument(fmt::format("shear cell output: {} failure points but {} pre-shear stresses",
                                                y.points.size(), pre.size()));
}

nlohmann::ordered_json kpa(double pa) {
    return std::isfinite(pa) ? nlohmann::ordered_json(pa * 1e-3) : nlohmann::ordered_json(nullptr);
}
nlohmann::ordered_json num(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
std::string field(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string(); }

}  // namespace

nlohmann::ordered_json shear_cell_json(const YieldLocus& y, const std::vector<double>& pre_shear_shear_stress) {
    check_size(y, pre_shear_shear_stress);
    nlohmann::ordered_json j;
    to_json(j, y);
    for (std::size_t i = 0; i < y.points.size(); ++i)
        j["points"][i]["pre_shear_shear_stress_kPa"] = kpa(pre_shear_shear_stress[i]);
    return j;
}

std::string shear_cell_csv(const YieldLocus& y, const std::vector<double>& pre_shear_shear_stress) {
    check_size(y, pre_shear_shear_stress);
    std::string text = csv_row({"point", "normal_stress_kPa", "shear_stress_kPa", "pre_shear_shear_stress_kPa"});
    for (std::size_t i = 0; i < y.points.size(); ++i) {
        CsvRecord rec;
        rec.add_raw(fmt::format("{}", i + 1)).add_raw(field(y.points[i].normal_stress * 1e-3));
        rec.add_raw(field(y.points[i].shear_stress * 1e-3)).add_raw(field(pre_shear_shear_stress[i] * 1e-3));
        text += rec.line();
    }
    return text;
}

void write_shear_cell_csv(const std::string& path, const YieldLocus& y,
                          const std::vector<double>& pre_shear_shear_stress) {
    write_file_atomic(path, shear_cell_csv(y, pre_shear_shear_stress));
}

void add_shear_cell_responses(nlohmann::ordered_json& summary, const YieldLocus& y) {
    summary["cohesion_kPa"] = kpa(y.cohesion);
    summary["ffc"] = num(y.ffc);
    summary["unconfined_yield_strength_kPa"] = kpa(y.unconfined_yield_strength);
    summary["major_principal_stress_kPa"] = kpa(y.major_principal_stress);
    summary["angle_internal_friction_deg"] = num(y.angle_internal_friction_deg);
}

}  // namespace rheo
