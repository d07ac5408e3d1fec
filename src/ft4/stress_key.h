// stress_key.h: the normal stress part of the per-step summary keys of the FT4 modules
// (docs/ft4-modules.md "summary.json"): the stress in kPa formatted as {:g} with '.' written 'p'
// and "kPa" appended: 15000 Pa -> "15kPa", 500 Pa -> "0p5kPa", 1250 Pa -> "1p25kPa".
#pragma once

#include <string>

namespace rheo {

std::string stress_key(double normal_stress);  // [Pa]

}  // namespace rheo
