#pragma once
// What `prove` prints of a verdict, shared by one identity (prove_command.cpp)
// and a file of them (prove_file.cpp), and the options of both.

#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/limit_options.hpp"
#include "expr/symbol_table.hpp"
#include "trig/decide.hpp"

namespace dc::cli {

struct ProveOptions {
  std::string lhs;
  std::string rhs;
  std::string file;
  unsigned jobs = 1;  ///< worker processes for --file
  std::string format = "text";
  LimitOptions limits;
};

/// An expression in our deterministic print order.
[[nodiscard]] std::string show(const GiNaC::ex& e, const expr::SymbolTable& symbols);

/// A normal form N/D as "N" or "(N)/(D)".
[[nodiscard]] std::string show_fraction(const trig::NormalForm& f,
                                        const expr::SymbolTable& symbols);

/// The verdict as `prove --format json` writes it.
[[nodiscard]] nlohmann::json to_json(const trig::IdentityVerdict& v, const std::string& lhs,
                                     const std::string& rhs, const expr::SymbolTable& symbols);

/// `prove --file`: every identity of o.file, in o.jobs worker processes.
[[nodiscard]] int run_prove_file(const ProveOptions& o, Streams streams);

}  // namespace dc::cli
