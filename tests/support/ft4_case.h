// ft4_case.h: the small FT4 case texts of the end-to-end tests (test_ft4_program.cpp,
// test_resume.cpp, test_ft4_clumps.cpp, test_checkpoint.cpp, study_case.h): one thread, SJKR
// cohesion and EPSD2 rolling in the 25 mm vessel.
#pragma once

#include <string>

namespace rheo::test {

// [run] with `run_keys` (lines "key = value\n") and one thread, the contact models and the
// vessel; `rest` (the particles, meshes, program, output) appended.
inline std::string ft4_case(const std::string& run_keys, const std::string& rest) {
    return "\n[run]\n" + run_keys +
           "threads = 1\n"
           "[contact]\n"
           "cohesion = \"sjkr\"\n"
           "rolling = \"epsd2\"\n"
           "[vessel]\n"
           "preset = \"ft4-25mm\"\n" +
           rest;
}

// The small bed of test_ft4_program.cpp: 300 spheres of 2 mm filled, dt = 1.5e-5 s; `rest`
// appended (a [program] table, [output]).
inline std::string small_bed_case(const std::string& rest) {
    return ft4_case("dt = 1.5e-5\n", "[particles.fill]\ncount = 300\ndiameter = 0.002\n" + rest);
}

// A custom program of one downward traverse from the bed top + 1 mm to 3 mm at the given helix
// angle.
inline std::string one_traverse(double angle) {
    return "[program]\npreset = \"custom\"\nstop_height = 0.003\nstart_clearance = 0.001\n"
           "[[program.step]]\nkind = \"traverse\"\nlabel = \"test\"\ntest_number = 1\n"
           "direction = \"down\"\nhelix_angle_deg = " + std::to_string(angle) + "\n";
}

// The first two steps of a custom program that fills its own bed: fill, then settle.
inline const char* kFillAndSettleSteps = R"([[program.step]]
kind = "fill"
[[program.step]]
kind = "settle"
)";

}  // namespace rheo::test
