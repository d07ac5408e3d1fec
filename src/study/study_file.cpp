// study_file.cpp: see study_file.h.
#include "study/study_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "core/input_file.h"
#include "config/load_config.h"
#include "config/toml_reader.h"
#include "core/error.h"
#include "study/factor_level.h"
#include "study/seeds.h"

namespace rheo::study {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string_view> kDesigns = {"one-at-a-time", "full-factorial",
                                                "fractional-factorial", "latin-hypercube",
                                                "sobol", "halton", "list"};

bool space_filling(const std::string& design) {
    return design == "latin-hypercube" || design == "sobol" || design == "halton";
}

const char* kind_name(Scalar::Kind k) {
    return k == Scalar::Kind::number ? "number" : k == Scalar::Kind::string ? "string" : "boolean";
}

// The kind of TOML value a factor of type t takes in levels and list values.
Scalar::Kind scalar_kind(Factor::Type t) {
    return t == Factor::Type::number ? Scalar::Kind::number
                                     : t == Factor::Type::string ? Scalar::Kind::string : Scalar::Kind::boolean;
}

std::string scalar_text(const Scalar& x) {
    return x.kind == Scalar::Kind::number ? fmt::format("{}", x.number)
                                          : x.kind == Scalar::Kind::string ? fmt::format("\"{}\"", x.text) : x.text;
}

// A string or boolean key: levels are its texts (indices 0, 1, ... in the design), no ranges.
void read_categorical(Factor& f, const Section& s, const nlohmann::json& v, const std::string& design) {
    f.type = v.is_boolean() ? Factor::Type::boolean : Factor::Type::string;
    const Scalar::Kind want = scalar_kind(f.type);
    const std::string allowed = "\"list\", \"full-factorial\" or \"one-at-a-time\"";
    if (space_filling(design) || design == "fractional-factorial")
        s.fail("key", fmt::format("= \"{}\": a categorical factor (the base case's value {} is a {}) cannot be "
                                  "used in a {} design, which needs numeric ranges; use a {} design",
                                  f.key, v.dump(), kind_name(want), design, allowed));
    for (const char* k : {"min", "max", "scale", "integer"})
        if (s.has(k))
            s.fail(k, fmt::format("categorical factor \"{}\" (a {} key): has levels only, no {}", f.key,
                                  kind_name(want), k));
    for (const auto& x : s.scalar_list("levels")) {
        if (x.kind != want)
            s.fail("levels", fmt::format("level {}: the base case's value of \"{}\" is a {} ({}), so every level "
                                         "must be a {}", scalar_text(x), f.key, kind_name(want), v.dump(),
                                         kind_name(want)));
        const std::size_t before = f.categories.size();
        f.levels.push_back(category_index(f, x.text));
        if (f.categories.size() == before) s.fail("levels", fmt::format("level {} is given twice", scalar_text(x)));
    }
    if (design != "list" && f.levels.empty())
        s.fail("levels", fmt::format("required for a {} design", design));
    const std::string base_text = v.is_boolean() ? (v.get<bool>() ? "true" : "false") : v.get<std::string>();
    const std::string base = want == Scalar::Kind::boolean ? (s.boolean("base", base_text == "true") ? "true" : "false")
                                                           : s.string("base", base_text);
    const auto at = std::find(f.categories.begin(), f.categories.end(), base);
    if (design == "one-at-a-time" && at == f.categories.end())
        s.fail("base", fmt::format("= \"{}\": the one-at-a-time centre must be one of the levels", base));
    f.base = static_cast<double>(at - f.categories.begin());  // only the one-at-a-time design uses it
}

Factor read_factor(const Section& s, const nlohmann::json& resolved, const std::string& design) {
    Factor f;
    f.key = s.string("key", "");
    if (f.key.empty()) s.fail("key", "required: the dotted case key to vary (docs/config.md)");
    if (f.key == "run.seed")
        s.fail("key", "= \"run.seed\": the fill seed is set by the study (master_seed, replicates)");
    const nlohmann::json* v = resolved_at(resolved, f.key);
    if (!v) s.fail("key", fmt::format("= \"{}\": not a key of the base case (see docs/config.md)", f.key));
    f.label = s.string("label", f.key);
    if (f.label.empty() || f.label.find_first_of("\n\r\t") != std::string::npos)
        s.fail("label", "must be one line of text (it heads columns of results.csv and figure axes)");
    if (v->is_string() || v->is_boolean()) {
        read_categorical(f, s, *v, design);
        return f;
    }
    if (!v->is_number())
        s.fail("key", fmt::format("= \"{}\": the base case's value {} is not a number, a string or a boolean",
                                  f.key, v->dump()));
    f.integer = s.boolean("integer", v->is_number_integer());
    f.log_scale = s.choice("scale", "linear", {"linear", "log"}) == "log";
    for (const auto& x : s.scalar_list("levels")) {
        if (x.kind != Scalar::Kind::number)
            s.fail("levels", fmt::format("level {}: the base case's value of \"{}\" is a number ({}), so every "
                                         "level must be a number", scalar_text(x), f.key, v->dump()));
        if (f.integer && x.number != std::round(x.number))
            s.fail("levels", fmt::format("level {}: \"{}\" is an integer key (the base case's value is {}): every "
                                         "level must be a whole number", scalar_text(x), f.key, v->dump()));
        if (std::find(f.levels.begin(), f.levels.end(), x.number) != f.levels.end())
            s.fail("levels", fmt::format("level {} is given twice", scalar_text(x)));
        f.levels.push_back(x.number);
    }
    f.base = s.number("base", v->get<double>());
    if (f.integer && s.has("base") && f.base != std::round(f.base))
        s.fail("base", fmt::format("= {}: \"{}\" is an integer key: the base must be a whole number", f.base, f.key));
    const bool filling = space_filling(design);
    const double lo = f.levels.empty() ? 0 : *std::min_element(f.levels.begin(), f.levels.end());
    const double hi = f.levels.empty() ? 0 : *std::max_element(f.levels.begin(), f.levels.end());
    f.min = s.number("min", lo);
    f.max = s.number("max", hi);
    if (filling && !(f.max > f.min))
        s.fail("max", fmt::format("= {}: a {} design needs min < max (min = {})", f.max, design, f.min));
    if (filling && f.log_scale && !(f.min > 0))
        s.fail("min", fmt::format("= {}: scale = \"log\" needs min > 0", f.min));
    if (f.log_scale)  // analyze codes log-scale factors on log10 of their levels
        for (double x : f.levels)
            if (!(x > 0)) s.fail("levels", fmt::format("level {}: scale = \"log\" needs every level > 0", x));
    if ((design == "one-at-a-time" || design == "full-factorial") && f.levels.empty())
        s.fail("levels", fmt::format("required for a {} design", design));
    if (design == "fractional-factorial" && f.levels.size() != 2)
        s.fail("levels", fmt::format("a fractional-factorial design needs exactly 2 levels (low, high), got {}",
                                     f.levels.size()));
    return f;
}

// One [[design.point]]: numbers for numeric factors, level texts for categorical ones.
std::vector<double> list_point(const Section& p, std::vector<Factor>& factors) {
    const auto vals = p.scalar_list("values");
    if (vals.size() != factors.size())
        p.fail("values", fmt::format("has {} values for {} factors", vals.size(), factors.size()));
    std::vector<double> row;
    for (std::size_t j = 0; j < vals.size(); ++j) {
        Factor& f = factors[j];
        const Scalar::Kind want = scalar_kind(f.type);
        if (vals[j].kind != want)
            p.fail("values", fmt::format("value {} for factor {} (\"{}\"): expected a {}", scalar_text(vals[j]),
                                         j + 1, f.label, kind_name(want)));
        if (f.integer && vals[j].number != std::round(vals[j].number))
            p.fail("values", fmt::format("value {} for factor {} (\"{}\"): an integer key takes whole numbers",
                                         scalar_text(vals[j]), j + 1, f.key));
        row.push_back(f.categorical() ? category_index(f, vals[j].text) : vals[j].number);
    }
    return row;
}

Matrix make_points(Study& st, const Section& d) {
    const int k = static_cast<int>(st.factors.size());
    const std::string where = fmt::format("{}: [design]", st.file);
    if (st.design == "one-at-a-time") return stats::design_one_at_a_time(st.factors);
    if (st.design == "full-factorial") return stats::design_full_factorial(st.factors);
    if (st.design == "fractional-factorial") {
        const stats::FractionalDesign fd = stats::fractional_factorial(k, d.string_list("generators", {}), where);
        st.defining_relation = fd.defining_relation;
        st.resolution = fd.resolution;
        Matrix m;
        for (const auto& row : fd.signs) {
            std::vector<double> v;
            for (int j = 0; j < k; ++j) {
                const auto& L = st.factors[j].levels;
                v.push_back(row[j] < 0 ? std::min(L[0], L[1]) : std::max(L[0], L[1]));
            }
            m.push_back(v);
        }
        return m;
    }
    if (st.design == "list") {
        Matrix m;
        for (const auto& p : d.array_of_tables("point")) m.push_back(list_point(p, st.factors));
        if (m.empty()) d.fail("point", "a \"list\" design needs [[design.point]] tables with values = [...]");
        return m;
    }
    const int n = static_cast<int>(d.integer("points", 0, Range::closed(1, 100000), "design points"));
    if (n == 0) d.fail("points", fmt::format("required for a {} design (number of design points)", st.design));
    Matrix unit;
    if (st.design == "latin-hypercube")
        unit = stats::latin_hypercube(n, k, derive_seed(st.master_seed, 0x4c4853ULL /* "LHS" */, 0),
                               d.boolean("centred", false));
    else if (st.design == "sobol") unit = stats::sobol_sequence(n, k, where);
    else unit = stats::halton_sequence(n, k, where);
    for (auto& row : unit)
        for (int j = 0; j < k; ++j) row[j] = stats::to_factor_value(st.factors[j], row[j]);
    return unit;
}

}  // namespace

