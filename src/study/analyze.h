// analyze.h: `rheodem analyze DIR`: the statistics of a finished (or partly finished) study,
// written to DIR/analysis/ as CSV tables, one Markdown file and one JSON file
// (docs/studies.md "Analysis"):
//   point_stats.csv   per design point and response: n, mean, SD, %RSD over the replicates
//   level_means.csv   main-effect level means and two-factor cell means (factorial designs)
//   effects.csv       per response: main effects and two-factor interactions (2 b, coded),
//                     from the "interaction" model; standardised coefficients, SE, t, p
//   surface.csv       the response surface (linear / interaction / quadratic) per response
//   pca_variance.csv, pca_loadings.csv, pca_scores.csv   PCA of factors and responses
//   analysis.md, analysis.json
// Factors with `scale = "log"` are coded on log10 of their value (the space the design samples).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "study/results.h"

namespace rheo::study {

struct AnalyzeOptions {
    std::string model = "auto";  // "auto" (quadratic if a factor has >= 3 levels, else interaction),
                                 // "linear", "interaction", "quadratic"
};

// Analyses `r` and writes the tables into `out_dir`; returns analysis.json's content.
nlohmann::ordered_json analyze_results(const Results& r, const std::string& out_dir,
                                       const AnalyzeOptions& opt);

}  // namespace rheo::study
