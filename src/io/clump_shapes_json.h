// clump_shapes_json.h: the compiled clump shapes of a model as JSON (summary.json
// "clump_shapes"): per shape its members, sizes, union volume, principal moments and sphericity.
#pragma once

#include <nlohmann/json.hpp>

#include "model/model.h"

namespace rheo {

nlohmann::json clump_shapes_json(const Model& m);

}  // namespace rheo
