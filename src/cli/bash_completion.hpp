#pragma once
// The bash completion of derivcheck, written from the CLI11 app that parses
// the command line (configure_app), so it offers exactly its commands,
// options and choices.

#include <iosfwd>

#include <CLI/CLI.hpp>

namespace dc::cli {

/// A bash script defining _derivcheck and `complete -F _derivcheck derivcheck`.
void write_bash_completion(const CLI::App& app, std::ostream& out);

}  // namespace dc::cli
