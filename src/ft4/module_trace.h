// module_trace.h: the time traces of the shear cell and wall friction tests, shear_trace.csv and
// wall_friction_trace.csv (docs/ft4-modules.md "Traces"): one row per recorded sample, columns
//   time_s, phase, step, normal_stress_Pa, shear_stress_Pa, head_height_mm, head_angle_deg
// `phase` names the program part ("consolidation", "pre-shear", "shear", "wall", ...: the
// program's own labels), `step` the shear or stress step it belongs to (1-based; 0 outside one).
#pragma once

#include <string>
#include <vector>

namespace rheo {

struct ModuleTraceSample {
    double time = 0;          // [s] simulated time
    std::string phase;
    int step = 0;
    double normal_stress = 0; // [Pa] measured on the head
    double shear_stress = 0;  // [Pa] from the head torque (shear_stress_of_torque)
    double head_height = 0;   // [m] head face above the vessel floor
    double head_angle = 0;    // [rad] head rotation since the test started
};

// The header line and one row (each with its LF), for a writer that streams the trace.
std::string module_trace_csv_header();
std::string module_trace_csv_row(const ModuleTraceSample& s);

// The whole trace, written atomically (io/atomic_file.h; IoError on failure).
void write_module_trace_csv(const std::string& path, const std::vector<ModuleTraceSample>& samples);

}  // namespace rheo
