// stress_key.cpp: see stress_key.h.
#include "ft4/stress_key.h"

#include <fmt/format.h>

namespace rheo {

std::string stress_key(double normal_stress) {
    std::string s = fmt::format("{:g}", normal_stress * 1e-3);
    for (char& ch : s)
        if (ch == '.') ch = 'p';
    return s + "kPa";
}

}  // namespace rheo
