// models.h: the contact model table, the one place where contact sub-models and their per-pair
// keys are declared.
//
// A case picks one sub-model per family ([contact] normal, tangential, cohesion, rolling) and
// gives per-pair values ([pairs.A-B] keys). Both are declared once, here:
//   kPairKeys        every [pairs] key: name, unit, range, default, where compile() puts it in
//                    PairParams, how coarse-graining scales it, whether it is cohesion that the
//                    fill turns off, whether it can change a settled bed, its LIGGGHTS name;
//   k*Models         per family, one line per sub-model: enum value, kernel type, name, and the
//                    [pairs] keys its kernel reads.
// Everything else reads these: the case reader (names, keys, ranges, defaults, the resolved
// echo, the warning for a key no selected model reads; config/load_config.cpp), make_pair_params
// (model/compile.cpp), export-liggghts (run/liggghts_export.cpp), coarse-graining
// (config/read_population.cpp), the fill's without_cohesion() and the studies' "does this key
// change the bed" (study/study_file.cpp); contact/registry.h instantiates the kernels.
// Adding a model (docs/architecture.md "Adding a contact model"): its kernel header, its enum
// value and line here (plus a kPairKeys line for a new key), and its test.
//
// The runtime view (contact_table()) holds these built-in entries and any registered with
// register_pair_key / register_sub_model (a model outside src/contact, such as the test tree's
// toy model in tests/test_contact_table.cpp); register before the first case is read.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string_view>
#include <tuple>
#include <vector>

#include "contact/cohesion_jkr.h"
#include "contact/cohesion_none.h"
#include "contact/cohesion_sjkr.h"
#include "contact/cohesion_sjkr2.h"
#include "contact/contact_types.h"
#include "contact/rolling_cdt.h"
#include "contact/rolling_epsd.h"
#include "contact/rolling_epsd2.h"
#include "contact/rolling_epsd3.h"
#include "contact/rolling_none.h"
#include "contact/tangential_history.h"

namespace rheo {

enum class NormalModel : int { hertz };
enum class TangentialModel : int { none, history };
enum class CohesionModel : int { none, sjkr, sjkr2, jkr };
enum class RollingModel : int { none, cdt, epsd, epsd2, epsd3 };

struct ContactModels {
    NormalModel normal = NormalModel::hertz;
    TangentialModel tangential = TangentialModel::history;
    CohesionModel cohesion = CohesionModel::none;
    RollingModel rolling = RollingModel::none;
};

// The [contact] key of each family; `family_name(f)` is that key.
enum class Family : int { normal, tangential, cohesion, rolling };
inline constexpr std::array<std::string_view, 4> kFamilyNames = {"normal", "tangential", "cohesion",
                                                                 "rolling"};
inline constexpr std::string_view family_name(Family f) { return kFamilyNames[static_cast<int>(f)]; }

// The enum value of family f in m.
inline constexpr int model_id(const ContactModels& m, Family f) {
    switch (f) {
        case Family::normal: return static_cast<int>(m.normal);
        case Family::tangential: return static_cast<int>(m.tangential);
        case Family::cohesion: return static_cast<int>(m.cohesion);
        case Family::rolling: return static_cast<int>(m.rolling);
    }
    return -1;
}

// ---- per-pair keys

// Allowed interval of a key (an end at +-infinity is open-ended).
struct Bounds {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;
    static constexpr Bounds non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
    static constexpr Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
    static constexpr Bounds open_closed(double a, double b) { return {a, b, true, false}; }
};

// How coarse-graining (particles.coarse_grain, particles/coarse_grain.h) scales a key of the
// pairs that involve the particle material: unchanged, or as the cohesion energy density
// (x s with cohesion = "bond_number", x 1 with "stress").
enum class CoarseGrainRule { unchanged, cohesion };

// Whether a study may share a settled bed between cases that differ in this key
// (study::bed_relevant_key): never, or when the fill settles without cohesion.
enum class BedEffect { always, unless_fill_off };

struct PairKey {
    std::string_view name;        // key of a [pairs.A-B] table
    std::string_view unit;        // "-", "J/m^3", ... (docs/config.md)
    std::string_view what;        // what it is, in range messages ("sliding friction")
    double def = 0.0;             // default of a pair the case adds (and of the export)
    Bounds range;                 // allowed values
    bool required = false;        // a pair the case adds must give it
    double PairKeys::*field = nullptr;  // where it goes in PairConfig / PairParams, or
    int slot = -1;                //   PairKeys::extra[slot] when field is null
    CoarseGrainRule coarse_grain = CoarseGrainRule::unchanged;
    bool fill_off = false;        // cohesion: 0 while the fill settles (particles.fill.cohesion = false)
    BedEffect bed = BedEffect::always;
    std::string_view liggghts;    // property/global name written by export-liggghts ("": none)

