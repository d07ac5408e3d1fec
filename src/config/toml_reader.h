// toml_reader.h: typed, range-checked reading of a TOML case with full key tracking.
//
// Every value is read through a TomlReader so that three things come for free:
//   - errors name the file, the line, the dotted key, the value and what is allowed;
//   - every key read (with its default if absent) is recorded into `resolved()`, the fully
//     resolved configuration that manifest.json echoes;
//   - after reading, check_unknown() reports any key of the file that nothing asked for
//     (a misspelt key is an error, not silently ignored).
// A Section is a view of one table by its dotted path ("pairs.particle-particle"); an absent
// table reads as all defaults.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "config/range.h"
#include "core/vec3.h"

namespace rheo {

class TomlReader;

// One element of an array that may mix numbers, strings and booleans (a study's categorical
// factor levels and list-design values).
struct Scalar {
    enum class Kind { number, string, boolean };
    Kind kind = Kind::number;
    double number = 0;   // Kind::number
    std::string text;    // Kind::string: the string; Kind::boolean: "true" or "false"
};

class Section {
public:
    Section(TomlReader* reader, const toml::table* table, std::string path)
        : reader_(reader), table_(table), path_(std::move(path)) {}

    bool present() const { return table_ != nullptr; }
    bool has(std::string_view key) const;
    const std::string& path() const { return path_; }
    std::string key_path(std::string_view key) const;

    double number(std::string_view key, double def, const Range& range = Range::any(),
                  std::string_view what = {}) const;
    std::int64_t integer(std::string_view key, std::int64_t def, const Range& range = Range::any(),
                         std::string_view what = {}) const;
    bool boolean(std::string_view key, bool def) const;
    std::string string(std::string_view key, const std::string& def) const;
    // A string that must be one of `allowed`.
    std::string choice(std::string_view key, const std::string& def,
                       const std::vector<std::string_view>& allowed) const;
    // Three numbers [x, y, z], each finite and in `range` (a component's allowed interval).
    Vec3 vec3(std::string_view key, const Vec3& def, const Range& range = Range::any(),
              std::string_view what = {}) const;
    // An array of numbers, each in `range`.
    std::vector<double> number_list(std::string_view key, const std::vector<double>& def,
                                    const Range& range) const;
    // An array of rows, each an array of exactly `columns` numbers ([[x, y, z, r], ...]).
    std::vector<std::vector<double>> number_rows(std::string_view key, std::size_t columns) const;
    // An array of strings (may be empty).
    std::vector<std::string> string_list(std::string_view key,
                                         const std::vector<std::string>& def) const;
    // A non-empty array of numbers, strings and booleans in any mix (empty vector if absent).
    std::vector<Scalar> scalar_list(std::string_view key) const;
    // Required variants: error if absent.
    double required_number(std::string_view key, const Range& range,
                           std::string_view what = {}) const;
    Vec3 required_vec3(std::string_view key, const Range& range = Range::any(),
                       std::string_view what = {}) const;

    Section section(std::string_view key) const;           // sub-table (maybe absent)
    std::vector<std::string> table_keys() const;           // keys of sub-tables, file order
    std::vector<Section> array_of_tables(std::string_view key) const;

    // "FILE:LINE" of this key (of the table if the key is absent), as errors name it.
    std::string where(std::string_view key) const;

    // An error at this key: "FILE:LINE: key 'a.b.c' ...". Throws InputError.
    [[noreturn]] void fail(std::string_view key, const std::string& msg) const;

private:
    const toml::node* node(std::string_view key) const;
    void record(std::string_view key, nlohmann::json value) const;

    TomlReader* reader_;
    const toml::table* table_;
    std::string path_;
};

class TomlReader {
public:
    TomlReader(const toml::table& root, std::string file) : root_(root), file_(std::move(file)) {}

    Section root() { return Section(this, &root_, ""); }
    const std::string& file() const { return file_; }
    const nlohmann::json& resolved() const { return resolved_; }

    // Any key in the file that no Section read: InputError naming the first one.
    void check_unknown() const;

    // Location text "FILE:LINE" of a node (FILE is "--set" for command-line overrides).
    std::string where(const toml::node* node) const;

private:
    friend class Section;
    void check_table(const toml::table& t, const std::string& path) const;

    const toml::table& root_;
    std::string file_;
    std::set<std::string> known_;   // dotted paths read (leaves and tables)
    nlohmann::json resolved_ = nlohmann::json::object();
};

// Applies one `--set key=value` override to a parsed table (creating tables on the way). A line
// break anywhere in it is an InputError (TOML would read the rest as other keys, or drop it).
// The value is parsed as TOML ("0.5", "true", "[0,0,1]", "\"hertz\"") and, failing that, taken
// as a bare string. A component name[i] is element i of an array of tables ([[name]]) the case
// has: --set particles.spheres[0].radius=0.002. InputError if the key is malformed, crosses a
// non-table or names an element the case does not have.
void apply_override(toml::table& root, const std::string& assignment);

// The value of the dotted key ("pairs.particle-particle.friction") in a resolved configuration
// (TomlReader::resolved()), or nullptr if it has none.
const nlohmann::json* resolved_at(const nlohmann::json& resolved, const std::string& key);

// Reads and parses the TOML file `path` (`what` names it in messages: "study file"); a syntax
// error is an InputError "FILE:LINE: description".
toml::table parse_toml_file(const std::string& path, const char* what);

// The required `base_case` key of section s of the file `file` (a study or calibration file):
// absolute, or relative to the file's folder; it must name a regular file. Returns the absolute,
// normalised path. `role` ends the "required" message ("every run starts from").
std::string base_case_path(const Section& s, const std::string& file, const char* role);

}  // namespace rheo
