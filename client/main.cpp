// hotbed: the command-line client. `hotbed run` runs a case locally with the engine; submit,
// watch, list, status, cancel, fetch and validate talk to hotbed-server.

#include <CLI/CLI.hpp>

#include "hotbed/io/hdf5_file.h"
#include "run_command.h"
#include "server_commands.h"

int main(int argc, char** argv) {
  hotbed::io::skip_hdf5_cleanup_at_exit();
  CLI::App app{"hotbed: CFD-DEM simulation of agglomeration in hot fluidized beds"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(HOTBED_VERSION));
  int exit_code = 0;
  hotbed::cli::add_run_command(app, exit_code);
  hotbed::cli::add_server_commands(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