    constexpr double& of(PairKeys& k) const { return field ? k.*field : k.extra[slot]; }
    constexpr double of(const PairKeys& k) const { return field ? k.*field : k.extra[slot]; }
};

// Every built-in [pairs] key, in reading (and export) order.
inline constexpr PairKey kPairKeys[] = {
    {.name = "restitution", .unit = "-", .what = "restitution", .def = 0.5,
     .range = Bounds::open_closed(0.0, 1.0), .required = true, .field = &PairKeys::restitution,
     .liggghts = "coefficientRestitution"},
    {.name = "friction", .unit = "-", .what = "sliding friction", .def = 0.5,
     .range = Bounds::non_negative(), .required = true, .field = &PairKeys::friction,
     .liggghts = "coefficientFriction"},
    {.name = "rolling_friction", .unit = "-", .what = "rolling friction", .def = 0.0,
     .range = Bounds::non_negative(), .field = &PairKeys::rolling_friction,
     .liggghts = "coefficientRollingFriction"},
    {.name = "rolling_damping", .unit = "-", .what = "viscous rolling damping ratio", .def = 0.3,
     .range = Bounds::non_negative(), .field = &PairKeys::rolling_damping, .liggghts = {}},
    {.name = "rolling_stiffness", .unit = "-", .what = "epsd3 stiffness prefactor", .def = 2.25,
     .range = Bounds::positive(), .field = &PairKeys::rolling_stiffness, .liggghts = {}},
    {.name = "cohesion_energy_density", .unit = "J/m^3", .what = "cohesion energy density in J/m^3",
     .def = 0.0, .range = Bounds::non_negative(), .field = &PairKeys::cohesion_energy_density,
     .coarse_grain = CoarseGrainRule::cohesion, .fill_off = true, .bed = BedEffect::unless_fill_off,
     .liggghts = "cohesionEnergyDensity"},
    // Not scaled by coarse-graining (no rule for JKR yet). Its JKR range still widens the
    // neighbour search of the fill, but only touching entries enter the sums, in row order
    // (docs/step.md), so the settled bed does not depend on it.
    {.name = "surface_energy", .unit = "J/m^2", .what = "JKR surface energy in J/m^2", .def = 0.0,
     .range = Bounds::non_negative(), .field = &PairKeys::surface_energy, .fill_off = true,
     .bed = BedEffect::unless_fill_off, .liggghts = {}},
};

// ---- sub-models

inline constexpr std::size_t kMaxModelKeys = 4;

// One sub-model: enum value Id, kernel type, the name a case gives, the [pairs] keys it reads.
template <auto Id, class Kernel>
struct SubModel {
    static constexpr auto id = Id;
    using kernel = Kernel;
    std::string_view name;
    std::array<std::string_view, kMaxModelKeys> keys{};
};

// Normal force is Hertz, evaluated through the cohesion model (contact/contact_law.h); its
// `restitution` is read by every cohesion model's damping, so it is listed with hertz.
inline constexpr std::tuple kNormalModels{
    SubModel<NormalModel::hertz, HertzNormal>{"hertz", {"restitution"}},
};
inline constexpr std::tuple kTangentialModels{
    SubModel<TangentialModel::none, TangentialNone>{"none"},
    SubModel<TangentialModel::history, TangentialHistory>{"history", {"friction"}},
};
inline constexpr std::tuple kCohesionModels{
    SubModel<CohesionModel::none, CohesionNone>{"none"},
    SubModel<CohesionModel::sjkr, CohesionSjkr>{"sjkr", {"cohesion_energy_density"}},
    SubModel<CohesionModel::sjkr2, CohesionSjkr2>{"sjkr2", {"cohesion_energy_density"}},
    SubModel<CohesionModel::jkr, CohesionJkr>{"jkr", {"surface_energy"}},
};
inline constexpr std::tuple kRollingModels{
    SubModel<RollingModel::none, RollingNone>{"none"},
    SubModel<RollingModel::cdt, RollingCdt>{"cdt", {"rolling_friction"}},
    SubModel<RollingModel::epsd, RollingEpsd>{"epsd", {"rolling_friction", "rolling_damping"}},
    SubModel<RollingModel::epsd2, RollingEpsd2>{"epsd2", {"rolling_friction"}},
    SubModel<RollingModel::epsd3, RollingEpsd3>{"epsd3",
                                                {"rolling_friction", "rolling_damping", "rolling_stiffness"}},
};

namespace table_detail {

template <class Tuple>
inline constexpr std::size_t kSize = std::tuple_size_v<std::remove_cvref_t<Tuple>>;

// The names of a family table, indexed by enum value.
template <auto& Table>
constexpr auto names() {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
        return std::array<std::string_view, sizeof...(I)>{std::get<I>(Table).name...};
    }(std::make_index_sequence<kSize<decltype(Table)>>{});
}

// The enum values of a family table, in table order.
template <auto& Table>
constexpr auto ids() {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
        using T = std::remove_cvref_t<decltype(Table)>;
        using E = std::remove_cv_t<decltype(std::tuple_element_t<0, T>::id)>;
        return std::array<E, sizeof...(I)>{std::tuple_element_t<I, T>::id...};
    }(std::make_index_sequence<kSize<decltype(Table)>>{});
}

