// settling_case.h: the small case of the command-line tests (test_cli.cpp, test_data_safety.cpp):
// 50 spheres of 2 mm settling in the 25 mm vessel for 0.02 s (2000 steps of 1e-5 s), a second or
// less. The [output] section is the test's own (appended). random_bore_fill is its fill, also
// used by other tests (test_mesh_engine.cpp, test_particle_file.cpp).
#pragma once

#include <string>

namespace rheo::test {

// A [particles.random] table: `count` spheres of 2 mm placed at random in the 25 mm vessel's
// bore (radius 12.5 mm) from the floor to z_max (TOML text of a number, m).
inline std::string random_bore_fill(int count, const std::string& z_max) {
    return "[particles.random]\nregion = \"cylinder\"\nradius_region = 0.0125\nz_min = 0.0\nz_max = " + z_max +
           "\ncount = " + std::to_string(count) + "\ndiameter = 0.002\n";
}

inline const std::string kSettlingCase = R"(
[run]
dt = 1e-5
duration = 0.02
[vessel]
preset = "ft4-25mm"
)" + random_bore_fill(50, "0.02");

}  // namespace rheo::test
