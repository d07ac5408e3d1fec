// toml_reader.cpp: see toml_reader.h. Messages follow one shape:
//   case.toml:12: key 'pairs.particle-particle.friction' = -0.1: must be >= 0 (friction)
#include "config/toml_reader.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "core/input_file.h"

namespace rheo {

namespace {

std::string join_path(const std::string& base, std::string_view key) {
    return base.empty() ? std::string(key) : base + "." + std::string(key);
}

std::string type_name(const toml::node& n) {
    switch (n.type()) {
        case toml::node_type::table: return "table";
        case toml::node_type::array: return "array";
        case toml::node_type::string: return "string";
        case toml::node_type::integer: return "integer";
        case toml::node_type::floating_point: return "float";
        case toml::node_type::boolean: return "boolean";
        default: return "date/time";
    }
}

// Sets resolved[a][b][c] = value for a dotted path "a.b.c" (array elements "x[2]" become keys).
void json_set(nlohmann::json& root, const std::string& path, nlohmann::json value) {
    nlohmann::json* cur = &root;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = path.find('.', start);
        const std::string part = path.substr(start, dot == std::string::npos ? dot : dot - start);
        if (dot == std::string::npos) {
            (*cur)[part] = std::move(value);
            return;
        }
        cur = &(*cur)[part];
        if (!cur->is_object()) *cur = nlohmann::json::object();
        start = dot + 1;
    }
}

}  // namespace

std::string TomlReader::where(const toml::node* node) const {
    if (node == nullptr) return file_;
    const auto& src = node->source();
    std::string f = src.path ? *src.path : file_;
    if (f.empty()) f = file_;
    if (src.begin.line == 0) return f;
    return fmt::format("{}:{}", f, src.begin.line);
}

void TomlReader::check_table(const toml::table& t, const std::string& path) const {
    for (const auto& [k, v] : t) {
        const std::string p = join_path(path, k.str());
        if (!known_.count(p)) {
            throw InputError(fmt::format("{}: unknown key '{}' (see docs/config.md for the keys "
                                         "of this section)", where(&v), p));
        }
        if (const auto* sub = v.as_table()) check_table(*sub, p);
        if (const auto* arr = v.as_array()) {
            for (std::size_t i = 0; i < arr->size(); ++i)
                if (const auto* st = (*arr)[i].as_table())
                    check_table(*st, fmt::format("{}[{}]", p, i));
        }
    }
}

void TomlReader::check_unknown() const { check_table(root_, ""); }

std::string Section::key_path(std::string_view key) const { return join_path(path_, key); }

const toml::node* Section::node(std::string_view key) const {
    reader_->known_.insert(key_path(key));
    if (!table_) return nullptr;
    return table_->get(key);
}

bool Section::has(std::string_view key) const { return table_ && table_->get(key) != nullptr; }

void Section::record(std::string_view key, nlohmann::json value) const {
    json_set(reader_->resolved_, key_path(key), std::move(value));
}

std::string Section::where(std::string_view key) const {
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    return reader_->where(n ? n : static_cast<const toml::node*>(table_));
}

void Section::fail(std::string_view key, const std::string& msg) const {
    throw InputError(fmt::format("{}: key '{}': {}", where(key), key_path(key), msg));
}

double Section::number(std::string_view key, double def, const Range& range,
                       std::string_view what) const {
    const toml::node* n = node(key);
    double v = def;
    if (n) {
        if (auto d = n->value_exact<double>()) v = *d;
        else if (auto i = n->value_exact<std::int64_t>()) v = static_cast<double>(*i);
        else fail(key, fmt::format("expected a number, got a {}", type_name(*n)));
        if (!range.contains(v))
            fail(key, fmt::format("= {}: must be {}{}", v, range.describe(),
                                  what.empty() ? "" : fmt::format(" ({})", what)));
    }
    record(key, v);
    return v;
}

double Section::required_number(std::string_view key, const Range& range,
                                std::string_view what) const {
    if (!has(key)) {
        node(key);
        fail(key, fmt::format("is required{}", what.empty() ? "" : fmt::format(" ({})", what)));
    }
    return number(key, 0.0, range, what);
}

