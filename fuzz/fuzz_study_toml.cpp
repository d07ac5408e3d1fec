// fuzz_study_toml.cpp: load_study (the study file reader, its designs and the per-point case
// check) on arbitrary bytes; the study's base case is a tiny valid case next to the scratch file.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "fuzz_input_file.h"
#include "study/study_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = rheo::fuzz::scratch_file(".toml", data, size);
    static const bool base_written = [&] {
        const auto base = std::filesystem::path(path).parent_path() / "base.toml";
        std::ofstream(base) << "[run]\ndt = 1e-5\nsteps = 10\n[[particles.spheres]]\n"
                               "position = [0, 0, 0.01]\nradius = 1e-3\n";
        return true;
    }();
    (void)base_written;
    try {
        rheo::study::load_study(path);
    } catch (const rheo::InputError&) {
    }
    return 0;
}
