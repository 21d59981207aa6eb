#pragma once
// `hotbed run CASE -o DIR`: runs a case locally, without a server.

#include <CLI/CLI.hpp>

namespace hotbed::cli {

/// Registers the `run` subcommand on `app`; `exit_code` receives the command's result.
void add_run_command(CLI::App& app, int& exit_code);

}  // namespace hotbed::cli