std::int64_t Section::integer(std::string_view key, std::int64_t def, const Range& range,
                              std::string_view what) const {
    const toml::node* n = node(key);
    std::int64_t v = def;
    if (n) {
        if (auto i = n->value_exact<std::int64_t>()) v = *i;
        else fail(key, fmt::format("expected an integer, got a {}", type_name(*n)));
        if (!range.contains(static_cast<double>(v)))
            fail(key, fmt::format("= {}: must be {}{}", v, range.describe(),
                                  what.empty() ? "" : fmt::format(" ({})", what)));
    }
    record(key, v);
    return v;
}

bool Section::boolean(std::string_view key, bool def) const {
    const toml::node* n = node(key);
    bool v = def;
    if (n) {
        if (auto b = n->value_exact<bool>()) v = *b;
        else fail(key, fmt::format("expected true or false, got a {}", type_name(*n)));
    }
    record(key, v);
    return v;
}

std::string Section::string(std::string_view key, const std::string& def) const {
    const toml::node* n = node(key);
    std::string v = def;
    if (n) {
        if (auto s = n->value_exact<std::string>()) v = *s;
        else fail(key, fmt::format("expected a string, got a {}", type_name(*n)));
    }
    record(key, v);
    return v;
}

std::string Section::choice(std::string_view key, const std::string& def,
                            const std::vector<std::string_view>& allowed) const {
    const std::string v = string(key, def);
    for (auto a : allowed)
        if (a == v) return v;
    std::string list;
    for (auto a : allowed) list += (list.empty() ? "" : ", ") + fmt::format("\"{}\"", a);
    fail(key, fmt::format("= \"{}\": not one of {}", v, list));
}

Vec3 Section::vec3(std::string_view key, const Vec3& def, const Range& range,
                   std::string_view what) const {
    const toml::node* n = node(key);
    Vec3 v = def;
    if (n) {
        const auto* arr = n->as_array();
        if (!arr || arr->size() != 3)
            fail(key, "expected an array of 3 numbers [x, y, z]");
        double c[3];
        for (std::size_t i = 0; i < 3; ++i) {
            const auto& e = (*arr)[i];
            if (auto d = e.value_exact<double>()) c[i] = *d;
            else if (auto k = e.value_exact<std::int64_t>()) c[i] = static_cast<double>(*k);
            else fail(key, "expected an array of 3 numbers [x, y, z]");
            if (!std::isfinite(c[i])) fail(key, "components must be finite");
            if (!range.contains(c[i]))
                fail(key, fmt::format("component {} = {}: each component must be {}{}", "xyz"[i], c[i],
                                      range.describe(), what.empty() ? "" : fmt::format(" ({})", what)));
        }
        v = {c[0], c[1], c[2]};
    }
    record(key, nlohmann::json::array({v.x, v.y, v.z}));
    return v;
}

std::vector<double> Section::number_list(std::string_view key, const std::vector<double>& def,
                                         const Range& range) const {
    const toml::node* n = node(key);
    std::vector<double> v = def;
    if (n) {
        const auto* arr = n->as_array();
        if (!arr || arr->empty()) fail(key, "expected a non-empty array of numbers");
        v.clear();
        for (const auto& e : *arr) {
            double x;
            if (auto d = e.value_exact<double>()) x = *d;
            else if (auto k = e.value_exact<std::int64_t>()) x = static_cast<double>(*k);
            else fail(key, "expected an array of numbers");
            if (!range.contains(x)) fail(key, fmt::format("element {}: must be {}", x, range.describe()));
            v.push_back(x);
        }
    }
    record(key, v);
    return v;
}

std::vector<std::vector<double>> Section::number_rows(std::string_view key,
                                                     std::size_t columns) const {
    const toml::node* n = node(key);
    std::vector<std::vector<double>> rows;
    if (!n) return rows;
    const auto* arr = n->as_array();
    const std::string shape = fmt::format("expected a non-empty array of [{}] rows of numbers",
                                          columns);
    if (!arr || arr->empty()) fail(key, shape);
    for (std::size_t r = 0; r < arr->size(); ++r) {
        const auto* row = (*arr)[r].as_array();
        if (!row || row->size() != columns)
            fail(key, fmt::format("row {}: {}", r + 1, shape));
        std::vector<double> v;
        for (const auto& e : *row) {
            double x;
            if (auto d = e.value_exact<double>()) x = *d;
            else if (auto k = e.value_exact<std::int64_t>()) x = static_cast<double>(*k);
            else fail(key, fmt::format("row {}: {}", r + 1, shape));
            if (!std::isfinite(x)) fail(key, fmt::format("row {}: {} is not finite", r + 1, x));
            v.push_back(x);
        }
        rows.push_back(v);
    }
    record(key, rows);
    return rows;
}

