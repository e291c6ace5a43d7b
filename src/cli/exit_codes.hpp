#pragma once
// Exit codes of the command-line contract (docs/architecture.md, "The command-line contract").

namespace dc::cli {

enum ExitCode : int {
  exit_ok = 0,          ///< everything proved
  exit_failed = 1,      ///< something refuted or unproved
  exit_usage = 2,       ///< bad command line
  exit_bad_input = 65,  ///< unreadable file, syntax, schema, limits (EX_DATAERR)
  exit_internal = 70,   ///< a bug in derivcheck (EX_SOFTWARE)
};

}  // namespace dc::cli
