// registry.h: the one place that maps model enums to kernel types.
//
// Every combination of (tangential, cohesion, rolling) listed here is instantiated by the force
// stage (dynamics/contact_dispatch.h) into a table of batch functions, one indirect call per
// batch of contacts, none per contact. To add a sub-model: write its kernel header, add its enum
// value and name in contact/models.h, and add one specialisation and one list entry below.
#pragma once

#include <type_traits>
#include <utility>
#include <vector>

#include "contact/cohesion_jkr.h"
#include "contact/cohesion_none.h"
#include "contact/cohesion_sjkr.h"
#include "contact/cohesion_sjkr2.h"
#include "contact/contact_law.h"
#include "contact/models.h"
#include "contact/rolling_cdt.h"
#include "contact/rolling_epsd.h"
#include "contact/rolling_epsd2.h"
#include "contact/rolling_epsd3.h"
#include "contact/rolling_none.h"
#include "contact/tangential_history.h"

namespace rheo {

template <TangentialModel> struct TangentialKernel;
template <> struct TangentialKernel<TangentialModel::none> { using type = TangentialNone; };
template <> struct TangentialKernel<TangentialModel::history> { using type = TangentialHistory; };

template <CohesionModel> struct CohesionKernel;
template <> struct CohesionKernel<CohesionModel::none> { using type = CohesionNone; };
template <> struct CohesionKernel<CohesionModel::sjkr> { using type = CohesionSjkr; };
template <> struct CohesionKernel<CohesionModel::sjkr2> { using type = CohesionSjkr2; };
template <> struct CohesionKernel<CohesionModel::jkr> { using type = CohesionJkr; };

template <RollingModel> struct RollingKernel;
template <> struct RollingKernel<RollingModel::none> { using type = RollingNone; };
template <> struct RollingKernel<RollingModel::cdt> { using type = RollingCdt; };
template <> struct RollingKernel<RollingModel::epsd> { using type = RollingEpsd; };
template <> struct RollingKernel<RollingModel::epsd2> { using type = RollingEpsd2; };
template <> struct RollingKernel<RollingModel::epsd3> { using type = RollingEpsd3; };

// The models that have kernels; compile() rejects a combination not covered here.
inline constexpr TangentialModel kTangentialKernels[] = {TangentialModel::none,
                                                         TangentialModel::history};
inline constexpr CohesionModel kCohesionKernels[] = {CohesionModel::none, CohesionModel::sjkr,
                                                     CohesionModel::sjkr2, CohesionModel::jkr};
inline constexpr RollingModel kRollingKernels[] = {RollingModel::none, RollingModel::cdt,
                                                   RollingModel::epsd, RollingModel::epsd2,
                                                   RollingModel::epsd3};

template <TangentialModel T, CohesionModel C, RollingModel R>
using LawOf = ContactLaw<typename TangentialKernel<T>::type, typename CohesionKernel<C>::type,
                         typename RollingKernel<R>::type>;

}  // namespace rheo

namespace rheo {

// Calls f(std::integral_constant<Enum, v>{}) for the entry of `list` equal to `value`; returns
// false if `value` is not in the list (no kernel for it).
template <auto& list, class F, std::size_t... I>
bool dispatch_enum_impl(auto value, F&& f, std::index_sequence<I...>) {
    bool found = false;
    ((list[I] == value ? (f(std::integral_constant<std::remove_cv_t<std::remove_reference_t<decltype(list[I])>>, list[I]>{}), found = true)
                       : false),
     ...);
    return found;
}
template <auto& list, class F>
bool dispatch_enum(auto value, F&& f) {
    constexpr std::size_t n = sizeof(list) / sizeof(list[0]);
    return dispatch_enum_impl<list>(value, std::forward<F>(f), std::make_index_sequence<n>{});
}

// True if the registry has kernels for every model of the combination.
inline bool has_kernels(const ContactModels& m) {
    auto nop = [](auto) {};
    return dispatch_enum<kTangentialKernels>(m.tangential, nop) &&
           dispatch_enum<kCohesionKernels>(m.cohesion, nop) &&
           dispatch_enum<kRollingKernels>(m.rolling, nop);
}

// History doubles per contact of the combination (0 if it has no kernels).
inline int history_slots(const ContactModels& m) {
    int slots = 0;
    dispatch_enum<kTangentialKernels>(m.tangential, [&](auto t) {
        dispatch_enum<kCohesionKernels>(m.cohesion, [&](auto c) {
            dispatch_enum<kRollingKernels>(m.rolling, [&](auto r) {
                slots = LawOf<decltype(t)::value, decltype(c)::value, decltype(r)::value>::kHistorySlots;
            });
        });
    });
    return slots;
}

// Sign per history slot when a pair's order is swapped (ContactLaw::mirror_signs).
inline std::vector<double> history_mirror_signs(const ContactModels& m) {
    std::vector<double> signs;
    dispatch_enum<kTangentialKernels>(m.tangential, [&](auto t) {
        dispatch_enum<kCohesionKernels>(m.cohesion, [&](auto c) {
            dispatch_enum<kRollingKernels>(m.rolling, [&](auto r) {
                using Law = LawOf<decltype(t)::value, decltype(c)::value, decltype(r)::value>;
                signs.assign(Law::kHistorySlots, 1.0);
                Law::mirror_signs(signs.data());
            });
        });
    });
    return signs;
}

// How far beyond touching (delta < 0) the cohesion model can act for a pair [m].
inline double interaction_range(CohesionModel model, const PairParams& p, double r_eff) {
    double range = 0.0;
    dispatch_enum<kCohesionKernels>(model, [&](auto c) {
        range = CohesionKernel<decltype(c)::value>::type::interaction_range(p, r_eff);
    });
    return range;
}

}  // namespace rheo

namespace rheo {

template <class T>
struct TypeTag {
    using type = T;
};

// Calls f(TypeTag<Law>{}) with the contact law of the combination; false if none registered.
template <class F>
bool dispatch_law(const ContactModels& m, F&& f) {
    bool found = false;
    dispatch_enum<kTangentialKernels>(m.tangential, [&](auto t) {
        dispatch_enum<kCohesionKernels>(m.cohesion, [&](auto c) {
            dispatch_enum<kRollingKernels>(m.rolling, [&](auto r) {
                f(TypeTag<LawOf<decltype(t)::value, decltype(c)::value, decltype(r)::value>>{});
                found = true;
            });
        });
    });
    return found;
}

}  // namespace rheo
