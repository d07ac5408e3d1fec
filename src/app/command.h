// command.h: one `rheodem` subcommand. Each command lives in its own src/app/cmd_*.cpp and
// exposes one add_*_command function; main.cpp lists them (one line each) and runs the chosen one.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace rheo::app {

struct Command {
    CLI::App* sub = nullptr;     // the CLI11 subcommand (options bound to the command's state)
    std::function<int()> run;    // returns the process exit code
};

Command add_run_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_blade_command(CLI::App& app);
Command add_study_command(CLI::App& app);
Command add_calibrate_command(CLI::App& app);
Command add_analyze_command(CLI::App& app);
Command add_report_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_export_liggghts_command(CLI::App& app);

}  // namespace rheo::app
