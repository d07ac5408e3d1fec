// law_kernels.h: the batch functions of contact laws registered at run time.
//
// The force stages instantiate their batches (dynamics/contact_batches.h, dynamics/mesh_batch.h)
// for every built-in combination of sub-models and find them at compile time (contact/registry.h);
// a combination with a model from outside src/ is registered here, with its law's facts for
// compile() (contact/registered_laws.h), by register_contact_law<Law>
// (dynamics/register_contact_law.h), and found next: compute_pair_forces, compute_wall_forces and
// compute_mesh_forces still make one indirect call per batch of rows, none per contact.
// Register before the first case is compiled (nothing here is locked).
#pragma once

#include "contact/registered_laws.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo {

// A batch: rows [begin, end) of one force stage with one contact law.
using BatchFn = void (*)(const Model& m, State& s, int begin, int end);

struct LawKernels {
    BatchFn pair = nullptr;       // batches::pair_batch<Law>
    BatchFn wall = nullptr;       // batches::wall_batch<Law>
    BatchFn mesh = nullptr;       // mesh_batches::mesh_batch<Law>
    BatchFn pair_avx2 = nullptr;  // the four-lane forms where PairLawX4<Law>::kAvailable, else null
    BatchFn wall_avx2 = nullptr;
};

// Registers the law (register_law: throws std::logic_error if the combination has kernels
// already or names a model the contact table lacks) and its batches (every scalar one given).
void register_law_kernels(RegisteredLaw law, const LawKernels& kernels);

// The batches of a registered combination, or null (a built-in one is never registered).
const LawKernels* registered_kernels(const ContactModels& m);

}  // namespace rheo
