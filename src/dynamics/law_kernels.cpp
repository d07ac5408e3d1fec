// law_kernels.cpp: see law_kernels.h.
#include "dynamics/law_kernels.h"

#include <deque>
#include <stdexcept>
#include <utility>

namespace rheo {

namespace {

struct Entry {
    ContactModels models;
    LawKernels kernels;
};

std::deque<Entry>& entries() {
    static std::deque<Entry> e;  // a deque: the pointers registered_kernels() returns stay valid
    return e;
}

}  // namespace

const char* lane_kernel_name(LaneKernel k) {
    switch (k) {
        case LaneKernel::avx2_x4: return "avx2 x4";
        case LaneKernel::avx512_x4: return "avx512 x4";
        case LaneKernel::avx512_x8: return "avx512 x8";
    }
    return "?";
}

void register_law_kernels(RegisteredLaw law, const LawKernels& kernels) {
    bool paired = true;
    for (const LaneBatches& l : kernels.lanes) paired = paired && !l.pair == !l.wall;
    if (!kernels.pair || !kernels.wall || !kernels.mesh || !paired)
        throw std::logic_error("register_law_kernels: a scalar batch is missing, or one of a lane form's two");
    const ContactModels models = law.models;
    register_law(std::move(law));  // throws for a combination that has kernels already
    entries().push_back({models, kernels});
}

const LawKernels* registered_kernels(const ContactModels& m) {
    for (const Entry& e : entries())
        if (same_combination(e.models, m)) return &e.kernels;
    return nullptr;
}

}  // namespace rheo