bool bed_relevant_key(const std::string& key, bool fill_cohesion) {
    // pairs.A-B.KEY: the contact model table says whether the fill's without_cohesion() keeps
    // KEY from changing the bed (contact/models.h PairKey::bed).
    if (!fill_cohesion && key.rfind("pairs.", 0) == 0) {
        const PairKey* k = contact_table().key(std::string_view(key).substr(key.rfind('.') + 1));
        if (k && k->bed == BedEffect::unless_fill_off) return false;
    }
    for (const char* p : {"blade.", "pairs.particle-blade.", "pairs.blade-particle.", "materials.blade.",
                          "output.", "program."})
        if (key.rfind(p, 0) == 0) return key == "program.preset";
    return key != "run.threads";
}

std::string bed_key_of(const std::vector<std::string>& overrides, bool fill_cohesion) {
    std::string key;
    for (const auto& o : overrides)
        if (bed_relevant_key(o.substr(0, o.find('=')), fill_cohesion)) key += o + "\n";
    return key;
}

Study load_study(const std::string& path) {
    Study st;
    st.file = path;
    const toml::table table = parse_toml_file(path, "study file");
    TomlReader reader(table, path);
    const Section root = reader.root();
    const Section s = root.section("study");
    st.name = s.string("name", fs::path(path).stem().string());
    st.base_case = base_case_path(s, path, "every run starts from");
    st.master_seed = static_cast<std::uint64_t>(s.integer("master_seed", 1, Range::non_negative()));
    st.replicates = static_cast<int>(s.integer("replicates", 1, Range::closed(1, 10000)));
    st.seeds = s.choice("seeds", "common", {"common", "per-point"});
    st.reuse_beds = s.boolean("reuse_beds", true);
    st.overrides = s.string_list("set", {});

    const LoadedConfig base_cfg = [&] {
        try {
            return load_config_file(st.base_case, st.overrides);
        } catch (const InputError& e) {
            if (st.overrides.empty()) throw;
            throw InputError(fmt::format("{}: study.set: the base case with these overrides is not valid: {}", path,
                                         e.what()));
        }
    }();
    const Section d = root.section("design");
    st.design = d.choice("kind", "full-factorial", kDesigns);
    for (const auto& fs_ : root.array_of_tables("factors")) {
        st.factors.push_back(read_factor(fs_, base_cfg.resolved, st.design));
        for (std::size_t j = 0; j + 1 < st.factors.size(); ++j)
            if (st.factors[j].key == st.factors.back().key)
                fs_.fail("key", fmt::format("= \"{}\": the same key as factors[{}]: a key is varied by one factor "
                                            "(give all its levels there)", st.factors.back().key, j));
    }
    if (st.factors.empty()) root.fail("factors", "a study needs at least one [[factors]] table");
    st.points = make_points(st, d);
    reader.check_unknown();

    // The cases: point-major, replicate-minor; each point's overrides checked by the case reader.
    const nlohmann::json* base_fill_coh = resolved_at(base_cfg.resolved, "particles.fill.cohesion");
    for (std::size_t p = 0; p < st.points.size(); ++p) {
        std::vector<std::string> point_set = st.overrides;
        for (std::size_t j = 0; j < st.factors.size(); ++j)
            point_set.push_back(factor_override(st.factors[j], st.points[p][j]));
        bool fill_cohesion = !base_fill_coh || !base_fill_coh->is_boolean() || base_fill_coh->get<bool>();
        for (const auto& o : point_set)
            if (o.rfind("particles.fill.cohesion=", 0) == 0) fill_cohesion = o.substr(o.find('=') + 1) != "false";
        for (int r = 0; r < st.replicates; ++r) {
            Case c;
            c.index = static_cast<int>(st.cases.size());
            c.point = static_cast<int>(p);
            c.replicate = r;
            c.id = fmt::format("p{:04d}_r{:02d}", p, r);
            c.seed = derive_seed(st.master_seed, st.seeds == "common" ? 0 : p, static_cast<std::uint64_t>(r));
            c.values = st.points[p];
            c.overrides = point_set;
            c.overrides.push_back(fmt::format("run.seed={}", c.seed));
            c.bed_key = bed_key_of(c.overrides, fill_cohesion);
            st.cases.push_back(std::move(c));
        }
        try {
            load_config_file(st.base_case, st.cases.back().overrides);
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}: design point {} is not a valid case: {}", path, p, e.what()));
        }
    }
    return st;
}

}  // namespace rheo::study
