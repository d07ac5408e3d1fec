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

void register_law_kernels(RegisteredLaw law, const LawKernels& kernels) {
    if (!kernels.pair || !kernels.wall || !kernels.mesh || !kernels.pair_avx2 != !kernels.wall_avx2)
        throw std::logic_error("register_law_kernels: a scalar batch is missing, or one of the two four-lane ones");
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
