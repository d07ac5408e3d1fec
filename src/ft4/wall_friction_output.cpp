// wall_friction_output.cpp: see wall_friction_output.h.
#include "ft4/wall_friction_output.h"

#include <cmath>

#include <fmt/format.h>

#include "core/csv.h"
#include "ft4/stress_key.h"
#include "io/atomic_file.h"

namespace rheo {

namespace {

nlohmann::ordered_json num(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}
std::string field(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string(); }

}  // namespace

nlohmann::ordered_json wall_friction_json(const WallFrictionResult& r, const std::string& wall_material) {
    nlohmann::ordered_json body;
    to_json(body, r);
    nlohmann::ordered_json j;
    j["wall_material"] = wall_material;
    for (auto it = body.begin(); it != body.end(); ++it) j[it.key()] = it.value();
    return j;
}

std::string wall_friction_csv(const WallFrictionResult& r) {
    std::string text = csv_row({"point", "normal_stress_kPa", "shear_stress_kPa", "wall_friction_angle_deg"});
    for (std::size_t i = 0; i < r.points.size(); ++i) {
        const WallFrictionPoint& p = r.points[i];
        CsvRecord rec;
        rec.add_raw(fmt::format("{}", i + 1)).add_raw(field(p.normal_stress * 1e-3));
        rec.add_raw(field(p.shear_stress * 1e-3)).add_raw(field(p.angle_deg));
        text += rec.line();
    }
    return text;
}

void write_wall_friction_csv(const std::string& path, const WallFrictionResult& r) {
    write_file_atomic(path, wall_friction_csv(r));
}

void add_wall_friction_responses(nlohmann::ordered_json& summary, const WallFrictionResult& r) {
    summary["wall_friction_angle_deg"] = num(r.locus_angle_deg);
    for (const auto& p : r.points)
        summary["wall_friction_angle_deg_at_" + stress_key(p.normal_stress)] = num(p.angle_deg);
}

}  // namespace rheo
