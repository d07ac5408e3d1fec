// triangle_loads.h: where on a mesh body the particles push, for the VTK snapshots: the force of
// the particles on each triangle and the contacts per triangle, read from the mesh contact slots
// of the last force pass (State::mesh). Nothing is added to the step: the slots already hold each
// contact's force and triangle, so a snapshot sums them afterwards, serially in particle order
// (the order of sum_body_loads, dynamics/mesh_forces.h), and the triangle forces of a body add
// up to its MeshBodyState::force to rounding.
#pragma once

#include <vector>

#include "state/state.h"

namespace rheo {

struct TriangleLoads {
    std::vector<double> fx, fy, fz;  // [N] (triangles) force of the particles on the triangle, world
    std::vector<int> contacts;       // (triangles) particle contacts on the triangle
};

// The loads on each of body `body`'s `triangles` triangles; `out` is resized only when its size
// differs (a snapshot series sizes it once).
void triangle_loads(const State& s, int body, std::size_t triangles, TriangleLoads& out);

// Contacts of each particle in the last force pass (n entries, resized only when the size
// differs): touching particle pairs (counted for both partners), walls and mesh triangles.
void particle_contact_counts(const State& s, std::vector<int>& out);

}  // namespace rheo
