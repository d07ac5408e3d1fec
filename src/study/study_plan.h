// study_plan.h: a Study read back from a study directory's plan (study.json, plan_json()), so
// that `rheodem analyze` and `rheodem report` work on the directory alone: after the study file
// was edited or moved, and on an archived copy (examples/paper/results/).
//
// What the plan holds is restored: name, base case, seeds, design, factors (key, label, levels,
// range, scale, categories) and every case (id, point, replicate, seed, values, overrides).
// Not restored: the cases' bed groups (bed_key), which only running needs.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "study/study_file.h"

namespace rheo::study {

// `plan` as written by plan_json(); `where` names it in errors. InputError when a key is missing
// or of the wrong type.
Study study_from_plan(const nlohmann::json& plan, const std::string& where);

}  // namespace rheo::study
