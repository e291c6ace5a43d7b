#pragma once
// Exit codes of the command-line contract (docs/architecture.md, "The command-line contract").

#include <array>

namespace dc::cli {

enum ExitCode : int {
  exit_ok = 0,          ///< everything proved
  exit_failed = 1,      ///< something refuted or unproved
  exit_usage = 2,       ///< bad command line
  exit_bad_input = 65,  ///< unreadable file, syntax, schema, limits (EX_DATAERR)
  exit_internal = 70,   ///< a bug in derivcheck (EX_SOFTWARE)
};

struct ExitCodeMeaning {
  ExitCode code;
  const char* meaning;
};

/// The words --help's footer and the man page's EXIT STATUS both print.
inline constexpr std::array<ExitCodeMeaning, 5> exit_code_meanings{{
    {exit_ok, "everything proved (for report --check: the report is current)"},
    {exit_failed, "something refuted or unproved (report --check: the report is stale)"},
    {exit_usage, "usage error: a bad command line"},
    {exit_bad_input, "bad input: an unreadable file, syntax, schema or a limit"},
    {exit_internal, "internal error: the two checks disagree, a bug in derivcheck"},
}};

}  // namespace dc::cli
