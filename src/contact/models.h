// models.h: the names of the contact sub-models a case can select.
//
// A case picks one sub-model per family ([contact] normal, tangential, cohesion, rolling). The
// enum values are the keys of the kernel table in contact/registry.h; the strings are what the
// case file says. Adding a model: add its enum value and name here, its kernel header, and its
// line in registry.h. Nothing else changes.
#pragma once

#include <array>
#include <optional>
#include <string_view>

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

inline constexpr std::array<std::string_view, 1> kNormalNames = {"hertz"};
inline constexpr std::array<std::string_view, 2> kTangentialNames = {"none", "history"};
inline constexpr std::array<std::string_view, 4> kCohesionNames = {"none", "sjkr", "sjkr2", "jkr"};
inline constexpr std::array<std::string_view, 5> kRollingNames = {"none", "cdt", "epsd", "epsd2",
                                                                  "epsd3"};

// Name -> enum; nullopt for an unknown name (the config reader reports it with the allowed list).
template <class Enum, std::size_t N>
std::optional<Enum> model_from_name(const std::array<std::string_view, N>& names,
                                    std::string_view name) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == name) return static_cast<Enum>(i);
    return std::nullopt;
}

template <class Enum, std::size_t N>
std::string_view model_name(const std::array<std::string_view, N>& names, Enum e) {
    return names[static_cast<std::size_t>(e)];
}

}  // namespace rheo
