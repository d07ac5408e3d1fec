// compressibility.h: the FT4 compressibility test's evaluation (docs/ft4-modules.md section 1).
// The vented piston holds the split bed at a sequence of normal stresses; at each step the bed
// height h is read once the piston has stopped. With the split volume V0 = A h0 (A the vessel
// bore area, h0 the split height) and V = A h:
//   compressibility CPS = 100 (V0 - V) / V0   [%]     bulk density = m / V   [kg/m^3]
// (the FT4's own definition is recalled, not verified: docs/ft4-modules.md, tag [R]).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

namespace rheo {

struct CompressionStep { double normal_stress = 0; double height = 0; };  // [Pa], [m] bed height when steady
struct CompressionPoint { double normal_stress = 0, height = 0, compressibility_pct = 0, bulk_density = 0; }; // [Pa] [m] [%] [kg/m^3]
struct CompressibilityResult { double initial_height = 0, initial_bulk_density = 0; std::vector<CompressionPoint> points; };

// V0 = area * initial_height (the split volume), V = area * height; CPS = 100 (V0 - V) / V0.
// `mass` [kg] is the split mass, `vessel_area` [m^2] the bore area. The points keep the order of
// `steps`. Throws std::invalid_argument (naming the argument and its value) when initial_height,
// mass or vessel_area is not finite and > 0, or a step's height is not finite and > 0 or its
// normal stress not finite: these come from the program, never from the user's input.
CompressibilityResult compressibility(double initial_height, double mass, double vessel_area,
                                      const std::vector<CompressionStep>& steps);

// {"initial_height_mm", "initial_bulk_density_kg_per_m3", "steps": [{"normal_stress_kPa",
// "height_mm", "compressibility_pct", "bulk_density_kg_per_m3"}]} (compressibility_output.h adds
// each step's hold time and steady flag).
void to_json(nlohmann::ordered_json& j, const CompressibilityResult& r);

}  // namespace rheo
