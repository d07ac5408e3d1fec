// cmd_validate.cpp: `rheodem validate CASE`: read and compile a case without running it.
#include <memory>
#include <string>
#include <vector>

#include "app/command.h"
#include "run/run_case.h"

namespace rheo::app {

namespace {
struct ValidateOptions {
    std::string path;
    std::vector<std::string> overrides;
    std::string bed;
    bool resolved = false;
};
}  // namespace

Command add_validate_command(CLI::App& app) {
    auto o = std::make_shared<ValidateOptions>();
    auto* cmd = app.add_subcommand("validate", "Check a case file without running it");
    cmd->add_option("case", o->path, "Case file (TOML)")->required();
    cmd->add_option("--set", o->overrides, "Override a case key (repeatable)")->take_all();
    cmd->add_option("--from-bed", o->bed, "Check with this bed instead of the fill");
    cmd->add_flag("--resolved", o->resolved,
                  "Print the resolved case as JSON (every key with its value after defaults: what a run's "
                  "manifest.json holds as \"config\") instead of the summary");
    return {cmd, [o] { return validate_case(o->path, o->overrides, o->bed, o->resolved); }};
}

}  // namespace rheo::app
