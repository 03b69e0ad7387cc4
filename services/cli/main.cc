// igmpc: the command-line front end. Each subcommand lives in its own file and registers itself
// with the SubcommandRegistry; this file only builds the app and maps errors to exit codes.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "subcommand_registry.h"

int main(int argc, char** argv) {
  CLI::App app{"igmpc: planning under uncertainty with MPC for information gathering"};
  app.require_subcommand(1);
  igmpc::cli::SubcommandRegistry::instance().addAllTo(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version exit 0; every usage error exits 2, like a bad scenario.
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  } catch (const igmpc::cli::CommandFailure& failure) {
    std::cerr << failure.what() << '\n';  // Exactly the one line, e.g. FILE:LINE:COLUMN: ...
    return failure.exitCode();
  } catch (const std::exception& error) {
    std::cerr << "igmpc: error: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
