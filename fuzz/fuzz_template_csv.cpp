// fuzz_template_csv.cpp: read_template_csv + make_template (clump templates from CSV, the union's
// mass properties) on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "fuzz_input_file.h"
#include "particles/clump_template.h"
#include "particles/template_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = rheo::fuzz::scratch_file(".csv", data, size);
    try {
        const rheo::RawTemplate raw = rheo::read_template_csv(path);
        if (raw.radii.size() <= 64) rheo::make_template("fuzz", raw.offsets, raw.radii, 0.5);
    } catch (const rheo::InputError&) {
    }
    return 0;
}
