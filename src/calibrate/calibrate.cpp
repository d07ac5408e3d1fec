// calibrate.cpp: see calibrate.h.
#include "calibrate/calibrate.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "calibrate/calibration_dir.h"
#include "calibrate/outputs.h"
#include "core/error.h"
#include "stats/design.h"
#include "study/seeds.h"

namespace rheo::calibrate {

namespace {

using study::derive_seed;

// Streams of derive_seed(spec.seed, stream, round) for the calibration's random choices.
constexpr std::uint64_t kLhsStream = 0x4c4853;       // "LHS": the start design
constexpr std::uint64_t kCandStream = 0x43414e44;    // "CAND": acquisition candidates
constexpr std::uint64_t kMcmcStream = 0x4d434d43;    // "MCMC"
constexpr std::uint64_t kGpStream = 0x4750;          // "GP": hyperparameter fit starts

Eigen::MatrixXd to_matrix(const stats::Matrix& m, int d) {
    Eigen::MatrixXd out(static_cast<Eigen::Index>(m.size()), d);
    for (std::size_t i = 0; i < m.size(); ++i)
        for (int j = 0; j < d; ++j) out(static_cast<Eigen::Index>(i), j) = m[i][static_cast<std::size_t>(j)];
    return out;
}

struct Data {
    Eigen::MatrixXd u;
    std::vector<PointRuns> runs;
};

Data gather(const std::vector<Round>& rounds, int d) {
    Data data;
    Eigen::Index n = 0;
    for (const auto& r : rounds)
        if (r.kind != "verify") n += r.u.rows();
    data.u.resize(n, d);
    Eigen::Index at = 0;
    for (const auto& r : rounds) {
        if (r.kind == "verify") continue;
        data.u.middleRows(at, r.u.rows()) = r.u;
        at += r.u.rows();
        data.runs.insert(data.runs.end(), r.runs.begin(), r.runs.end());
    }
    return data;
}

bool gives(const std::vector<PointRuns>& runs, const std::string& response) {
    for (const auto& p : runs) {
        const auto it = p.find(response);
        if (it == p.end()) continue;
        for (double v : it->second)
            if (std::isfinite(v)) return true;
    }
    return false;
}

// Simulates round `index` at `u` (or reads it back from the directory), returns it as read back.
Round simulate_round(const CalibrationSpec& spec, CalibrationModel& model, const CalibrationOptions& opt, int index,
                     const std::string& kind, const Eigen::MatrixXd& u) {
    Round r;
    r.index = index;
    r.kind = kind;
    r.u = u;
    for (Eigen::Index i = 0; i < u.rows(); ++i) {
        std::vector<double> p;
        for (int j = 0; j < spec.dimension(); ++j) p.push_back(from_unit(spec.parameters[static_cast<std::size_t>(j)], u(i, j)));
        r.params.push_back(p);
    }
    if (!opt.out_dir.empty()) {
        if (auto old = read_round(opt.out_dir, index)) {
            if (old->kind != kind || old->u.rows() != u.rows() || old->u.cols() != u.cols() || old->u != u)
                throw InputError(fmt::format("{}: round {} holds other points than this calibration proposes (was "
                                             "the directory written by another version?)",
                                             round_file(opt.out_dir, index), index));
            return *old;
        }
    }
    r.runs = model.evaluate(index, r.params);
    if (r.runs.size() != r.params.size())
        throw std::logic_error("calibration model returned a wrong number of points");
    if (opt.out_dir.empty()) return r;
    write_round(opt.out_dir, r, opt.shard_count > 1);
    return *read_round(opt.out_dir, index);
}

std::vector<ResponseSurrogate> fit_targets(const CalibrationSpec& spec, const Data& data, int round) {
    std::vector<ResponseSurrogate> s;
    for (std::size_t k = 0; k < spec.targets.size(); ++k) {
        auto fit = ResponseSurrogate::fit(data.u, data.runs, spec.targets[k].response,
                                          derive_seed(spec.seed, kGpStream + k, static_cast<std::uint64_t>(round)));
        if (!fit)
            throw InputError(fmt::format("{}: target \"{}\": fewer than 3 simulated points give it, or it is the "
                                         "same at every point: the parameters do not change it (or the cases "
                                         "fail); check the response and the parameter ranges",
                                         spec.file.empty() ? "calibration" : spec.file, spec.targets[k].response));
        s.push_back(std::move(*fit));
    }
    return s;
}

// Chain starts: the 4 best candidates by log posterior (distinct rows).
std::vector<Eigen::VectorXd> chain_starts(const Likelihood& lik, const Eigen::MatrixXd& cand) {
    std::vector<std::pair<double, Eigen::Index>> scored;
    for (Eigen::Index i = 0; i < cand.rows(); ++i) scored.push_back({lik.log_posterior(cand.row(i).transpose()), i});
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<Eigen::VectorXd> starts;
    for (std::size_t k = 0; k < scored.size() && starts.size() < 4; ++k)
        if (std::isfinite(scored[k].first)) starts.push_back(cand.row(scored[k].second).transpose());
    return starts;
}

McmcResult sample(const CalibrationSpec& spec, const CalibrationOptions& opt, const Likelihood& lik, int round) {
    const int d = spec.dimension();
    const Eigen::MatrixXd cand = to_matrix(
        stats::latin_hypercube(opt.lhs_candidates, d, derive_seed(spec.seed, kCandStream, static_cast<std::uint64_t>(round))),
        d);
    McmcOptions mo = opt.mcmc;
    mo.seed = derive_seed(spec.seed, kMcmcStream, static_cast<std::uint64_t>(round));
    return random_walk_metropolis([&](const Eigen::VectorXd& u) { return lik.log_posterior(u); },
                                  chain_starts(lik, cand), mo);
}

Eigen::MatrixXd propose(const CalibrationSpec& spec, const CalibrationOptions& opt, const Likelihood& lik,
                        const McmcResult& mcmc, const Data& data, int round, int count) {
    const int d = spec.dimension();
    const Eigen::MatrixXd lhs = to_matrix(
        stats::latin_hypercube(opt.lhs_candidates, d,
                               derive_seed(spec.seed, kCandStream + 1, static_cast<std::uint64_t>(round))),
        d);
    const Eigen::Index np = std::min<Eigen::Index>(opt.posterior_candidates, mcmc.samples.rows());
    Eigen::MatrixXd cand(lhs.rows() + np, d);
    cand.topRows(lhs.rows()) = lhs;
    for (Eigen::Index k = 0; k < np; ++k)
        cand.row(lhs.rows() + k) = mcmc.samples.row(k * (mcmc.samples.rows() / np));
    std::vector<bool> used(static_cast<std::size_t>(cand.rows()), false);
    for (Eigen::Index i = 0; i < cand.rows(); ++i)
        for (Eigen::Index k = 0; k < data.u.rows(); ++k)
            if ((cand.row(i) - data.u.row(k)).cwiseAbs().maxCoeff() < 1e-6) used[static_cast<std::size_t>(i)] = true;
    Eigen::MatrixXd out(count, d);
    Likelihood cur = lik;
    for (int b = 0; b < count; ++b) {
        std::vector<double> lp(static_cast<std::size_t>(cand.rows()));
        double best_lp = -std::numeric_limits<double>::infinity();
        for (Eigen::Index i = 0; i < cand.rows(); ++i) {
            lp[static_cast<std::size_t>(i)] = cur.log_posterior(cand.row(i).transpose());
            best_lp = std::max(best_lp, lp[static_cast<std::size_t>(i)]);
        }
        Eigen::Index pick = -1;
        double best_a = -1;
        for (Eigen::Index i = 0; i < cand.rows(); ++i) {
            if (used[static_cast<std::size_t>(i)]) continue;
            const double a = std::exp(lp[static_cast<std::size_t>(i)] - best_lp) *
                             cur.emulator_variance(cand.row(i).transpose());
            if (a > best_a) best_a = a, pick = i;
        }
        if (pick < 0) throw std::logic_error("calibration: no candidate left");
        used[static_cast<std::size_t>(pick)] = true;
        out.row(b) = cand.row(pick);
        if (b + 1 < count) cur = cur.believer(cand.row(pick).transpose());
    }
    return out;
}

ConvergenceRow convergence_row(const std::vector<Round>& rounds, const PosteriorSummary& post, int replicates,
                               const ConvergenceRow* prev) {
    ConvergenceRow row;
    row.round = rounds.back().index;
    for (const auto& r : rounds) row.points += static_cast<int>(r.u.rows());
    row.simulations = row.points * replicates;
    row.parameters = post.parameters;
    row.change = std::numeric_limits<double>::quiet_NaN();
    if (prev) {
        row.change = 0;
        for (std::size_t j = 0; j < post.parameters.size(); ++j) {
            const auto& a = post.parameters[j];
            const auto& b = prev->parameters[j];
            row.change = std::max({row.change, std::abs(a.u05 - b.u05), std::abs(a.u50 - b.u50), std::abs(a.u95 - b.u95)});
        }
    }
    return row;
}

void say(const CalibrationOptions& opt, const std::string& line) {
    if (!opt.quiet) std::cerr << line << "\n";
}

}  // namespace

CalibrationResult run_calibration(const CalibrationSpec& spec, CalibrationModel& model,
                                  const CalibrationOptions& opt) {
    check_spec(spec, spec.file.empty() ? "calibration" : spec.file);
    const int d = spec.dimension();
    CalibrationLocks locks;
    if (!opt.out_dir.empty())
        locks = prepare_calibration_dir(spec, opt.out_dir, opt.resume, opt.shard_index, opt.shard_count);
    CalibrationResult res;
    const stats::Matrix start =
        spec.design == "sobol" ? stats::sobol_sequence(spec.initial, d, spec.file)
                               : stats::latin_hypercube(spec.initial, d, derive_seed(spec.seed, kLhsStream, 0));
    res.rounds.push_back(simulate_round(spec, model, opt, 0, "start", to_matrix(start, d)));
    say(opt, fmt::format("calibration '{}': round 0: {} start points simulated", spec.name, start.size()));
    for (const auto& t : spec.targets)
        if (!gives(res.rounds[0].runs, t.response)) {
            std::set<std::string> names;
            for (const auto& p : res.rounds[0].runs)
                for (const auto& [k, v] : p)
                    if (gives({p}, k)) names.insert(k);
            std::string list;
            for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
            throw InputError(fmt::format("{}: target response = \"{}\": no simulation of the start design gives it; "
                                         "the simulations give: {}",
                                         spec.file.empty() ? "calibration" : spec.file, t.response,
                                         list.empty() ? "nothing (every case failed: see the round's cases)" : list));
        }
    const int reserve = spec.verify ? 1 : 0;
    int points = static_cast<int>(start.size());
    int converged = 0;
    for (int round = 1;; ++round) {
        const Data data = gather(res.rounds, d);
        Likelihood lik(fit_targets(spec, data, round), spec.targets, spec.replicate_variance);
        res.mcmc = sample(spec, opt, lik, round);
        res.posterior = summarise_posterior(res.mcmc, spec.parameters);
        res.convergence.push_back(convergence_row(res.rounds, res.posterior, spec.replicates,
                                                  res.convergence.empty() ? nullptr : &res.convergence.back()));
        const double change = res.convergence.back().change;
        converged = std::isfinite(change) && change < spec.tolerance ? converged + 1 : 0;
        const int remaining = spec.max_points() - points - reserve;
        if (converged >= spec.patience) res.stop_reason = "converged";
        else if (remaining <= 0) res.stop_reason = "budget";
        if (!res.stop_reason.empty()) {
            // The final surrogates: the targets' and every other response's, for identifiability.
            res.directions = posterior_directions(res.posterior, spec.parameters);
            std::set<std::string> names;
            for (const auto& p : data.runs)
                for (const auto& [k, v] : p) names.insert(k);
            std::vector<ResponseSurrogate> others;
            std::uint64_t k = 0;
            for (const auto& n : names) {
                bool target = false;
                for (const auto& t : spec.targets) target = target || t.response == n;
                const bool wanted = spec.candidates.empty() ||
                                    std::find(spec.candidates.begin(), spec.candidates.end(), n) != spec.candidates.end();
                res.responses.push_back(n);
                if (target || !wanted) continue;
                auto s = ResponseSurrogate::fit(data.u, data.runs, n,
                                                derive_seed(spec.seed, kGpStream + 1000 + k++, static_cast<std::uint64_t>(round)));
                if (s) others.push_back(std::move(*s));
            }
            res.suggestions = suggest_measurements(res.posterior, others);
            // The fit of every target.
            const Eigen::Index step = std::max<Eigen::Index>(1, res.mcmc.samples.rows() / 400);
            for (std::size_t t = 0; t < spec.targets.size(); ++t) {
                const ResponseSurrogate& s = lik.surrogates()[t];
                TargetFit f;
                f.target = spec.targets[t];
                const auto p = s.predict(res.posterior.map_u);
                f.map_mean = p.mean;
                f.map_sd = std::sqrt(p.variance);
                f.replicate_sd = std::sqrt(s.replicate_variance());
                std::vector<double> band;
                for (Eigen::Index i = 0; i < res.mcmc.samples.rows(); i += step)
                    band.push_back(s.predict(res.mcmc.samples.row(i).transpose()).mean);
                f.band05 = quantile(band, 0.05);
                f.band95 = quantile(band, 0.95);
                f.z = (f.map_mean - f.target.value) /
                      std::sqrt(f.target.sd * f.target.sd + (spec.replicate_variance ? s.replicate_variance() : 0.0) +
                                p.variance);
                res.fits.push_back(f);
            }
            say(opt, fmt::format("calibration '{}': stopped after round {} ({}; {} simulations)", spec.name,
                                 round - 1, res.stop_reason, points * spec.replicates));
            break;
        }
        const int count = std::min(spec.batch, remaining);
        res.rounds.push_back(simulate_round(spec, model, opt, round, "sequential",
                                            propose(spec, opt, lik, res.mcmc, data, round, count)));
        points += count;
        say(opt, fmt::format("calibration '{}': round {}: {} points simulated ({} of {} simulations; posterior "
                             "change before it {})",
                             spec.name, round, count, points * spec.replicates, spec.budget,
                             std::isfinite(change) ? fmt::format("{:.3g}", change) : std::string("n/a")));
    }
    if (spec.verify) {
        const Round& v = res.rounds.emplace_back(simulate_round(spec, model, opt, static_cast<int>(res.rounds.size()),
                                                                "verify", res.posterior.map_u.transpose()));
        points += 1;
        for (auto& f : res.fits) {
            const auto it = v.runs[0].find(f.target.response);
            if (it == v.runs[0].end()) continue;
            double sum = 0, ss = 0;
            for (double x : it->second)
                if (std::isfinite(x)) sum += x, ++f.simulated_n;
            if (f.simulated_n == 0) continue;
            f.simulated_mean = sum / f.simulated_n;
            for (double x : it->second)
                if (std::isfinite(x)) ss += (x - f.simulated_mean) * (x - f.simulated_mean);
            f.simulated_sd = f.simulated_n > 1 ? std::sqrt(ss / (f.simulated_n - 1)) : 0.0;
        }
    }
    res.points = points;
    res.simulations = points * spec.replicates;
    if (!opt.out_dir.empty()) write_outputs(spec, res, opt.out_dir, opt.shard_count > 1);
    return res;
}

}  // namespace rheo::calibrate
