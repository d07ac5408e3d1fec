// cmd_analyze.cpp: `rheodem analyze DIR [--model M]`: results.csv refreshed from the case
// directories, then the tables of DIR/analysis/ (docs/studies.md "Analysis").
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command.h"
#include "study/analyze.h"
#include "study/results.h"

namespace rheo::app {

namespace {

struct AnalyzeArgs {
    std::string dir;
    study::AnalyzeOptions opt;
};

}  // namespace

Command add_analyze_command(CLI::App& app) {
    auto a = std::make_shared<AnalyzeArgs>();
    auto* cmd = app.add_subcommand("analyze", "Statistics, effects, response surface and PCA of a study");
    cmd->add_option("dir", a->dir, "Study directory (rheodem study -o DIR)")->required();
    cmd->add_option("--model", a->opt.model, "Response surface: auto, linear, interaction, quadratic")
        ->check(CLI::IsMember({"auto", "linear", "interaction", "quadratic"}));
    return {cmd, [a] {
                const study::Study st = study::study_of_dir(a->dir);
                const study::Results r = study::collect_results(st, a->dir);
                const auto out = (std::filesystem::path(a->dir) / "analysis").string();
                const auto j = study::analyze_results(r, out, a->opt);
                std::cout << "analysis of " << r.rows.size() << " cases in " << out
                          << " (analysis.md, effects.csv, surface.csv, pca_*.csv)\n";
                for (const auto& c : j["categorical_factors"])
                    std::cout << "categorical factor " << c.get<std::string>()
                              << ": left out of the effects, response surface and PCA (level means only)\n";
                return 0;
            }};
}

}  // namespace rheo::app
