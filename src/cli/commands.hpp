#pragma once
// How subcommands plug into the application: each adds itself to the CLI11
// app and, when chosen on the command line, sets the action run() calls.

#include <functional>
#include <iosfwd>

#include <CLI/CLI.hpp>

namespace dc::cli {

struct Streams {
  std::ostream& out;
  std::ostream& err;
};

/// Returns the exit code. May throw; run() maps exceptions to exit codes.
using Action = std::function<int()>;

void add_prove_command(CLI::App& app, Streams streams, Action& selected);
void add_matrix_command(CLI::App& app, Streams streams, Action& selected);
void add_verify_command(CLI::App& app, Streams streams, Action& selected);
void add_report_command(CLI::App& app, Streams streams, Action& selected);
void add_explain_command(CLI::App& app, Streams streams, Action& selected);
void add_identify_command(CLI::App& app, Streams streams, Action& selected);

}  // namespace dc::cli
