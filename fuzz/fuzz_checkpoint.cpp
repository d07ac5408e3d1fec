// fuzz_checkpoint.cpp: decode_checkpoint + restore_state on arbitrary bytes, against the case of
// tests/corpus/checkpoint_base (the seed corpus are checkpoints of that case). The checksum test
// is skipped so that mutated files reach the record parser and the shape checks; a file that
// passes them must give a state make_state accepts.
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/load_config.h"
#include "core/error.h"
#include "io/checkpoint.h"
#include "model/model.h"

namespace {

const rheo::Model& model() {
    static const rheo::Model m = [] {
        const char* text = R"(
[run]
dt = 1e-5
steps = 400
threads = 1
[[walls]]
name = "floor"
kind = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
[[particles.spheres]]
position = [0, 0, 0.001]
radius = 0.001
[[particles.spheres]]
position = [0.0025, 0, 0.0012]
radius = 0.001
)";
        return rheo::compile(rheo::load_config_string(text, "<fuzz base case>").config).model;
    }();
    return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const rheo::Model& m = model();
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        rheo::Checkpoint c = rheo::decode_checkpoint(bytes, "<fuzz>", false);
        rheo::restore_state(m, std::move(c.state), "<fuzz>");
    } catch (const rheo::InputError&) {
    }
    return 0;
}