// Entry i has enum value i (so the name of value v is names()[v]) and no two names repeat.
template <auto& Table>
constexpr bool ids_match_positions() {
    const auto v = ids<Table>();
    const auto n = names<Table>();
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (static_cast<std::size_t>(v[i]) != i) return false;
        for (std::size_t j = 0; j < i; ++j)
            if (n[i] == n[j]) return false;
    }
    return true;
}

constexpr bool is_pair_key(std::string_view k) {
    for (const PairKey& p : kPairKeys)
        if (p.name == k) return true;
    return false;
}

// Every key a model of the table lists is declared in kPairKeys.
template <auto& Table>
constexpr bool keys_declared() {
    constexpr auto lists = [&]<std::size_t... I>(std::index_sequence<I...>) {
        return std::array<std::array<std::string_view, kMaxModelKeys>, sizeof...(I)>{std::get<I>(Table).keys...};
    }(std::make_index_sequence<kSize<decltype(Table)>>{});
    for (const auto& keys : lists)
        for (std::string_view k : keys)
            if (!k.empty() && !is_pair_key(k)) return false;
    return true;
}

constexpr bool pair_keys_consistent() {
    for (std::size_t i = 0; i < std::size(kPairKeys); ++i) {
        const PairKey& k = kPairKeys[i];
        if ((k.field == nullptr) == (k.slot < 0)) return false;  // a field or a slot
        if (k.bed == BedEffect::unless_fill_off && !k.fill_off) return false;
        if (!(k.def >= k.range.lo && k.def <= k.range.hi)) return false;
        for (std::size_t j = 0; j < i; ++j)
            if (kPairKeys[j].name == k.name) return false;
    }
    return true;
}

}  // namespace table_detail