std::vector<std::string> Section::string_list(std::string_view key,
                                             const std::vector<std::string>& def) const {
    const toml::node* n = node(key);
    std::vector<std::string> v = def;
    if (n) {
        const auto* arr = n->as_array();
        if (!arr) fail(key, fmt::format("expected an array of strings, got a {}", type_name(*n)));
        v.clear();
        for (const auto& e : *arr) {
            if (auto str = e.value_exact<std::string>()) v.push_back(*str);
            else fail(key, "expected an array of strings");
        }
    }
    record(key, v);
    return v;
}

std::vector<Scalar> Section::scalar_list(std::string_view key) const {
    const toml::node* n = node(key);
    std::vector<Scalar> v;
    if (!n) return v;
    const auto* arr = n->as_array();
    if (!arr || arr->empty())
        fail(key, "expected a non-empty array of numbers, strings or booleans");
    nlohmann::json rec = nlohmann::json::array();
    for (std::size_t i = 0; i < arr->size(); ++i) {
        const toml::node& e = (*arr)[i];
        Scalar x;
        if (auto d = e.value_exact<double>()) x.number = *d;
        else if (auto k = e.value_exact<std::int64_t>()) x.number = static_cast<double>(*k);
        else if (auto str = e.value_exact<std::string>()) x = {Scalar::Kind::string, 0, *str};
        else if (auto b = e.value_exact<bool>()) x = {Scalar::Kind::boolean, 0, *b ? "true" : "false"};
        else fail(key, fmt::format("element {} is a {}: expected a number, a string or a boolean", i, type_name(e)));
        if (x.kind == Scalar::Kind::number) rec.push_back(x.number);
        else if (x.kind == Scalar::Kind::string) rec.push_back(x.text);
        else rec.push_back(x.text == "true");
        v.push_back(std::move(x));
    }
    record(key, rec);
    return v;
}

Vec3 Section::required_vec3(std::string_view key, const Range& range, std::string_view what) const {
    if (!has(key)) {
        node(key);
        fail(key, "is required ([x, y, z] in metres)");
    }
    return vec3(key, {}, range, what);
}

Section Section::section(std::string_view key) const {
    const toml::node* n = node(key);
    if (n && !n->is_table()) fail(key, fmt::format("expected a table, got a {}", type_name(*n)));
    return Section(reader_, n ? n->as_table() : nullptr, key_path(key));
}

std::vector<std::string> Section::table_keys() const {
    std::vector<std::string> keys;
    if (!table_) return keys;
    for (const auto& [k, v] : *table_)
        if (v.is_table()) keys.emplace_back(k.str());
    return keys;
}

std::vector<Section> Section::array_of_tables(std::string_view key) const {
    const toml::node* n = node(key);
    std::vector<Section> out;
    if (!n) return out;
    const auto* arr = n->as_array();
    if (!arr) fail(key, fmt::format("expected an array of tables ([[{}]]), got a {}",
                                    key_path(key), type_name(*n)));
    for (std::size_t i = 0; i < arr->size(); ++i) {
        const auto* t = (*arr)[i].as_table();
        if (!t) fail(key, fmt::format("element {} is not a table", i));
        const std::string p = fmt::format("{}[{}]", key_path(key), i);
        reader_->known_.insert(p);
        out.emplace_back(reader_, t, p);
    }
    return out;
}

