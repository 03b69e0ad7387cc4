// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>

namespace igmpc::cli {

/// Adds one subcommand (its flags and callback) to the `igmpc` app.
using SubcommandAdder = void (*)(CLI::App& app);

/// The subcommands of `igmpc`. Each command file registers its adder once, at static
/// initialisation, with a namespace-scope `const SubcommandRegistration`; main() then asks the
/// registry to add them all, so a new command is one new file and nothing else changes.
class SubcommandRegistry {
 public:
  static SubcommandRegistry& instance();

  /// Throws std::logic_error if `name` is registered twice.
  void add(const std::string& name, SubcommandAdder adder);
  /// Adds every registered subcommand to `app`, in name order (so --help is stable).
  void addAllTo(CLI::App& app) const;

 private:
  SubcommandRegistry() = default;
  struct Entry {
    std::string name;
    SubcommandAdder adder;
  };
  std::vector<Entry> entries_;
};

/// Registers a subcommand when constructed; define one per command file at namespace scope.
struct SubcommandRegistration {
  SubcommandRegistration(const std::string& name, SubcommandAdder adder) {
    SubcommandRegistry::instance().add(name, adder);
  }
};

/// Thrown by a command's callback to end the process with `exitCode()` after printing `what()`
/// (one line) on stderr. Exit code 2 means bad input (flags or scenario), 1 a failure while
/// running.
class CommandFailure : public std::runtime_error {
 public:
  CommandFailure(int exit_code, const std::string& message)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exitCode() const { return exit_code_; }

 private:
  int exit_code_;
};

}  // namespace igmpc::cli
