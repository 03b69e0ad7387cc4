// igmpc: the command-line front end. Each subcommand lives in its own file and registers itself
// with the SubcommandRegistry; this file only builds the app and maps errors to exit codes.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "igmpc/build_info/build_info.h"
#include "igmpc/report/text_escaping.h"
#include "subcommand_registry.h"

int main(int argc, char** argv) {
  using igmpc::report::escapeForTerminal;
  CLI::App app{"igmpc: planning under uncertainty with MPC for information gathering"};
  // Usage errors quote the flag values they refuse: escaped like every other message. Set
  // before the subcommands are added, which inherit it.
  app.failure_message([](const CLI::App* failed, const CLI::Error& error) {
    const std::string raw = error.what();
    return escapeForTerminal(raw) + CLI::FailureMessage::simple(failed, error).substr(raw.size());
  });
  app.set_version_flag("--version", igmpc::versionLine("igmpc"),
                       "Print the version, git commit, tree state and build type, and exit");
  app.require_subcommand(1);
  igmpc::cli::SubcommandRegistry::instance().addAllTo(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version exit 0; every usage error exits 2, like a bad scenario.
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  } catch (const igmpc::cli::CommandFailure& failure) {
    // Exactly the one line, e.g. FILE:LINE:COLUMN: ...; what it quotes from files and flags is
    // escaped, so it stays one line and shows as it is.
    std::cerr << escapeForTerminal(failure.what()) << '\n';
    return failure.exitCode();
  } catch (const std::exception& error) {
    std::cerr << "igmpc: error: " << escapeForTerminal(error.what()) << '\n';
    return 1;
  }
  return 0;
}