void apply_override(toml::table& root, const std::string& assignment) {
    if (const auto nl = assignment.find_first_of("\n\r"); nl != std::string::npos)
        throw InputError(fmt::format("--set '{}': contains a line break (at character {}): a --set value is "
                                     "one line (a TOML value such as 0.5, \"hertz\" or [0, 0, 1])",
                                     assignment.substr(0, nl), nl + 1));
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError(fmt::format("--set '{}': expected key=value, e.g. "
                                     "--set pairs.particle-particle.friction=0.5", assignment));
    std::string key = assignment.substr(0, eq);
    std::string value = assignment.substr(eq + 1);
    while (!key.empty() && key.back() == ' ') key.pop_back();
    while (!value.empty() && value.front() == ' ') value.erase(0, 1);

    toml::table parsed;
    try {
        parsed = toml::parse("v = " + value, std::string_view("--set"));
    } catch (const toml::parse_error&) {
        parsed = toml::table{};
        parsed.insert_or_assign("v", value);  // a bare word: take it as a string
    }
    toml::node* v = parsed.get("v");

    toml::table* cur = &root;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = key.find('.', start);
        const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
        if (part.empty())
            throw InputError(fmt::format("--set '{}': empty component in key '{}'", assignment,
                                         key));
        // "name[i]": element i of an array of tables ([[name]]) that the case has.
        const auto br = part.find('[');
        if (br != std::string::npos) {
            const std::string name = part.substr(0, br), index = part.substr(br + 1, part.size() - br - 2);
            if (dot == std::string::npos)
                throw InputError(fmt::format("--set '{}': '{}' is one element of an array; --set replaces whole "
                                             "keys (give the array: {}=[...])", assignment, part, key.substr(0, start + br)));
            const bool digits = part.back() == ']' && !index.empty() && index.size() < 7 &&
                                index.find_first_not_of("0123456789") == std::string::npos;
            if (name.empty() || !digits)
                throw InputError(fmt::format("--set '{}': '{}': an array element is written name[index], e.g. "
                                             "particles.spheres[0].radius", assignment, part));
            toml::node* arr_node = cur->get(name);
            toml::array* arr = arr_node ? arr_node->as_array() : nullptr;
            const std::size_t i = std::stoul(index);
            if (!arr || i >= arr->size() || !(*arr)[i].is_table())
                throw InputError(fmt::format("--set '{}': the case has no table {} (an array of tables [[{}]] with "
                                             "at least {} elements)", assignment, key.substr(0, dot),
                                             key.substr(0, start + br), i + 1));
            cur = (*arr)[i].as_table();
            start = dot + 1;
            continue;
        }
        if (dot == std::string::npos) {
            cur->insert_or_assign(part, std::move(*v));
            return;
        }
        toml::node* next = cur->get(part);
        if (!next) {
            cur->insert_or_assign(part, toml::table{});
            next = cur->get(part);
        }
        if (!next->is_table())
            throw InputError(fmt::format("--set '{}': '{}' is not a table in the case", assignment,
                                         key.substr(0, dot)));
        cur = next->as_table();
        start = dot + 1;
    }
}

const nlohmann::json* resolved_at(const nlohmann::json& resolved, const std::string& key) {
    const nlohmann::json* cur = &resolved;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = key.find('.', start);
        const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
        if (!cur->is_object() || !cur->contains(part)) return nullptr;
        cur = &(*cur)[part];
        if (dot == std::string::npos) return cur;
        start = dot + 1;
    }
}

toml::table parse_toml_file(const std::string& path, const char* what) {
    try {
        return toml::parse(read_input_file(path, what), path);
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}: {}", path, e.source().begin.line, e.description()));
    }
}

std::string base_case_path(const Section& s, const std::string& file, const char* role) {
    namespace fs = std::filesystem;
    const std::string base = s.string("base_case", "");
    if (base.empty()) s.fail("base_case", fmt::format("required: the case file {}", role));
    const fs::path bp = fs::path(base).is_absolute() ? fs::path(base) : fs::path(file).parent_path() / base;
    std::error_code ec;  // a name the file system rejects (too long, ...) is "no such file" too
    if (!fs::exists(bp, ec)) s.fail("base_case", fmt::format("= \"{}\": no such file ({})", base, bp.string()));
    if (!fs::is_regular_file(bp, ec))
        s.fail("base_case", fmt::format("= \"{}\": {} is not a regular file (a case file is a TOML file)", base,
                                        bp.string()));
    return fs::absolute(bp).lexically_normal().string();
}

}  // namespace rheo
