// fuzz_stl.cpp: read_stl on arbitrary bytes (ASCII and binary STL). InputError is the expected
// answer to a malformed file; anything else (a crash, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "fuzz_input_file.h"
#include "mesh/stl.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = rheo::fuzz::scratch_file(".stl", data, size);
    try {
        rheo::read_stl(path, 1e-3);
    } catch (const rheo::InputError&) {
    }
    return 0;
}
