// simulation.h: a compiled case and its state, the unit tests and the run driver work with.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/load_config.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo {

struct Simulation {
    const CompiledCase compiled;  // as compiled: what moves a mesh body is its drive in `state`
    State state;

    const Model& model() const { return compiled.model; }
    // Advances up to `steps` steps; stops early (returns false) on a numerical failure.
    bool advance(std::int64_t steps);
};

// Compiles and allocates. Throws InputError on bad input.
Simulation make_simulation(const Config& config);

// From TOML text (tests): load_config_string + make_simulation.
Simulation make_simulation_from_toml(const std::string& toml_text,
                                     const std::vector<std::string>& overrides = {});

}  // namespace rheo
