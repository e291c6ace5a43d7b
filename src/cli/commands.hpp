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

/// The program's one-line description, for --help and the man page's NAME.
inline constexpr const char* app_description =
    "derivcheck: exact verification of trigonometric derivations";

/// Adds every command, the version flag and the exit codes to `app`: the one
/// source of --help, the man page and the bash completion (docs_main.cpp).
void configure_app(CLI::App& app, Streams streams, Action& selected);

void add_prove_command(CLI::App& app, Streams streams, Action& selected);
void add_matrix_command(CLI::App& app, Streams streams, Action& selected);
void add_verify_command(CLI::App& app, Streams streams, Action& selected);
void add_report_command(CLI::App& app, Streams streams, Action& selected);
void add_explain_command(CLI::App& app, Streams streams, Action& selected);
void add_identify_command(CLI::App& app, Streams streams, Action& selected);
void add_new_command(CLI::App& app, Streams streams, Action& selected);

}  // namespace dc::cli
