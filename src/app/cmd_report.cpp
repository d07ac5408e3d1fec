// cmd_report.cpp: `rheodem report DIR`: the report of a run directory (an FT4 program run: a
// one-page FT4-style report.pdf / report.png with the indices; a plain run: series.csv figures)
// or of a study directory (PNG and SVG figures), drawn by the bundled scripts/report.py (Debian
// python3-matplotlib and python3-numpy). The script's exit code is passed on (2: bad input).
// The script is $RHEO_REPORT_SCRIPT, else <source>/scripts/report.py, else
// <exe>/../share/rheodem/report.py; the interpreter $RHEO_PYTHON, else /usr/bin/python3.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/command.h"
#include "core/error.h"
#include "study/analyze.h"
#include "study/case_runner.h"
#include "study/results.h"

namespace rheo::app {

namespace fs = std::filesystem;

namespace {

struct ReportArgs {
    std::string dir;
    std::string out;
};

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string report_script() {
    if (const char* e = std::getenv("RHEO_REPORT_SCRIPT")) return e;
    const fs::path src = fs::path(RHEO_SOURCE_DIR) / "scripts" / "report.py";
    if (fs::exists(src)) return src.string();
    return (fs::path(study::self_exe()).parent_path() / ".." / "share" / "rheodem" / "report.py").string();
}

int shell(const std::string& cmd) {
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

}  // namespace

Command add_report_command(CLI::App& app) {
    auto a = std::make_shared<ReportArgs>();
    auto* cmd = app.add_subcommand("report", "FT4-style report (PDF, PNG) and figures of a run or study directory");
    cmd->add_option("dir", a->dir, "Run directory (rheodem run -o) or study directory (rheodem study -o)")
        ->required();
    cmd->add_option("-o,--out", a->out, "Report directory (default DIR/report)");
    return {cmd, [a] {
                const fs::path d(a->dir);
                if (!fs::is_directory(d))
                    throw InputError(fmt::format("{}: no such directory (give a run directory, rheodem run -o, or a "
                                                 "study directory, rheodem study -o)", a->dir));
                const bool is_study = fs::exists(d / "study.json");
                if (!is_study && !fs::exists(d / "manifest.json"))
                    throw InputError(fmt::format("{}: neither a run directory (manifest.json) nor a study "
                                                 "directory (study.json)", a->dir));
                const std::string py = std::getenv("RHEO_PYTHON") ? std::getenv("RHEO_PYTHON") : "/usr/bin/python3";
                const std::string script = report_script();
                if (!fs::exists(script))
                    throw InputError(fmt::format("report: the plotting script {} is missing (set RHEO_REPORT_SCRIPT)",
                                                 script));
                if (shell(quote(py) + " -c 'import matplotlib, numpy' > /dev/null 2>&1") != 0)
                    throw InputError(fmt::format("report: {} cannot import matplotlib and numpy; install the Debian "
                                                 "packages python3-matplotlib and python3-numpy "
                                                 "(scripts/install-deps.sh)", py));
                if (is_study) {
                    const study::Study st = study::study_of_dir(a->dir);
                    const study::Results r = study::collect_results(st, a->dir);
                    study::analyze_results(r, (d / "analysis").string(), study::AnalyzeOptions{});
                }
                const std::string out = a->out.empty() ? (d / "report").string() : a->out;
                const int rc = shell(fmt::format("{} {} {} --kind {} -o {}", quote(py), quote(script), quote(a->dir),
                                                 is_study ? "study" : "run", quote(out)));
                if (rc != 0) {
                    std::cerr << "error: report.py failed (exit " << rc << ")\n";
                    return rc == 2 ? kExitBadInput : 1;
                }
                return 0;
            }};
}

}  // namespace rheo::app
