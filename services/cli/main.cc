// SPDX-License-Identifier: Apache-2.0
// igmpc: the command-line front end. Each subcommand lives in its own file and registers itself
// with the SubcommandRegistry; this file only builds the app and maps errors to exit codes.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "igmpc/build_info/build_info.h"
#include "igmpc/report/text_escaping.h"
#include "subcommand_registry.h"

namespace {

/// Edits (insertions, deletions, substitutions) that turn `a` into `b`.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// For a first word that is no subcommand: one line naming it and the closest subcommand.
std::string unknownSubcommandMessage(const CLI::App& app, const std::string& word) {
  std::string closest;
  std::size_t best = std::string::npos;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::size_t distance = editDistance(word, command->get_name());
    if (distance < best) {
      best = distance;
      closest = command->get_name();
    }
  }
  std::string message = "igmpc: unknown subcommand '" + word + "'";
  if (!closest.empty() && best <= std::max<std::size_t>(2, word.size() / 2)) {
    message += "; did you mean '" + closest + "'?";
  }
  return message + " (igmpc --help lists the subcommands)";
}

}  // namespace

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
  // CLI11 would say only that "runn" was not expected.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    for (const CLI::App* command :
         std::as_const(app).get_subcommands([](const CLI::App*) { return true; })) {
      known = known || command->check_name(word);
    }
    if (!known) {
      std::cerr << escapeForTerminal(unknownSubcommandMessage(app, word)) << '\n';
      return 2;
    }
  }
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
