// compressibility_output.cpp: see compressibility_output.h.
#include "ft4/compressibility_output.h"

#include <stdexcept>

#include <fmt/format.h>

#include "core/csv.h"
#include "ft4/stress_key.h"
#include "io/atomic_file.h"

namespace rheo {

namespace {

void check_sizes(const CompressibilityResult& r, const std::vector<bool>& steady, const std::vector<double>& hold) {
    if (steady.size() != r.points.size() || hold.size() != r.points.size())
        throw std::invalid_argument(fmt::format("compressibility output: {} steps but {} steady flags and {} hold "
                                                "times", r.points.size(), steady.size(), hold.size()));
}

}  // namespace

nlohmann::ordered_json compressibility_json(const CompressibilityResult& r, const std::vector<bool>& steady,
                                            const std::vector<double>& hold_time_s) {
    check_sizes(r, steady, hold_time_s);
    nlohmann::ordered_json j;
    to_json(j, r);
    for (std::size_t i = 0; i < r.points.size(); ++i) {
        j["steps"][i]["hold_time_s"] = hold_time_s[i];
        j["steps"][i]["steady"] = static_cast<bool>(steady[i]);
    }
    return j;
}

std::string compressibility_csv(const CompressibilityResult& r, const std::vector<bool>& steady,
                                const std::vector<double>& hold_time_s) {
    check_sizes(r, steady, hold_time_s);
    std::string text = csv_row({"normal_stress_kPa", "height_mm", "compressibility_pct", "bulk_density_kg_per_m3",
                                "hold_time_s", "steady"});
    for (std::size_t i = 0; i < r.points.size(); ++i) {
        const CompressionPoint& p = r.points[i];
        CsvRecord rec;
        rec.add_raw(fmt::format("{:.9g}", p.normal_stress * 1e-3)).add_raw(fmt::format("{:.9g}", p.height * 1e3));
        rec.add_raw(fmt::format("{:.9g}", p.compressibility_pct)).add_raw(fmt::format("{:.9g}", p.bulk_density));
        rec.add_raw(fmt::format("{:.9g}", hold_time_s[i])).add_raw(steady[i] ? "true" : "false");
        text += rec.line();
    }
    return text;
}

void write_compressibility_csv(const std::string& path, const CompressibilityResult& r,
                               const std::vector<bool>& steady, const std::vector<double>& hold_time_s) {
    write_file_atomic(path, compressibility_csv(r, steady, hold_time_s));
}

void add_compressibility_responses(nlohmann::ordered_json& summary, const CompressibilityResult& r) {
    for (const auto& p : r.points)
        summary["compressibility_pct_at_" + stress_key(p.normal_stress)] = p.compressibility_pct;
    if (!r.points.empty()) {
        const CompressionPoint& last = r.points.back();
        summary["bulk_density_at_" + stress_key(last.normal_stress) + "_kg_per_m3"] = last.bulk_density;
    }
}

}  // namespace rheo
