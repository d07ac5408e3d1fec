// study_model.cpp: see study_model.h.
#include "calibrate/study_model.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "calibrate/calibration_dir.h"
#include "calibrate/curve_target.h"
#include "config/load_config.h"
#include "core/error.h"
#include "core/stop_flag.h"
#include "core/input_file.h"
#include "study/factor_level.h"
#include "study/mpi_dispatch.h"
#include "study/results.h"
#include "study/run_study.h"
#include "study/seeds.h"
#include "study/study_plan.h"
#include "study/study_dir.h"

namespace rheo::calibrate {

namespace fs = std::filesystem;

StudyModel::StudyModel(const CalibrationSpec& spec, StudyModelOptions options)
    : spec_(spec), opt_(std::move(options)) {
    const LoadedConfig cfg = load_config_file(spec_.base_case, spec_.overrides);
    const auto& fill = cfg.resolved["particles"]["fill"];
    if (fill.is_object() && fill.contains("cohesion") && fill["cohesion"].is_boolean())
        fill_cohesion_ = fill["cohesion"].get<bool>();
    for (const auto& o : spec_.overrides)
        if (o.rfind("particles.fill.cohesion=", 0) == 0) fill_cohesion_ = o.substr(o.find('=') + 1) != "false";
    responses_ = study::kResponseKeys;
    const auto add = [&](const std::string& r) {
        if (std::find(responses_.begin(), responses_.end(), r) == responses_.end()) responses_.push_back(r);
    };
    for (const auto& t : spec_.targets) add(t.response);
    for (const auto& c : spec_.candidates) add(c);
}

study::Study StudyModel::round_study(int round, const std::vector<std::vector<double>>& points) const {
    study::Study st;
    st.file = spec_.file;
    st.name = fmt::format("{}-r{:03d}", spec_.name, round);
    st.base_case = spec_.base_case;
    st.master_seed = spec_.seed;
    st.replicates = spec_.replicates;
    st.seeds = "common";
    st.reuse_beds = spec_.reuse_beds;
    st.overrides = spec_.overrides;
    st.design = "list";
    for (const auto& p : spec_.parameters) {
        stats::Factor f;
        f.key = p.key;
        f.label = p.label;
        f.min = p.low;
        f.max = p.high;
        f.log_scale = p.log_scale;
        st.factors.push_back(f);
    }
    st.points = points;
    for (std::size_t p = 0; p < points.size(); ++p) {
        std::vector<std::string> point_set = st.overrides;
        for (std::size_t j = 0; j < st.factors.size(); ++j)
            point_set.push_back(study::factor_override(st.factors[j], points[p][j]));
        for (int r = 0; r < st.replicates; ++r) {
            study::Case c;
            c.index = static_cast<int>(st.cases.size());
            c.point = static_cast<int>(p);
            c.replicate = r;
            c.id = fmt::format("p{:04d}_r{:02d}", p, r);
            c.seed = study::derive_seed(st.master_seed, 0, static_cast<std::uint64_t>(r));
            c.values = points[p];
            c.overrides = point_set;
            c.overrides.push_back(fmt::format("run.seed={}", c.seed));
            c.bed_key = study::bed_key_of(c.overrides, fill_cohesion_);
            st.cases.push_back(std::move(c));
        }
        try {
            load_config_file(st.base_case, st.cases.back().overrides);
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}: round {} point {} is not a valid case: {}", spec_.file, round, p,
                                         e.what()));
        }
    }
    return st;
}

std::vector<std::pair<std::string, std::string>> StudyModel::earlier_beds(int round) const {
    std::vector<std::pair<std::string, std::string>> beds;
    if (!spec_.reuse_beds) return beds;
    std::set<std::string> seen;
    for (int k = 0; k < round; ++k) {
        const std::string dir = fs::absolute(round_dir(opt_.dir, k)).lexically_normal().string();
        const auto text = read_whole_file((fs::path(dir) / "study.json").string());
        if (!text) continue;  // an analytic round, or none
        study::Study earlier;
        try {
            earlier = study::study_from_plan(nlohmann::json::parse(*text), dir + "/study.json");
        } catch (const nlohmann::json::exception&) {
            continue;  // unreadable: its beds are not reused (filled again: the same bits)
        } catch (const InputError&) {
            continue;
        }
        for (const auto& c : earlier.cases) {
            const std::string bed = (fs::path(study::case_dir(dir, c)) / "bed_settled.csv").string();
            if (study::read_case_status(dir, c).status != "complete" || !fs::exists(bed)) continue;
            std::string key = study::bed_key_of(c.overrides, fill_cohesion_);
            if (seen.insert(key).second) beds.emplace_back(std::move(key), bed);
        }
    }
    return beds;
}

study::StudyRunOptions StudyModel::run_options(int round) const {
    study::StudyRunOptions ro;
    ro.out_dir = round_dir(opt_.dir, round);
    ro.jobs = opt_.jobs;
    ro.threads_per_job = opt_.threads_per_job;
    ro.resume = fs::exists(fs::path(ro.out_dir) / "study.json");
    ro.quiet = opt_.quiet;
    ro.max_memory = opt_.max_memory;
    ro.exe = opt_.exe;
    return ro;
}

namespace {

// The announcement of a round to the other MPI ranks: enough to build the same Study there.
std::string round_message(int round, const std::vector<std::vector<double>>& points,
                          const std::vector<std::pair<std::string, std::string>>& beds) {
    nlohmann::json j;
    j["round"] = round;
    j["points"] = points;
    j["earlier_beds"] = beds;
    return j.dump();
}

int check_run(int rc) {
    if (rc == kExitInterrupted || rc == kExitIo) throw Interrupted{rc, ""};
    return rc;
}

}  // namespace

