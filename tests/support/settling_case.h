// settling_case.h: the small case of the command-line tests (test_cli.cpp, test_data_safety.cpp):
// 50 spheres of 2 mm settling in the 25 mm vessel for 0.02 s (2000 steps of 1e-5 s), a second or
// less. The [output] section is the test's own (appended). random_bore_fill is its fill, also
// used by other tests (test_mesh_engine.cpp, test_particle_file.cpp); random_cylinder_fill the
// same in a narrower cylinder (test_checkpoint.cpp, test_resume.cpp, test_spatial_sort.cpp).
#pragma once

#include <string>

namespace rheo::test {

// A [particles.random] table: `count` particles of `diameter` placed at random in a cylinder
// about the z axis of radius `radius` from z_min to z_max (TOML texts of numbers, m), with the
// keys `extra` (TOML lines, e.g. a clump shape) after them.
inline std::string random_cylinder_fill(int count, const std::string& radius, const std::string& z_min,
                                        const std::string& z_max, const std::string& diameter = "0.002",
                                        const std::string& extra = "") {
    return "[particles.random]\nregion = \"cylinder\"\nradius_region = " + radius + "\nz_min = " + z_min +
           "\nz_max = " + z_max + "\ncount = " + std::to_string(count) + "\ndiameter = " + diameter + "\n" + extra;
}

// `count` spheres of 2 mm placed at random in the 25 mm vessel's whole bore (radius 12.5 mm)
// from the floor to z_max (TOML text of a number, m).
inline std::string random_bore_fill(int count, const std::string& z_max) {
    return random_cylinder_fill(count, "0.0125", "0.0", z_max);
}

inline const std::string kSettlingCase = R"(
[run]
dt = 1e-5
duration = 0.02
[vessel]
preset = "ft4-25mm"
)" + random_bore_fill(50, "0.02");

}  // namespace rheo::test
