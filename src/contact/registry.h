// registry.h: the kernel types of the contact model table (contact/models.h), at compile time.
//
// Every combination of (tangential, cohesion, rolling) in the table is instantiated by the force
// stage (dynamics/contact_forces.cpp, dynamics/mesh_forces.cpp) into a table of batch functions,
// one indirect call per batch of contacts, none per contact. Nothing here lists models: a model
// is added by its line in contact/models.h. A combination with a model outside the table (a
// model in the test tree) is registered at run time (dynamics/register_contact_law.h), and the
// functions below that compile() asks find it after the built-in ones.
#pragma once

#include <type_traits>
#include <utility>
#include <vector>

#include "contact/contact_law.h"
#include "contact/models.h"
#include "contact/registered_laws.h"

namespace rheo {

template <class T>
struct TypeTag {
    using type = T;
};

namespace registry_detail {

// The kernel of the entry of `Table` whose enum value is Id.
template <auto& Table, auto Id, std::size_t I = 0>
struct KernelOf {
    using Entry = std::tuple_element_t<I, std::remove_cvref_t<decltype(Table)>>;
    using type = typename std::conditional_t<Entry::id == Id, TypeTag<typename Entry::kernel>,
                                             KernelOf<Table, Id, I + 1>>::type;
};

// Calls f(TypeTag<Kernel>{}) for the entry of `Table` whose enum value is `value`; false if
// there is none (no kernel for it).
template <auto& Table, class F>
bool dispatch_kernel(auto value, F&& f) {
    using T = std::remove_cvref_t<decltype(Table)>;
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
        bool found = false;
        ((std::tuple_element_t<I, T>::id == value
              ? (f(TypeTag<typename std::tuple_element_t<I, T>::kernel>{}), found = true)
              : false),
         ...);
        return found;
    }(std::make_index_sequence<std::tuple_size_v<T>>{});
}

}  // namespace registry_detail

template <TangentialModel M> struct TangentialKernel : registry_detail::KernelOf<kTangentialModels, M> {};
template <CohesionModel M> struct CohesionKernel : registry_detail::KernelOf<kCohesionModels, M> {};
template <RollingModel M> struct RollingKernel : registry_detail::KernelOf<kRollingModels, M> {};

// The models that have kernels, in table order.
inline constexpr auto kTangentialKernels = table_detail::ids<kTangentialModels>();
inline constexpr auto kCohesionKernels = table_detail::ids<kCohesionModels>();
inline constexpr auto kRollingKernels = table_detail::ids<kRollingModels>();

// The contact law of enum values (T, C, R) in the family tables given (a test passes extended
// ones), and in the built-in tables.
template <auto& Tangential, auto& Cohesion, auto& Rolling, TangentialModel T, CohesionModel C, RollingModel R>
using LawIn = ContactLaw<typename registry_detail::KernelOf<Tangential, T>::type,
                         typename registry_detail::KernelOf<Cohesion, C>::type,
                         typename registry_detail::KernelOf<Rolling, R>::type>;
template <TangentialModel T, CohesionModel C, RollingModel R>
using LawOf = LawIn<kTangentialModels, kCohesionModels, kRollingModels, T, C, R>;

// Calls f(TypeTag<Law>{}) with the contact law of the combination from the family tables given
// (a test passes extended ones); false if one of its models has no kernel there.
template <auto& Tangential, auto& Cohesion, auto& Rolling, class F>
bool dispatch_law_in(const ContactModels& m, F&& f) {
    bool found = false;
    registry_detail::dispatch_kernel<Tangential>(m.tangential, [&](auto t) {
        registry_detail::dispatch_kernel<Cohesion>(m.cohesion, [&](auto c) {
            registry_detail::dispatch_kernel<Rolling>(m.rolling, [&](auto r) {
                f(TypeTag<ContactLaw<typename decltype(t)::type, typename decltype(c)::type,
                                     typename decltype(r)::type>>{});
                found = true;
            });
        });
    });
    return found;
}

// The same over the built-in tables: the combinations the force stage instantiates.
template <class F>
bool dispatch_law(const ContactModels& m, F&& f) {
    return dispatch_law_in<kTangentialModels, kCohesionModels, kRollingModels>(m, std::forward<F>(f));
}

// True if the built-in tables have kernels for every model of the combination.
inline bool has_builtin_kernels(const ContactModels& m) {
    return dispatch_law(m, [](auto) {});
}

// The facts compile() needs of the combination's law, from the built-in tables or, for a
// combination registered at run time (contact/registered_laws.h), from its registration.

// True if the combination has kernels: built in, or registered.
inline bool has_kernels(const ContactModels& m) {
    return has_builtin_kernels(m) || registered_law(m) != nullptr;
}

// History doubles per contact of the combination (0 if it has no kernels).
inline int history_slots(const ContactModels& m) {
    int slots = 0;
    if (dispatch_law(m, [&](auto law) { slots = decltype(law)::type::kHistorySlots; })) return slots;
    const RegisteredLaw* r = registered_law(m);
    return r ? r->history_slots : 0;
}

// Sign per history slot when a pair's order is swapped (ContactLaw::mirror_signs).
inline std::vector<double> history_mirror_signs(const ContactModels& m) {
    std::vector<double> signs;
    const bool builtin = dispatch_law(m, [&](auto law) {
        using Law = typename decltype(law)::type;
        signs.assign(Law::kHistorySlots, 1.0);
        Law::mirror_signs(signs.data());
    });
    if (!builtin)
        if (const RegisteredLaw* r = registered_law(m)) signs = r->mirror_signs;
    return signs;
}

// How far beyond touching (delta < 0) the cohesion model of the combination can act for a
// pair [m]: the built-in cohesion kernel's range, else the registered law's (0 if neither).
inline double interaction_range(const ContactModels& m, const PairParams& p, double r_eff) {
    double range = 0.0;
    if (registry_detail::dispatch_kernel<kCohesionModels>(m.cohesion, [&](auto c) {
            range = decltype(c)::type::interaction_range(p, r_eff);
        }))
        return range;
    const RegisteredLaw* r = registered_law(m);
    return r ? r->interaction_range(p, r_eff) : 0.0;
}

}  // namespace rheo
