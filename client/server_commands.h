#pragma once
// The CLI commands that talk to hotbed-server: submit, watch, list, status, cancel, fetch,
// validate, sweep (DESIGN.md §6).

#include <CLI/CLI.hpp>

namespace hotbed::cli {

/// Registers the server commands on `app`; `exit_code` receives the command's result.
void add_server_commands(CLI::App& app, int& exit_code);

}  // namespace hotbed::cli
