// load_config.h: case file (TOML) + command-line overrides -> Config.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.h"

namespace rheo {

struct LoadedConfig {
    Config config;
    nlohmann::json resolved;  // every key with its value after defaults (for manifest.json)
};

// Reads `path`, applies each "key=value" of `overrides` in order, checks every value and
// rejects unknown keys. Throws InputError (exit code 2) with file, line, key, value and range.
// `from_bed`: the bed comes from a saved bed file (--from-bed), so an FT4 program skips its fill
// and settle steps.
LoadedConfig load_config_file(const std::string& path, const std::vector<std::string>& overrides,
                              bool from_bed = false);

// Same from TOML text (tests, and studies that build cases in memory). `name` labels messages.
LoadedConfig load_config_string(const std::string& toml_text, const std::string& name,
                                const std::vector<std::string>& overrides = {},
                                bool from_bed = false);

// The paper's Table 1 materials (particle, blade, vessel) and their pair table.
std::vector<MaterialConfig> default_materials();
std::vector<PairConfig> default_pairs();

}  // namespace rheo
