// registered_laws.cpp: see registered_laws.h.
#include "contact/registered_laws.h"

#include <deque>
#include <stdexcept>
#include <string>

#include "contact/registry.h"

namespace rheo {

namespace {

std::deque<RegisteredLaw>& laws() {
    static std::deque<RegisteredLaw> l;  // a deque: the pointers registered_law() returns stay valid
    return l;
}

std::string describe(const ContactModels& m) {
    std::string out;
    for (Family f : {Family::tangential, Family::cohesion, Family::rolling})
        out += (out.empty() ? "" : ", ") + std::string(family_name(f)) + " = \"" +
               std::string(contact_table().name_of(m, f)) + "\" (" + std::to_string(model_id(m, f)) + ")";
    return out;
}

}  // namespace

void register_law(RegisteredLaw law) {
    const ContactModels& m = law.models;
    for (Family f : {Family::tangential, Family::cohesion, Family::rolling})
        if (!contact_table().model(f, model_id(m, f)))
            throw std::logic_error("register_law: " + describe(m) + ": the " + std::string(family_name(f)) +
                                   " model is not in the contact table (register_sub_model it first)");
    if (has_kernels(m))
        throw std::logic_error("register_law: " + describe(m) + " has kernels already");
    if (law.history_slots < 0 || law.mirror_signs.size() != static_cast<std::size_t>(law.history_slots) ||
        !law.interaction_range)
        throw std::logic_error("register_law: " + describe(m) + ": inconsistent history or no interaction range");
    laws().push_back(std::move(law));
}

const RegisteredLaw* registered_law(const ContactModels& m) {
    for (const RegisteredLaw& l : laws())
        if (same_combination(l.models, m)) return &l;
    return nullptr;
}

}  // namespace rheo
