// template_csv.h: user clump templates from a CSV file or from case-file lists.
//
// CSV format (one member sphere per row):
//   # comment lines start with '#'; blank lines are skipped
//   # unit: mm            <- optional, before the header: m (default), mm or um
//   x,y,z,r               <- header: exactly these four names, any order, case-insensitive
//   0.0, 0.0, 0.0, 0.5
//   0.6, 0.0, 0.0, 0.5
// Offsets in any frame (make_template moves them to the principal frame), radii > 0. Errors name
// the file, the line, the column, the value and what is allowed.
// Case-file lists: offsets = [[x,y,z], ...], radii = [...], in metres; errors name key[index].
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "particles/clump_template.h"

namespace rheo {

struct RawTemplate {
    std::vector<Vec3> offsets;  // [m]
    std::vector<double> radii;  // [m]
};

RawTemplate read_template_csv(const std::string& path);

// `key` names the case-file table, e.g. "particles.templates[0]" -> "...offsets[2]".
RawTemplate raw_template_from_lists(const std::vector<std::array<double, 3>>& offsets,
                                    const std::vector<double>& radii, const std::string& key);

// read_template_csv + make_template (no ideal shape: sphericity_ideal = NaN).
ClumpTemplate template_from_csv(const std::string& name, const std::string& path);

}  // namespace rheo
