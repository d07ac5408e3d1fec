// factor_level.h: a study factor's design value as text: the shortest round-trip decimal of a
// numeric factor, the level text of a categorical one (stats/design.h Factor::Type), and the
// `--set key=value` override a case gets for it (a TOML string for a string factor).
#pragma once

#include <string>

#include "stats/design.h"

namespace rheo::study {

// A study factor is the design factor of stats/design.h.
using stats::Factor;

// "0.05" for a numeric factor, "cube" / "true" for a categorical one (value = level index).
std::string level_text(const Factor& f, double value);

// "key=0.05", "key=3" (integer factors), "key=\"cube\"" (string factors), "key=true".
std::string factor_override(const Factor& f, double value);

// The index of `text` among f.categories, appending it when absent.
int category_index(Factor& f, const std::string& text);

}  // namespace rheo::study
