// calibration_file.cpp: see calibration_file.h.
#include "calibrate/calibration_file.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "calibrate/curve_target.h"
#include "config/load_config.h"
#include "config/toml_reader.h"
#include "core/error.h"
#include "core/input_file.h"
#include "study/factor_level.h"

namespace rheo::calibrate {

namespace fs = std::filesystem;

namespace {

std::string number_text(double v) {
    stats::Factor f;
    return study::level_text(f, v);
}

// A [[targets]] table with `curve`: one Target per height (curve_target.h).
void read_curve_target(const Section& ts, const std::string& path, CalibrationSpec& spec) {
    const std::string curve = ts.string("curve", "");
    if (curve != "energy_gradient")
        ts.fail("curve", fmt::format("= \"{}\": the only curve target is \"energy_gradient\" (mJ/mm against "
                                     "height)", curve));
    for (const char* k : {"response", "value", "sd"})
        if (ts.has(k))
            ts.fail(k, "not with curve: a curve's values and SDs are its points (or its file)");
    if (!ts.has("test")) ts.fail("test", "required with curve: the FT4 test number whose downward traverse is compared");
    const int test = static_cast<int>(ts.integer("test", 1, Range::closed(1, 1000), "FT4 test number"));
    std::vector<CurvePoint> points;
    if (ts.has("file") == ts.has("points"))
        ts.fail("points", "give either points = [[height_mm, gradient_mJ_per_mm, sd], ...] or file = \"CSV\", "
                          "not both or neither");
    if (ts.has("file")) {
        const std::string f = ts.string("file", "");
        const fs::path fp = fs::path(f).is_absolute() ? fs::path(f) : fs::path(path).parent_path() / f;
        std::error_code ec;
        if (f.empty() || !fs::is_regular_file(fp, ec))
            ts.fail("file", fmt::format("= \"{}\": no such file ({})", f, fp.string()));
        points = read_curve_file(fp.string());
    } else {
        for (const auto& row : ts.number_rows("points", 3)) points.push_back({row[0], row[1], row[2]});
        try {
            check_curve_points(points, "the points");
        } catch (const InputError& e) {
            ts.fail("points", e.what());
        }
    }
    const double bin = ts.number("bin_mm", default_bin_width(points), Range::positive(), "bin width, mm");
    for (const auto& p : points) {
        Target t;
        t.response = curve_bin_response(test, p.height_mm);
        for (const auto& u : spec.targets)
            if (u.response == t.response)
                ts.fail("test", fmt::format("= {}: the bin at {:.2f} mm (\"{}\") is given twice", test, p.height_mm,
                                            t.response));
        t.value = p.value;
        t.sd = p.sd;
        t.curve_test = test;
        t.curve_height_mm = p.height_mm;
        t.curve_half_width_mm = 0.5 * bin;
        spec.targets.push_back(t);
    }
}

}  // namespace

double to_unit(const Parameter& p, double value) {
    if (p.log_scale) return (std::log(value) - std::log(p.low)) / (std::log(p.high) - std::log(p.low));
    return (value - p.low) / (p.high - p.low);
}

double from_unit(const Parameter& p, double u) {
    if (p.log_scale) return std::exp(std::log(p.low) + u * (std::log(p.high) - std::log(p.low)));
    return p.low + u * (p.high - p.low);
}

void check_spec(const CalibrationSpec& spec, const std::string& where) {
    const int d = spec.dimension();
    if (d < 1) throw InputError(where + ": parameters: a calibration needs at least one [[parameters]] table");
    if (spec.targets.empty()) throw InputError(where + ": targets: a calibration needs at least one [[targets]] table");
    for (const auto& p : spec.parameters) {
        if (!(std::isfinite(p.low) && std::isfinite(p.high) && p.high > p.low))
            throw InputError(fmt::format("{}: parameter \"{}\": low = {}, high = {}: need finite low < high", where,
                                         p.key, p.low, p.high));
        if (p.log_scale && !(p.low > 0))
            throw InputError(fmt::format("{}: parameter \"{}\": low = {}: scale = \"log\" needs low > 0", where,
                                         p.key, p.low));
    }
    for (const auto& t : spec.targets)
        if (!(std::isfinite(t.value) && std::isfinite(t.sd) && t.sd > 0))
            throw InputError(fmt::format("{}: target \"{}\": value = {}, sd = {}: need a finite value and sd > 0",
                                         where, t.response, t.value, t.sd));
    if (spec.initial < 3)
        throw InputError(fmt::format("{}: initial = {}: the start design needs at least 3 points (the surrogates' "
                                     "fit)", where, spec.initial));
    const int need = spec.initial + (spec.verify ? 1 : 0);
    if (spec.max_points() < need)
        throw InputError(fmt::format("{}: budget = {}: the start design ({} points) {}x {} replicates needs {} "
                                     "simulations; raise budget or lower initial", where, spec.budget, spec.initial,
                                     spec.verify ? "and the verification point (1) " : "", spec.replicates,
                                     need * spec.replicates));
    if (spec.batch < 1) throw InputError(fmt::format("{}: batch = {}: need >= 1", where, spec.batch));
}

CalibrationSpec load_calibration(const std::string& path) {
    CalibrationSpec spec;
    spec.file = path;
    const toml::table table = parse_toml_file(path, "calibration file");
    TomlReader reader(table, path);
    const Section root = reader.root();
    const Section s = root.section("calibration");
    spec.name = s.string("name", fs::path(path).stem().string());
    spec.base_case = base_case_path(s, path, "every simulation starts from");
    spec.overrides = s.string_list("set", {});
    spec.budget = static_cast<int>(s.integer("budget", 40, Range::closed(4, 100000), "simulations"));
    spec.replicates = static_cast<int>(s.integer("replicates", 1, Range::closed(1, 1000), "runs per point"));
    spec.seed = static_cast<std::uint64_t>(s.integer("seed", 1, Range::non_negative()));
    spec.batch = static_cast<int>(s.integer("batch", 2, Range::closed(1, 1000), "points per round"));
    spec.tolerance = s.number("tolerance", 0.02, Range::open(0, 1), "posterior change, mapped units");
    spec.patience = static_cast<int>(s.integer("patience", 2, Range::closed(1, 100), "converged rounds"));
    spec.verify = s.boolean("verify", true);
    spec.replicate_variance = s.boolean("replicate_variance", true);
    spec.reuse_beds = s.boolean("reuse_beds", true);
    spec.design = s.choice("design", "latin-hypercube", {"latin-hypercube", "sobol"});
    spec.candidates = s.string_list("candidates", {});

    const LoadedConfig base_cfg = [&] {
        try {
            return load_config_file(spec.base_case, spec.overrides);
        } catch (const InputError& e) {
            if (spec.overrides.empty()) throw;
            throw InputError(fmt::format("{}: calibration.set: the base case with these overrides is not valid: {}",
                                         path, e.what()));
        }
    }();
    for (const auto& ps : root.array_of_tables("parameters")) {
        Parameter p;
        p.key = ps.string("key", "");
        if (p.key.empty()) ps.fail("key", "required: the dotted case key to calibrate (docs/config.md)");
        if (p.key == "run.seed") ps.fail("key", "= \"run.seed\": the fill seed is set by the calibration (seed)");
        const nlohmann::json* v = resolved_at(base_cfg.resolved, p.key);
        if (!v) ps.fail("key", fmt::format("= \"{}\": not a key of the base case (see docs/config.md)", p.key));
        if (!v->is_number() || v->is_number_integer())
            ps.fail("key", fmt::format("= \"{}\": the base case's value {} is not a real number (a calibrated "
                                       "parameter is continuous)", p.key, v->dump()));
        for (const auto& q : spec.parameters)
            if (q.key == p.key) ps.fail("key", fmt::format("= \"{}\": given twice", p.key));
        p.label = ps.string("label", p.key);
        if (p.label.empty() || p.label.find_first_of("\n\r\t,\"") != std::string::npos)
            ps.fail("label", "must be one line of text without commas or quotes (a column of posterior.csv)");
        p.low = ps.required_number("low", Range::any());
        p.high = ps.required_number("high", Range::any());
        if (!(p.high > p.low)) ps.fail("high", fmt::format("= {}: need high > low (low = {})", p.high, p.low));
        p.log_scale = ps.choice("scale", "linear", {"linear", "log"}) == "log";
        if (p.log_scale && !(p.low > 0)) ps.fail("low", fmt::format("= {}: scale = \"log\" needs low > 0", p.low));
        for (double x : {p.low, p.high}) {
            std::vector<std::string> set = spec.overrides;
            set.push_back(p.key + "=" + number_text(x));
            try {
                load_config_file(spec.base_case, set);
            } catch (const InputError& e) {
                ps.fail(x == p.low ? "low" : "high",
                        fmt::format("= {}: the base case does not accept this value: {}", x, e.what()));
            }
        }
        spec.parameters.push_back(p);
    }
    if (spec.parameters.empty()) root.fail("parameters", "a calibration needs at least one [[parameters]] table");
    for (const auto& ts : root.array_of_tables("targets")) {
        if (ts.has("curve")) {
            read_curve_target(ts, path, spec);
            continue;
        }
        Target t;
        t.response = ts.string("response", "");
        if (t.response.empty())
            ts.fail("response", "required: the summary.json key measured (e.g. \"bfe_mJ\", docs/outputs.md)");
        if (t.response.find_first_of("\n\r\t,\"") != std::string::npos)
            ts.fail("response", "a summary.json key has no commas, quotes or line breaks");
        for (const auto& u : spec.targets)
            if (u.response == t.response) ts.fail("response", fmt::format("= \"{}\": given twice", t.response));
        t.value = ts.required_number("value", Range::any(), "the measured value");
        t.sd = ts.required_number("sd", Range::positive(), "the measured standard deviation");
        spec.targets.push_back(t);
    }
    if (spec.targets.empty()) root.fail("targets", "a calibration needs at least one [[targets]] table");
    const int d = spec.dimension();
    spec.initial = static_cast<int>(s.integer("initial", 2 * d + 2, Range::closed(3, 100000), "start points"));
    reader.check_unknown();
    check_spec(spec, path);
    return spec;
}

}  // namespace rheo::calibrate
