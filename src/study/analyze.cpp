// analyze.cpp: see analyze.h.
#include "study/analyze.h"

#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/csv.h"
#include "io/atomic_file.h"
#include "stats/pca.h"
#include "study/point_stats.h"
#include "stats/regression.h"

namespace rheo::study {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

std::string g(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string(); }

// The numeric factors (the regression, effects and PCA leave categorical ones out).
std::vector<std::size_t> numeric_factors(const Results& r) {
    std::vector<std::size_t> j;
    for (std::size_t f = 0; f < r.factor_labels.size(); ++f)
        if (!r.categorical(f)) j.push_back(f);
    return j;
}

// Complete rows with a finite value of response k: numeric factor matrix and response vector.
void observations(const Results& r, std::size_t k, Eigen::MatrixXd& x, Eigen::VectorXd& y) {
    std::vector<const ResultRow*> rows;
    for (const auto& row : r.rows)
        if (row.status == "complete" && std::isfinite(row.responses[k])) rows.push_back(&row);
    const auto num = numeric_factors(r);
    const auto nf = static_cast<Eigen::Index>(num.size());
    x.resize(static_cast<Eigen::Index>(rows.size()), nf);
    y.resize(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        for (Eigen::Index j = 0; j < nf; ++j)
            x(static_cast<Eigen::Index>(i), j) =
                r.analysis_value(num[static_cast<std::size_t>(j)], rows[i]->factors[num[static_cast<std::size_t>(j)]]);
        y(static_cast<Eigen::Index>(i)) = rows[i]->responses[k];
    }
}

std::string auto_model(const Results& r) {
    for (std::size_t j : numeric_factors(r)) {
        std::set<double> lv;
        for (const auto& row : r.rows) lv.insert(row.factors[j]);
        if (lv.size() >= 3) return "quadratic";
    }
    return "interaction";
}

// A factor's value in a table: the level text of a categorical factor, else as g().
std::string level_cell(const Results& r, std::size_t j, double v) {
    return r.categorical(j) ? r.factor_text(j, v) : g(v);
}

// A p-value for a table: 3 significant digits, "< 1e-4" below that, "–" when not estimable.
std::string p_cell(double p) {
    if (!std::isfinite(p)) return "–";
    return p < 1e-4 ? std::string("< 1e-4") : fmt::format("{:.3g}", p);
}

std::string md_row(const std::vector<std::string>& cells) {
    std::string s = "|";
    for (const auto& c : cells) s += fmt::format(" {} |", c);
    return s + "\n";
}

std::string md_header(const std::vector<std::string>& cells) {
    std::string s = md_row(cells) + "|";
    for (std::size_t i = 0; i < cells.size(); ++i) s += "---|";
    return s + "\n";
}

void write(const std::string& dir, const std::string& name, const std::string& text) {
    write_file_atomic((fs::path(dir) / name).string(), text);
}

}  // namespace