static_assert(table_detail::ids_match_positions<kNormalModels>(), "kNormalModels: entry i must be enum value i");
static_assert(table_detail::ids_match_positions<kTangentialModels>(), "kTangentialModels: entry i must be enum value i");
static_assert(table_detail::ids_match_positions<kCohesionModels>(), "kCohesionModels: entry i must be enum value i");
static_assert(table_detail::ids_match_positions<kRollingModels>(), "kRollingModels: entry i must be enum value i");
static_assert(table_detail::keys_declared<kNormalModels>() && table_detail::keys_declared<kTangentialModels>() &&
                  table_detail::keys_declared<kCohesionModels>() && table_detail::keys_declared<kRollingModels>(),
              "a model lists a [pairs] key that kPairKeys does not declare");
static_assert(table_detail::pair_keys_consistent(), "kPairKeys: a key is inconsistent (see pair_keys_consistent)");

// Names by enum value, derived from the tables above (the static_asserts tie them to the enums).
inline constexpr auto kNormalNames = table_detail::names<kNormalModels>();
inline constexpr auto kTangentialNames = table_detail::names<kTangentialModels>();
inline constexpr auto kCohesionNames = table_detail::names<kCohesionModels>();
inline constexpr auto kRollingNames = table_detail::names<kRollingModels>();

// Name of a built-in enum value from its names array ("?" for a value beyond it).
template <class Enum, std::size_t N>
std::string_view model_name(const std::array<std::string_view, N>& names, Enum e) {
    const auto i = static_cast<std::size_t>(e);
    return i < N ? names[i] : std::string_view("?");
}

// ---- the runtime view: built-in entries plus registered ones

struct SubModelInfo {
    Family family = Family::normal;
    int id = 0;                    // enum value
    std::string_view name;
    std::vector<std::string_view> keys;  // [pairs] keys it reads
};

struct ContactTable {
    std::vector<PairKey> keys;          // kPairKeys, then registered keys
    std::vector<SubModelInfo> models;   // the k*Models entries, then registered ones

    const PairKey* key(std::string_view name) const;
    const SubModelInfo* model(Family f, std::string_view name) const;
    const SubModelInfo* model(Family f, int id) const;
    std::vector<std::string_view> names(Family f) const;  // in table order
    // The name of the selected model of family f ("?" if none is registered with that value).
    std::string_view name_of(const ContactModels& m, Family f) const;
    // True if a model selected in m reads `key`.
    bool used(const ContactModels& m, std::string_view key) const;
    // The models that read `key`, as `family = "name"` items ("rolling = \"epsd\", ...").
    std::string users(std::string_view key) const;
    // The models m selects in the families that have a model reading `key`, as above.
    std::string selected(const ContactModels& m, std::string_view key) const;
    // Every key at its default (a pair the case adds).
    PairKeys defaults() const;
};

const ContactTable& contact_table();

// Adds a key / a sub-model (throws std::logic_error if the name, the slot or the enum value is
// taken). For models outside src/contact; call before any case is read.
void register_pair_key(const PairKey& key);
void register_sub_model(Family f, int id, std::string_view name, std::vector<std::string_view> keys);

// Registers the entries of a family table that the runtime view does not have yet (a table
// extended with std::tuple_cat, see tests/test_contact_table.cpp).
template <auto& Table>
void register_sub_models(Family f) {
    std::apply([&](const auto&... m) {
        auto add = [&](int id, std::string_view name, const auto& keys) {
            if (contact_table().model(f, id)) return;
            std::vector<std::string_view> k;
            for (std::string_view s : keys)
                if (!s.empty()) k.push_back(s);
            register_sub_model(f, id, name, std::move(k));
        };
        (add(static_cast<int>(std::remove_cvref_t<decltype(m)>::id), m.name, m.keys), ...);
    }, Table);
}

// The parameters with every key the fill turns off (PairKey::fill_off: the cohesion) at 0.
void without_cohesion(PairParams& p);

}  // namespace rheo
