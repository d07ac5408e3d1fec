// simulation.cpp: see simulation.h.
#include "run/simulation.h"

#include "step/initial_forces.h"
#include "step/step.h"

namespace rheo {

bool Simulation::advance(std::int64_t steps) {
    const Model& m = compiled.model;
    for (std::int64_t k = 0; k < steps; ++k) {
        step(m, state);
        if (state.diag.failed) return false;
    }
    return true;
}

Simulation make_simulation(const Config& config) {
    Simulation sim{compile(config), State{}};
    sim.state = make_state(sim.compiled.model, sim.compiled.particles);
    compute_initial_forces(sim.compiled.model, sim.state);
    return sim;
}

Simulation make_simulation_from_toml(const std::string& toml_text,
                                     const std::vector<std::string>& overrides) {
    return make_simulation(load_config_string(toml_text, "<test case>", overrides).config);
}

}  // namespace rheo
