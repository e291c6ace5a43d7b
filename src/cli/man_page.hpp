#pragma once
// derivcheck(1), written from the same CLI11 app that prints --help
// (configure_app), with CLI11's own formatter for each option's name, type
// and description, so the man page and --help cannot drift.

#include <iosfwd>

#include <CLI/CLI.hpp>

namespace dc::cli {

/// The man page in roff (man macros) of `app`: every command, option and
/// exit code. The same bytes on every run (no date).
void write_man_page(const CLI::App& app, std::ostream& out);

}  // namespace dc::cli
