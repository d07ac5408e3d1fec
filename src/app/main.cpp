// main.cpp: the rheodem command line (CLI11). Each subcommand is one src/app/cmd_*.cpp mapping onto
// library calls; exit codes: 0 success, 2 bad input, 3 numerical failure, 4 I/O error, 130
// interrupted (docs/outputs.md "Exit codes").
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/command.h"
#include "core/error.h"
#include "core/stop_flag.h"
#include "rheo_version.h"

namespace {

// SIGINT/SIGTERM: a run in its step loop (or a study) stops cleanly at the next step; in every
// other phase (reading, compiling, placing particles, loading a checkpoint, a blocked open) the
// process ends at once: nothing it would leave looks complete (rheo::g_stop_cooperative).
void on_signal(int) {
    if (rheo::g_stop_cooperative.load()) {
        rheo::g_stop_requested.store(true);
        return;
    }
    static const char msg[] = "interrupted\n";
    const ssize_t ignored = ::write(2, msg, sizeof msg - 1);
    (void)ignored;
    ::_exit(rheo::kExitInterrupted);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"rheodem: DEM simulator of the Freeman FT4 powder rheometer"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("rheodem ") + RHEO_VERSION + " (" + RHEO_GIT_REV + ")");

    // One line per command (src/app/cmd_*.cpp).
    std::vector<rheo::app::Command> commands;
    commands.push_back(rheo::app::add_run_command(app));
    commands.push_back(rheo::app::add_validate_command(app));
    commands.push_back(rheo::app::add_blade_command(app));
    commands.push_back(rheo::app::add_study_command(app));
    commands.push_back(rheo::app::add_calibrate_command(app));
    commands.push_back(rheo::app::add_analyze_command(app));
    commands.push_back(rheo::app::add_report_command(app));
    commands.push_back(rheo::app::add_bench_command(app));
    commands.push_back(rheo::app::add_export_liggghts_command(app));

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : rheo::kExitBadInput;
    }

    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    try {
        for (const auto& c : commands)
            if (*c.sub) return c.run();
    } catch (const rheo::InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return rheo::kExitBadInput;
    } catch (const rheo::IoError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return rheo::kExitIo;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