ojson analyze_results(const Results& r, const std::string& out_dir, const AnalyzeOptions& opt) {
    fs::create_directories(out_dir);
    ojson j;
    std::string md = "# Study analysis\n\n";
    const auto& F = r.factor_labels;
    const auto& R = r.response_names;
    int complete = 0;
    for (const auto& row : r.rows) complete += row.status == "complete";
    md += fmt::format("{} cases, {} complete; factors: {}; responses: {}.\n\n", r.rows.size(), complete,
                      fmt::join(F, ", "), fmt::join(R, ", "));
    j["cases"] = r.rows.size();
    j["complete"] = complete;
    std::vector<std::string> NF, CF;  // numeric and categorical factor labels
    for (std::size_t f = 0; f < F.size(); ++f) (r.categorical(f) ? CF : NF).push_back(F[f]);
    j["categorical_factors"] = CF;
    if (!CF.empty())
        md += fmt::format("Categorical factors ({}) are left out of the effects, the response surface and the PCA, "
                          "which need numeric factors; their level means are in level_means.csv and the "
                          "replicate statistics below.\n\n", fmt::join(CF, ", "));

    // Replicate statistics per design point.
    const auto ps = point_stats(r);
    CsvRecord rec;  // RFC 4180: a label with a comma or a quote is quoted (core/csv.h)
    rec.add("point");
    for (const auto& f : F) rec.add(f);
    for (const char* c : {"response", "n", "mean", "sd", "rsd_pct"}) rec.add(c);
    std::string csv = rec.line();
    md += "## Replicates per design point (mean, SD, %RSD)\n\n";
    std::vector<std::string> head = {"point"};
    head.insert(head.end(), F.begin(), F.end());
    for (const auto& n : R) head.push_back(n);
    md += md_header(head);
    for (const auto& p : ps) {
        std::vector<std::string> cells = {std::to_string(p.point)};
        for (std::size_t f = 0; f < p.factors.size(); ++f) cells.push_back(level_cell(r, f, p.factors[f]));
        for (std::size_t k = 0; k < R.size(); ++k) {
            const Summary& s = p.responses[k];
            rec.add_raw(std::to_string(p.point));
            for (std::size_t f = 0; f < p.factors.size(); ++f) rec.add(level_cell(r, f, p.factors[f]));
            rec.add(R[k]).add_raw(std::to_string(s.n)).add_raw(g(s.mean)).add_raw(g(s.sd)).add_raw(g(s.rsd_pct));
            csv += rec.line();
            cells.push_back(s.n ? fmt::format("{:.4g} ± {:.2g} ({:.1f}%, n={})", s.mean, s.sd, s.rsd_pct, s.n) : "–");
            j["point_stats"].push_back({{"point", p.point}, {"response", R[k]}, {"n", s.n}, {"mean", s.mean},
                                        {"sd", s.sd}, {"rsd_pct", s.rsd_pct}});
        }
        md += md_row(cells);
    }
    write(out_dir, "point_stats.csv", csv);

    // Level means (main-effect and interaction plots).
    csv = "response,factor_a,level_a,factor_b,level_b,n,mean,sd\n";
    for (const auto& lm : level_means(r))
        csv += rec.add(R[lm.response])
                   .add(F[lm.factor_a])
                   .add(level_cell(r, static_cast<std::size_t>(lm.factor_a), lm.level_a))
                   .add(lm.factor_b < 0 ? "" : F[lm.factor_b])
                   .add(lm.factor_b < 0 ? "" : level_cell(r, static_cast<std::size_t>(lm.factor_b), lm.level_b))
                   .add_raw(std::to_string(lm.s.n))
                   .add_raw(g(lm.s.mean))
                   .add_raw(g(lm.s.sd))
                   .line();
    write(out_dir, "level_means.csv", csv);

    // Effects (interaction model) and the response surface.
    const std::string model = opt.model == "auto" ? auto_model(r) : opt.model;
    std::string eff = "response,term,kind,effect,coefficient,std_coefficient,effect_se,t,p,dof\n";
    std::string surf = "response,model,term,coefficient,std_coefficient,r2,n,std_error,p\n";
    std::vector<std::string> logs;
    for (std::size_t f = 0; f < F.size(); ++f)
        if (f < r.factor_log.size() && r.factor_log[f]) logs.push_back(F[f]);
    if (!logs.empty())
        md += fmt::format("\nFactors sampled on a log scale ({}) are coded on log10 of their value in the "
                          "effects, the response surface and the PCA.\n\n", fmt::join(logs, ", "));
    md += fmt::format("\n## Effects (low → high, coded ±1; two-factor interactions)\n\n"
                      "SE from the residuals of the fit (dof = cases − terms − 1); p: two-sided t test "
                      "of effect = 0 (– where the fit leaves no residual degree of freedom).\n\n");
    md += md_header({"response", "term", "effect", "SE", "p", "standardised coefficient"});
    std::string md_surf = fmt::format("\n## Response surface ({} model, coded factors)\n\n", model);
    md_surf += md_header({"response", "term", "coefficient", "standardised", "p", "R²", "n"});
    const char* kinds[] = {"", "main", "interaction", "square"};
    for (std::size_t k = 0; k < R.size(); ++k) {
        Eigen::MatrixXd x;
        Eigen::VectorXd y;
        observations(r, k, x, y);
        if (y.size() < 2) continue;
        const stats::SurfaceFit e = stats::fit_surface(x, y, "interaction", NF);
        for (std::size_t t = 0; t < e.terms.size(); ++t) {
            const double se = 2 * e.std_error[t], tval = e.coefficient[t] / e.std_error[t];
            eff += rec.add(R[k])
                       .add(e.terms[t])
                       .add(kinds[e.kind[t]])
                       .add_raw(g(2 * e.coefficient[t]))
                       .add_raw(g(e.coefficient[t]))
                       .add_raw(g(e.std_coefficient[t]))
                       .add_raw(g(se))
                       .add_raw(g(tval))
                       .add_raw(g(e.p_value[t]))
                       .add_raw(std::to_string(e.dof))
                       .line();
            md += md_row({R[k], e.terms[t], g(2 * e.coefficient[t]), std::isfinite(se) ? fmt::format("{:.3g}", se) : "–",
                          p_cell(e.p_value[t]), g(e.std_coefficient[t])});
            ojson ej = {{"response", R[k]}, {"term", e.terms[t]}, {"kind", kinds[e.kind[t]]},
                        {"effect", 2 * e.coefficient[t]}, {"std_coefficient", e.std_coefficient[t]}, {"dof", e.dof}};
            if (std::isfinite(se)) {
                ej["effect_se"] = se;
                ej["t"] = tval;
                ej["p"] = e.p_value[t];
            }
            j["effects"].push_back(ej);
        }
        const stats::SurfaceFit s = stats::fit_surface(x, y, model, NF);
        surf += rec.add(R[k]).add(model).add("intercept").add_raw(g(s.intercept)).add_raw("").add_raw(g(s.r2))
                    .add_raw(std::to_string(s.n)).add_raw("").add_raw("").line();
        md_surf += md_row({R[k], "intercept", g(s.intercept), "", "", g(s.r2), std::to_string(s.n)});
        for (std::size_t t = 0; t < s.terms.size(); ++t) {
            surf += rec.add(R[k])
                        .add(model)
                        .add(s.terms[t])
                        .add_raw(g(s.coefficient[t]))
                        .add_raw(g(s.std_coefficient[t]))
                        .add_raw(g(s.r2))
                        .add_raw(std::to_string(s.n))
                        .add_raw(g(s.std_error[t]))
                        .add_raw(g(s.p_value[t]))
                        .line();
            md_surf += md_row({R[k], s.terms[t], g(s.coefficient[t]), g(s.std_coefficient[t]), p_cell(s.p_value[t]),
                               "", ""});
        }
        j["surface"][R[k]] = {{"model", model}, {"r2", s.r2}, {"n", s.n}, {"dof", s.dof}, {"intercept", s.intercept},
                              {"terms", s.terms}, {"coefficients", s.coefficient},
                              {"std_coefficients", s.std_coefficient}, {"aliased", s.aliased}};
        if (s.dof > 0) {
            j["surface"][R[k]]["std_errors"] = s.std_error;
            j["surface"][R[k]]["p_values"] = s.p_value;
        }
        if (!s.aliased.empty())
            md_surf += fmt::format("\n{}: not estimable (aliased or too few runs): {}\n\n", R[k],
                                   fmt::join(s.aliased, ", "));
    }
    write(out_dir, "effects.csv", eff);
    write(out_dir, "surface.csv", surf);
    md += md_surf;

    // PCA of factors and responses over the complete rows with every response.
    std::vector<const ResultRow*> rows;
    std::vector<std::string> cases;
    for (const auto& row : r.rows) {
        bool ok = row.status == "complete";
        for (double v : row.responses) ok = ok && std::isfinite(v);
        if (ok) rows.push_back(&row);
    }
    const auto num = numeric_factors(r);
    std::vector<std::string> names = NF;
    names.insert(names.end(), R.begin(), R.end());
    Eigen::MatrixXd d(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(names.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
        std::size_t c = 0;
        for (std::size_t f : num)
            d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c++)) = r.analysis_value(f, rows[i]->factors[f]);
        for (double v : rows[i]->responses) d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c++)) = v;
    }
    const stats::Pca p = stats::principal_components(d, names);
    std::string var = "component,eigenvalue,explained,cumulative\n", load = "variable", sc = "case";
    const auto nc = p.eigenvalues.size();
    for (Eigen::Index c = 0; c < nc; ++c) {
        load += fmt::format(",PC{}", c + 1);
        sc += fmt::format(",PC{}", c + 1);
    }
    load += "\n";
    sc += "\n";
    md += "\n## PCA of factors and responses (standardised)\n\n";
    md += md_header({"component", "eigenvalue", "explained", "cumulative"});
    double cum = 0;
    for (Eigen::Index c = 0; c < nc; ++c) {
        cum += p.explained(c);
        var += fmt::format("PC{},{},{},{}\n", c + 1, g(p.eigenvalues(c)), g(p.explained(c)), g(cum));
        md += md_row({fmt::format("PC{}", c + 1), g(p.eigenvalues(c)), fmt::format("{:.1f}%", 100 * p.explained(c)),
                      fmt::format("{:.1f}%", 100 * cum)});
        j["pca"]["explained"].push_back(p.explained(c));
    }
    if (nc > 0) {
        md += "\nLoadings:\n\n";
        std::vector<std::string> lh = {"variable"};
        for (Eigen::Index c = 0; c < std::min<Eigen::Index>(nc, 4); ++c) lh.push_back(fmt::format("PC{}", c + 1));
        md += md_header(lh);
    }
    for (std::size_t v = 0; v < p.variables.size(); ++v) {
        load += csv_field(p.variables[v]);
        std::vector<std::string> cells = {p.variables[v]};
        for (Eigen::Index c = 0; c < nc; ++c) {
            load += fmt::format(",{}", g(p.loadings(static_cast<Eigen::Index>(v), c)));
            if (c < 4) cells.push_back(fmt::format("{:+.3f}", p.loadings(static_cast<Eigen::Index>(v), c)));
        }
        load += "\n";
        md += md_row(cells);
        j["pca"]["variables"].push_back(p.variables[v]);
    }
    for (std::size_t i = 0; i < rows.size() && nc > 0; ++i) {
        sc += csv_field(rows[i]->id);
        for (Eigen::Index c = 0; c < nc; ++c) sc += fmt::format(",{}", g(p.scores(static_cast<Eigen::Index>(i), c)));
        sc += "\n";
    }
    write(out_dir, "pca_variance.csv", var);
    write(out_dir, "pca_loadings.csv", load);
    write(out_dir, "pca_scores.csv", sc);
    write(out_dir, "analysis.md", md);
    j["model"] = model;
    write(out_dir, "analysis.json", j.dump(2) + "\n");
    return j;
}

}  // namespace rheo::study
