// main.cpp: the rheodem command line (CLI11). Subcommands map one-to-one onto library calls;
// exit codes: 0 success, 2 bad input, 3 numerical failure, 130 interrupted.
#include <csignal>
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "mesh/blade.h"
#include "mesh/stl.h"
#include "rheo_version.h"
#include "run/run_case.h"

namespace {

void on_signal(int) { rheo::g_stop_requested.store(true); }

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"rheodem: DEM simulator of the Freeman FT4 powder rheometer"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("rheodem ") + RHEO_VERSION + " (" + RHEO_GIT_REV + ")");

    rheo::RunOptions run;
    auto* cmd_run = app.add_subcommand("run", "Run a case and write its run directory");
    cmd_run->add_option("case", run.case_path, "Case file (TOML)")->required();
    cmd_run->add_option("-o,--out", run.out_dir, "Output directory")->required();
    cmd_run->add_option("--set", run.overrides, "Override a case key: --set key=value (repeatable)")
        ->take_all();
    cmd_run->add_option("--threads", run.threads, "Threads (overrides run.threads; 0 = all cores)")
        ->check(CLI::Range(0, 4096));
    cmd_run->add_flag("-q,--quiet", run.quiet, "No progress or summary lines");
    cmd_run->add_option("--from-bed", run.from_bed,
                        "Start from a saved bed (bed_settled.csv of an earlier run: the program's fill and "
                        "settle steps are skipped)");

    std::string validate_path;
    std::vector<std::string> validate_overrides;
    auto* cmd_validate = app.add_subcommand("validate", "Check a case file without running it");
    cmd_validate->add_option("case", validate_path, "Case file (TOML)")->required();
    cmd_validate->add_option("--set", validate_overrides, "Override a case key (repeatable)")
        ->take_all();
    std::string validate_bed;
    cmd_validate->add_option("--from-bed", validate_bed, "Check with this bed instead of the fill");

    double blade_diameter_mm = 48.0;
    int blade_count = 2;
    std::string blade_out;
    bool blade_ascii = false;
    auto* cmd_blade = app.add_subcommand(
        "blade", "Write the generated FT4 twisted blade as STL (in mm), to view or use elsewhere");
    cmd_blade->add_option("--diameter", blade_diameter_mm, "Tip diameter in mm (48 or 23.5 for the FT4)")
        ->check(CLI::Range(1.0, 1000.0));
    cmd_blade->add_option("--blades", blade_count, "Number of arms")->check(CLI::Range(1, 12));
    cmd_blade->add_option("-o,--out", blade_out, "Output STL file")->required();
    cmd_blade->add_flag("--ascii", blade_ascii, "ASCII STL (default binary)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : rheo::kExitBadInput;
    }

    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    try {
        if (*cmd_run) return rheo::run_case(run);
        if (*cmd_validate) return rheo::validate_case(validate_path, validate_overrides, validate_bed);
        if (*cmd_blade) {
            rheo::BladeParams p = rheo::scale_blade(rheo::ft4_blade_48mm(), blade_diameter_mm / 48.0);
            p.blades = blade_count;
            rheo::validate_blade(p);
            const rheo::TriangleMesh mesh = rheo::generate_blade(p);
            rheo::write_stl(blade_out, mesh, !blade_ascii, 1000.0, "rheodem_ft4_blade");
            std::cout << "wrote " << blade_out << ": " << mesh.triangles.size()
                      << " triangles, units mm, tip diameter " << blade_diameter_mm << " mm, "
                      << blade_count << " blades; lowest point of the blade at z = 0, axis +z\n";
            return 0;
        }
    } catch (const rheo::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return rheo::kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
