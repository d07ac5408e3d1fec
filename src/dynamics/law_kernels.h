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

// The lane forms of the pair and wall batches (dynamics/contact_batches.h, where
// PairLawLanes<Law>::kAvailable): four lanes for AVX2, four and eight lanes for AVX-512
// (F + DQ + VL; GCC builds only). Same bits as the scalar batches.
enum class LaneKernel { avx2_x4, avx512_x4, avx512_x8 };
inline constexpr int kLaneKernels = 3;

// "avx2 x4", "avx512 x4", "avx512 x8" (the profile's and the bench's name of the pair kernel).
const char* lane_kernel_name(LaneKernel k);

struct LaneBatches {
    BatchFn pair = nullptr;  // null where the law or the build has no such form
    BatchFn wall = nullptr;
};

struct LawKernels {
    BatchFn pair = nullptr;  // batches::pair_batch<Law>
    BatchFn wall = nullptr;  // batches::wall_batch<Law>
    BatchFn mesh = nullptr;  // mesh_batches::mesh_batch<Law>
    LaneBatches lanes[kLaneKernels] = {};  // batches::lane_batches<Law>(), indexed by LaneKernel
};

// Registers the law (register_law: throws std::logic_error if the combination has kernels
// already or names a model the contact table lacks) and its batches (every scalar one given,
// each lane form with both its pair and its wall batch or neither).
void register_law_kernels(RegisteredLaw law, const LawKernels& kernels);

// The batches of a registered combination, or null (a built-in one is never registered).
const LawKernels* registered_kernels(const ContactModels& m);

}  // namespace rheo
