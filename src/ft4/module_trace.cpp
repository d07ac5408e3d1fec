// module_trace.cpp: see module_trace.h.
#include "ft4/module_trace.h"

#include <numbers>

#include <fmt/format.h>

#include "core/csv.h"
#include "io/atomic_file.h"

namespace rheo {

std::string module_trace_csv_header() {
    return csv_row({"time_s", "phase", "step", "normal_stress_Pa", "shear_stress_Pa", "head_height_mm",
                    "head_angle_deg"});
}

std::string module_trace_csv_row(const ModuleTraceSample& s) {
    CsvRecord rec;
    rec.add_raw(fmt::format("{:.9g}", s.time)).add(s.phase).add_raw(fmt::format("{}", s.step));
    rec.add_raw(fmt::format("{:.9g}", s.normal_stress)).add_raw(fmt::format("{:.9g}", s.shear_stress));
    rec.add_raw(fmt::format("{:.9g}", s.head_height * 1e3));
    rec.add_raw(fmt::format("{:.9g}", s.head_angle * 180.0 / std::numbers::pi));
    return rec.line();
}

void write_module_trace_csv(const std::string& path, const std::vector<ModuleTraceSample>& samples) {
    std::string text = module_trace_csv_header();
    for (const auto& s : samples) text += module_trace_csv_row(s);
    write_file_atomic(path, text);
}

}  // namespace rheo
