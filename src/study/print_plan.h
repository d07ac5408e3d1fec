// print_plan.h: `rheodem study FILE --dry-run`: the plan of a loaded (so fully checked) study as
// text: design, factors and their levels, and each case with its overrides.
#pragma once

#include <ostream>

#include "study/study_file.h"

namespace rheo::study {

void print_plan(const Study& st, std::ostream& out);

}  // namespace rheo::study