void StudyModel::serve_mpi_rounds() {
    while (const auto text = study::wait_for_study()) {
        const auto j = nlohmann::json::parse(*text);
        const int round = j.at("round").get<int>();
        study::Study st = round_study(round, j.at("points").get<std::vector<std::vector<double>>>());
        st.earlier_beds = j.at("earlier_beds").get<std::vector<std::pair<std::string, std::string>>>();
        study::run_study_on_ranks(st, run_options(round));
    }
}

void StudyModel::run_sharded(const study::Study& st, study::StudyRunOptions ro, int round) {
    using clock = std::chrono::steady_clock;
    const int n = opt_.shard_count;
    ro.shard_count = n;
    if (shards_.empty()) shards_.insert(opt_.shard_index);
    const auto run_shard = [&](int shard) {
        ro.shard_index = shard;
        ro.resume = true;  // the round's study directory: the first shard creates it
        check_run(study::run_study(st, ro));
    };
    for (int shard : shards_) run_shard(shard);
    const auto start = clock::now();
    std::map<int, clock::time_point> idle_since;  // other shards found without a process
    for (;;) {
        std::set<int> waiting;
        for (const auto& c : st.cases)
            if (!study::read_case_status(ro.out_dir, c).finished()) waiting.insert(c.index % n);
        if (waiting.empty()) break;
        if (g_stop_requested.load()) throw Interrupted{kExitInterrupted, ""};
        for (int shard : waiting) {
            if (shards_.count(shard)) {  // ours and not final: run it again (a case left pending)
                run_shard(shard);
                continue;
            }
            DirectoryLock lock;
            try {
                lock = DirectoryLock(opt_.dir, DirectoryLock::Mode::exclusive, "calibration shard",
                                     shard_lock_file(shard, n));
            } catch (const InputError&) {
                idle_since.erase(shard);  // a live process runs it
                continue;
            }
            const auto now = clock::now();
            const auto since = idle_since.emplace(shard, now).first->second;
            if (std::chrono::duration<double>(now - since).count() < opt_.shard_takeover_s) continue;
            if (!opt_.quiet)
                std::cerr << fmt::format("calibration '{}': shard {}/{} takes over shard {}/{} (no process held it "
                                         "for {:g} s; its cases of round {} and later run here)\n",
                                         spec_.name, opt_.shard_index, n, shard, n, opt_.shard_takeover_s, round);
            taken_.push_back(std::move(lock));
            shards_.insert(shard);
            run_shard(shard);
        }
        const double waited = std::chrono::duration<double>(clock::now() - start).count();
        if (waited > opt_.shard_wait_s) {
            std::string list;
            for (int shard : waiting)
                if (!shards_.count(shard)) list += (list.empty() ? "" : ", ") + std::to_string(shard);
            throw Interrupted{kExitInterrupted,
                              fmt::format("shard {}/{}: waited {:.0f} s (--shard-wait {:g}) for the cases of "
                                          "round {} of shard(s) {} (a live process holds their lock); rerun with "
                                          "--resume to wait again, or stop that process",
                                          opt_.shard_index, n, waited, opt_.shard_wait_s, round, list)};
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(opt_.shard_poll_s));
    }
    study::collect_results(st, ro.out_dir);  // the whole round's results.csv (each shard wrote its own part)
}

std::vector<PointRuns> StudyModel::evaluate(int round, const std::vector<std::vector<double>>& points) {
    study::Study st = round_study(round, points);
    st.earlier_beds = earlier_beds(round);
    const study::StudyRunOptions ro = run_options(round);
    if (opt_.mpi) {
        study::announce_study(round_message(round, points, st.earlier_beds));
        check_run(study::run_study_on_ranks(st, ro));
    } else if (opt_.shard_count > 1) {
        run_sharded(st, ro, round);
    } else {
        check_run(study::run_study(st, ro));
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<PointRuns> out(points.size());
    for (auto& p : out)
        for (const auto& r : responses_) p[r].assign(static_cast<std::size_t>(st.replicates), nan);
    for (const auto& c : st.cases) {
        if (study::read_case_status(ro.out_dir, c).status != "complete") continue;
        const std::string path = (fs::path(study::case_dir(ro.out_dir, c)) / "summary.json").string();
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(read_whole_file(path).value_or(""));
        } catch (const nlohmann::json::exception&) {
            continue;  // counted as failed
        }
        for (const auto& r : responses_)
            if (j.contains(r) && j[r].is_number())
                out[static_cast<std::size_t>(c.point)][r][static_cast<std::size_t>(c.replicate)] = j[r].get<double>();
        // Curve targets: the bins of the test's traverse rows (NaN where a bin has no row).
        std::vector<double> heights, gradients;
        int read_test = 0;
        for (const auto& t : spec_.targets) {
            if (t.curve_test <= 0) continue;
            if (t.curve_test != read_test) {
                read_test = t.curve_test;
                if (!read_test_curve(study::case_dir(ro.out_dir, c), read_test, heights, gradients)) heights.clear();
            }
            out[static_cast<std::size_t>(c.point)][t.response][static_cast<std::size_t>(c.replicate)] =
                bin_mean(heights, gradients, {t.curve_test, t.curve_height_mm, t.curve_half_width_mm});
        }
    }
    return out;
}

}  // namespace rheo::calibrate
