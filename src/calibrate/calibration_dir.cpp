// calibration_dir.cpp: see calibration_dir.h.
#include "calibrate/calibration_dir.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "core/input_file.h"
#include "io/atomic_file.h"

namespace rheo::calibrate {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

ojson plan_json(const CalibrationSpec& spec) {
    ojson j;
    j["calibration"] = spec.name;
    j["base_case"] = spec.base_case;
    j["base_case_text"] = spec.base_case.empty() ? std::string() : read_whole_file(spec.base_case).value_or("");
    j["set"] = spec.overrides;
    j["budget"] = spec.budget;
    j["initial"] = spec.initial;
    j["replicates"] = spec.replicates;
    j["seed"] = spec.seed;
    j["batch"] = spec.batch;
    j["tolerance"] = spec.tolerance;
    j["patience"] = spec.patience;
    j["verify"] = spec.verify;
    j["replicate_variance"] = spec.replicate_variance;
    j["design"] = spec.design;
    j["candidates"] = spec.candidates;
    j["parameters"] = ojson::array();
    for (const auto& p : spec.parameters)
        j["parameters"].push_back({{"key", p.key}, {"label", p.label}, {"low", p.low}, {"high", p.high},
                                   {"scale", p.log_scale ? "log" : "linear"}});
    j["targets"] = ojson::array();
    for (const auto& t : spec.targets) {
        ojson e = {{"response", t.response}, {"value", t.value}, {"sd", t.sd}};
        if (t.curve_test > 0)
            e["curve"] = {{"kind", "energy_gradient"}, {"test", t.curve_test}, {"height_mm", t.curve_height_mm},
                          {"half_width_mm", t.curve_half_width_mm}};
        j["targets"].push_back(e);
    }
    return j;
}

std::string shard_lock_file(int index, int count) { return fmt::format(".rheodem-shard-{}-of-{}.lock", index, count); }

CalibrationLocks prepare_calibration_dir(const CalibrationSpec& spec, const std::string& dir, bool resume,
                                         int shard_index, int shard_count) {
    std::error_code ec;
    const fs::path plan = fs::path(dir) / "plan.json";
    const bool sharded = shard_count > 1;
    // Shards start in any order: the empty rounds/ folder of a shard that has not written the
    // plan yet is not an entry (lock files never are).
    bool had_entries = false;
    for (const auto& e : directory_entries(dir))
        if (!sharded || e != "rounds") had_entries = true;
    if (!resume && !sharded && had_entries)
        throw InputError(fmt::format("{}: the calibration directory is not empty{}; give --resume to continue the "
                                     "calibration in it, or another -o DIR",
                                     dir, fs::exists(plan) ? " (it holds a calibration)" : ""));
    if ((resume || sharded) && had_entries && !fs::exists(plan))
        throw InputError(fmt::format("{}: {}: no plan.json: not a calibration directory", dir,
                                     sharded ? "--shard" : "--resume"));
    fs::create_directories(fs::path(dir) / "rounds", ec);
    if (ec) throw InputError(fmt::format("cannot create the calibration directory {}: {}", dir, ec.message()));
    CalibrationLocks locks;
    locks.dir = DirectoryLock(dir, sharded ? DirectoryLock::Mode::shared : DirectoryLock::Mode::exclusive,
                              "calibration directory");
    // The other shards probe this lock for a moment once per poll (is a process running the
    // shard?): a few tries before giving up.
    for (int attempt = 0; sharded && !locks.shard.held(); ++attempt) {
        try {
            locks.shard = DirectoryLock(dir, DirectoryLock::Mode::exclusive,
                                        fmt::format("shard {}/{} of the calibration directory (a shard that took "
                                                    "over a lost one keeps it)",
                                                    shard_index, shard_count),
                                        shard_lock_file(shard_index, shard_count));
        } catch (const InputError&) {
            if (attempt == 9) throw;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
    }
    const std::string text = plan_json(spec).dump(2) + "\n";
    if (fs::exists(plan)) {
        const std::string old = read_whole_file(plan.string()).value_or("");
        if (old != text)
            throw InputError(fmt::format("{}: {}: the directory holds a calibration with another plan (the "
                                         "calibration file or its base case changed since; plan.json)",
                                         dir, sharded ? "--shard" : "--resume"));
    } else if (sharded) {
        write_or_verify(plan.string(), text);
    } else {
        write_file_atomic(plan.string(), text);
    }
    return locks;
}

void write_or_verify(const std::string& path, const std::string& text) {
    if (!fs::exists(path)) write_file_atomic(path, text);
    // Read back: two shards may have written at once (each rename is whole); the bytes must agree.
    if (read_whole_file(path).value_or("") != text)
        throw InputError(fmt::format("{}: written by another shard with other bytes than this shard computed (the "
                                     "shards must run the same executable on the same files)",
                                     path));
}

std::string round_file(const std::string& dir, int index) {
    return (fs::path(dir) / "rounds" / fmt::format("r{:03d}.json", index)).string();
}

std::string round_dir(const std::string& dir, int index) {
    return (fs::path(dir) / "rounds" / fmt::format("r{:03d}", index)).string();
}

namespace {

ojson number_or_null(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

}  // namespace

void write_round(const std::string& dir, const Round& r, bool shared) {
    ojson j;
    j["round"] = r.index;
    j["kind"] = r.kind;
    j["points"] = ojson::array();
    for (Eigen::Index i = 0; i < r.u.rows(); ++i) {
        ojson p;
        p["u"] = ojson::array();
        for (Eigen::Index k = 0; k < r.u.cols(); ++k) p["u"].push_back(r.u(i, k));
        p["params"] = r.params[static_cast<std::size_t>(i)];
        ojson resp = ojson::object();
        for (const auto& [name, vals] : r.runs[static_cast<std::size_t>(i)]) {
            ojson a = ojson::array();
            for (double v : vals) a.push_back(number_or_null(v));
            resp[name] = a;
        }
        p["responses"] = resp;
        j["points"].push_back(p);
    }
    if (shared) write_or_verify(round_file(dir, r.index), j.dump(1) + "\n");
    else write_file_atomic(round_file(dir, r.index), j.dump(1) + "\n");
}

std::optional<Round> read_round(const std::string& dir, int index) {
    const std::string path = round_file(dir, index);
    if (!fs::exists(path)) return std::nullopt;
    try {
        const auto j = nlohmann::json::parse(read_whole_file(path).value_or(""));
        Round r;
        r.index = j.at("round").get<int>();
        r.kind = j.at("kind").get<std::string>();
        const auto& pts = j.at("points");
        const Eigen::Index n = static_cast<Eigen::Index>(pts.size());
        const Eigen::Index d = n > 0 ? static_cast<Eigen::Index>(pts[0].at("u").size()) : 0;
        r.u.resize(n, d);
        for (Eigen::Index i = 0; i < n; ++i) {
            const auto& p = pts[static_cast<std::size_t>(i)];
            for (Eigen::Index k = 0; k < d; ++k) r.u(i, k) = p.at("u").at(static_cast<std::size_t>(k)).get<double>();
            r.params.push_back(p.at("params").get<std::vector<double>>());
            PointRuns runs;
            for (const auto& [name, vals] : p.at("responses").items())
                for (const auto& v : vals)
                    runs[name].push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
            r.runs.push_back(std::move(runs));
        }
        return r;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: unreadable round file ({}); remove it to simulate the round again", path,
                                     e.what()));
    }
}

}  // namespace rheo::calibrate
